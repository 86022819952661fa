# The executables: the planner benchmark (problem files, no SUMO) and the testbed.
add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE sim_render CLI11::CLI11)

add_executable(testbed testbed.cpp testbed_campaign.cpp)
target_link_libraries(testbed PRIVATE sim_sumo sim_render sim_campaign CLI11::CLI11)
