include(GoogleTest)

add_executable(planner_tests
  planner/test_derivatives.cpp
  planner/test_geometry.cpp
  planner/test_kinematics.cpp
  planner/test_planner.cpp
  planner/test_sparse_ldl.cpp
)
target_link_libraries(planner_tests PRIVATE planner GTest::gtest_main)
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60)

add_executable(sim_io_tests sim/test_problem_io.cpp)
target_link_libraries(sim_io_tests PRIVATE sim_io GTest::gtest_main)
target_compile_definitions(sim_io_tests PRIVATE PLANNER_BENCH="$<TARGET_FILE:planner_bench>")
add_dependencies(sim_io_tests planner_bench)
gtest_discover_tests(sim_io_tests DISCOVERY_TIMEOUT 60)
