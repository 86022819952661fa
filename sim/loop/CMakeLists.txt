# The closed loop against the World interface, as phases: perceive, build the corridor, plan
# (with the rescue and fallback policies), execute (the ego), monitor, record.
add_library(sim_loop
  src/actor.cpp
  src/actor_paths.cpp
  src/bend_easing.cpp
  src/closed_loop.cpp
  src/corridor_actors.cpp
  src/corridor_builder.cpp
  src/corridor_extents.cpp
  src/corridor_limits.cpp
  src/squeeze.cpp
  src/line_up.cpp
  src/pass_gap.cpp
  src/corridor_sides.cpp
  src/drivable_reference.cpp
  src/prediction.cpp
  src/ego.cpp
  src/fallback.cpp
  src/junction_clear.cpp
  src/monitor.cpp
  src/perceive.cpp
  src/recorder.cpp
  src/replanner.cpp
  src/road_reach.cpp
  src/run_scenario.cpp
  src/run_settings.cpp
  src/run_summary.cpp
  src/stall.cpp
  src/stop_reason.cpp
)
target_include_directories(sim_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim_loop PUBLIC sim_scenario)
