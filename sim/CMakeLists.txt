find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE TESTBED_GIT_REV OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TESTBED_GIT_REV)
  set(TESTBED_GIT_REV "unknown")
endif()

# Problem files, plan outputs, statistics: everything without SUMO or OpenCV.
add_library(sim_io
  src/plan_io.cpp
  src/problem_io.cpp
)
target_include_directories(sim_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim_io PUBLIC planner nlohmann_json::nlohmann_json PRIVATE PkgConfig::IPOPT)
target_compile_definitions(sim_io PRIVATE TESTBED_GIT_REVISION="${TESTBED_GIT_REV}"
                                          TESTBED_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

add_executable(planner_bench tools/planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE sim_io CLI11::CLI11)
