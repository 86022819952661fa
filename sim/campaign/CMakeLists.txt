# Campaigns: random scenario families (and, later, the campaign driver).
add_library(sim_campaign
  src/curb_gap.cpp
  src/random_family.cpp
)
target_include_directories(sim_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim_campaign PUBLIC sim_core yaml-cpp)
