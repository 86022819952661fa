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
