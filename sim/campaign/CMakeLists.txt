# Campaigns: campaign files and their expansion into runs, random scenario families, the
# process-per-run driver, scores, statistics and reports.
add_library(sim_campaign
  src/aggregate.cpp
  src/campaign_file.cpp
  src/curb_gap.cpp
  src/driver.cpp
  src/expand.cpp
  src/files.cpp
  src/progress.cpp
  src/random_family.cpp
  src/record.cpp
  src/report_html.cpp
  src/report_md.cpp
  src/score.cpp
  src/stats.cpp
)
target_include_directories(sim_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim_campaign PUBLIC sim_scenario sim_render yaml-cpp PRIVATE sim_loop)
