# The executables: the planner benchmark (problem files, no SUMO) and the testbed.
add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE sim_render CLI11::CLI11)

add_executable(testbed testbed.cpp testbed_campaign.cpp)
target_link_libraries(testbed PRIVATE sim_sumo sim_render sim_campaign CLI11::CLI11)

# Where the scripts and the README expect them: build/sim/testbed, build/sim/planner_bench.
set_target_properties(planner_bench testbed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/sim)
