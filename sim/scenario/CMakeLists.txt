# Maps (SUMO networks read with pugixml), the road surface, route paths, scenario files (YAML)
# and the outcomes they expect.
add_library(sim_scenario
  src/outcome.cpp
  src/road_network.cpp
  src/road_surface.cpp
  src/route_jogs.cpp
  src/route_path.cpp
  src/route_turns.cpp
  src/scenario.cpp
  src/scenario_actors.cpp
  src/scenario_ego.cpp
  src/scenario_planner.cpp
  src/scenario_validate.cpp
  src/signal_wait.cpp
)
target_include_directories(sim_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim_scenario PUBLIC sim_io PRIVATE yaml-cpp pugixml::pugixml Boost::headers)
