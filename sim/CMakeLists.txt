find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(pugixml REQUIRED)
find_library(SUMOCPP sumocpp REQUIRED)
find_library(TRACICPP tracicpp REQUIRED)

# The git revision recorded in every output, refreshed at each build (not only at configure).
set(TESTBED_GIT_REV_FILE ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.inc)
add_custom_target(git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${TESTBED_GIT_REV_FILE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${TESTBED_GIT_REV_FILE}
  COMMENT "git revision")

# Geometry, problem files, plan outputs, statistics: no SUMO, no OpenCV.
add_library(sim_io
  src/geometry.cpp
  src/plan_io.cpp
  src/planner_settings.cpp
  src/problem_io.cpp
  src/problem_log.cpp
)
target_include_directories(sim_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim_io PUBLIC planner nlohmann_json::nlohmann_json PRIVATE PkgConfig::IPOPT)
target_include_directories(sim_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(sim_io PRIVATE TESTBED_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
add_dependencies(sim_io git_revision)

# The closed loop against the World interface: maps, scenarios, corridor, ego, checks, recording.
add_library(sim_core
  src/actor.cpp
  src/closed_loop.cpp
  src/loop/closed_loop.cpp
  src/loop/fallback.cpp
  src/loop/monitor.cpp
  src/loop/outcome.cpp
  src/loop/perceive.cpp
  src/loop/recorder.cpp
  src/loop/replanner.cpp
  src/loop/run_settings.cpp
  src/loop/run_summary.cpp
  src/loop/stop_reason.cpp
  src/stall.cpp
  src/corridor_builder.cpp
  src/ego.cpp
  src/road_network.cpp
  src/road_surface.cpp
  src/route_path.cpp
  src/scenario.cpp
)
target_link_libraries(sim_core PUBLIC sim_io PRIVATE yaml-cpp pugixml::pugixml Boost::headers)

# The one adapter to SUMO (libsumo in-process, libtraci for a separate process).
add_library(sim_sumo src/sumo_world.cpp src/sumo_world_traci.cpp)
target_link_libraries(sim_sumo PUBLIC sim_core PRIVATE ${SUMOCPP} ${TRACICPP})

# Reading finished runs back, and drawing them (OpenCV, off-screen).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
add_library(sim_render src/run_data.cpp src/render.cpp)
target_include_directories(sim_render PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(sim_render PUBLIC sim_io ${OpenCV_LIBS})

add_executable(planner_bench tools/planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE sim_render CLI11::CLI11)

add_subdirectory(campaign)

add_executable(testbed tools/testbed.cpp tools/testbed_campaign.cpp)
target_link_libraries(testbed PRIVATE sim_sumo sim_render sim_campaign CLI11::CLI11)
