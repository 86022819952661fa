include(GoogleTest)

add_executable(planner_tests
  planner/test_derivatives.cpp
)
target_link_libraries(planner_tests PRIVATE planner GTest::gtest_main)
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60)
