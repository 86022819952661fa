include(GoogleTest)

# Every test's files go into the build tree (build/tests/test_tmp: testing::TempDir() reads
# TEST_TMPDIR), emptied when a ctest run starts, instead of piling up in /tmp run after run.
set(TESTBED_TEST_TMP ${CMAKE_CURRENT_BINARY_DIR}/test_tmp)
add_test(NAME test_tmp_clear COMMAND ${CMAKE_COMMAND} -E rm -rf ${TESTBED_TEST_TMP})
add_test(NAME test_tmp_make COMMAND ${CMAKE_COMMAND} -E make_directory ${TESTBED_TEST_TMP})
set_tests_properties(test_tmp_clear PROPERTIES FIXTURES_SETUP test_tmp_clear)
set_tests_properties(test_tmp_make PROPERTIES FIXTURES_SETUP test_tmp
                                              FIXTURES_REQUIRED test_tmp_clear)
set(TESTBED_TEST_ENV ENVIRONMENT TEST_TMPDIR=${TESTBED_TEST_TMP} FIXTURES_REQUIRED test_tmp)

add_executable(planner_tests
  planner/test_allocation.cpp
  planner/test_circles.cpp
  planner/test_derivatives.cpp
  planner/test_geometry.cpp
  planner/test_initial_guess.cpp
  planner/test_kinematics.cpp
  planner/test_moving_obstacles.cpp
  planner/test_nearby_segments.cpp
  planner/test_plan_record.cpp
  planner/test_plan_setup.cpp
  planner/test_planner.cpp
  planner/test_solver_structure.cpp
  planner/test_sparse_ldl.cpp
)
# Eigen: dense checks; Ipopt: the solver session's own test (test_solver_structure).
target_link_libraries(planner_tests PRIVATE planner Eigen3::Eigen PkgConfig::IPOPT GTest::gtest_main)
# The planner's private units (plan_setup, plan_precheck) are tested directly too.
target_include_directories(planner_tests PRIVATE ${CMAKE_SOURCE_DIR}/planner/src)
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${TESTBED_TEST_ENV})

add_executable(sim_io_tests sim/io/test_geometry.cpp sim/io/test_loop_settings.cpp
                            sim/io/test_planner_settings.cpp sim/io/test_problem_io.cpp)
target_link_libraries(sim_io_tests PRIVATE sim_io GTest::gtest_main)
target_compile_definitions(sim_io_tests PRIVATE PLANNER_BENCH="$<TARGET_FILE:planner_bench>"
                                                TESTBED_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(sim_io_tests planner_bench)
gtest_discover_tests(sim_io_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${TESTBED_TEST_ENV})

# Roads in memory (no SUMO) for the route path's tests and the loop's, and a world in memory for
# the loop's.
add_library(sim_fake_roads STATIC sim/loop/fake/fake_roads.cpp)
target_link_libraries(sim_fake_roads PUBLIC sim_scenario)
add_library(sim_fake STATIC sim/loop/fake/fake_world.cpp)
target_link_libraries(sim_fake PUBLIC sim_loop sim_fake_roads)

# Maps, road surfaces, route paths and scenario files (tests/sim/scenario).
add_executable(scenario_tests sim/scenario/test_road_network.cpp sim/scenario/test_route_path.cpp
                              sim/scenario/test_scenario.cpp sim/scenario/test_signal_wait.cpp)
target_link_libraries(scenario_tests PRIVATE sim_scenario sim_fake_roads GTest::gtest_main)
target_compile_definitions(scenario_tests PRIVATE TESTBED_MAPS="${CMAKE_SOURCE_DIR}/maps"
                                                  TESTBED_README="${CMAKE_SOURCE_DIR}/README.md")
gtest_discover_tests(scenario_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${TESTBED_TEST_ENV})

# The closed loop's parts (tests/sim/loop): the corridor builder, the ego, the stall rule, the
# monitors and policies, and the loop itself against a fake world (roads in memory, no SUMO).
add_executable(loop_tests sim/loop/test_corridor_builder.cpp sim/loop/test_corridor_sides.cpp
                          sim/loop/test_pass_gap.cpp sim/loop/test_squeeze.cpp
                          sim/loop/test_ego.cpp sim/loop/test_road_reach.cpp sim/loop/test_lane_steps.cpp
                          sim/loop/test_stall.cpp sim/loop/test_monitor.cpp
                          sim/loop/test_junction_clear.cpp
                          sim/loop/test_drivable_reference.cpp
                          sim/loop/test_policies.cpp sim/loop/test_tables.cpp
                          sim/loop/test_loop_reactions.cpp sim/loop/fake/test_fake_world.cpp)
target_link_libraries(loop_tests PRIVATE sim_loop sim_fake GTest::gtest_main)
target_compile_definitions(loop_tests PRIVATE TESTBED_MAPS="${CMAKE_SOURCE_DIR}/maps")
gtest_discover_tests(loop_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${TESTBED_TEST_ENV})

# End-to-end: each test runs the testbed executable (SUMO in its own process).
add_executable(closed_loop_tests sim/tools/test_closed_loop.cpp)
target_link_libraries(closed_loop_tests PRIVATE sim_loop GTest::gtest_main)
target_compile_definitions(closed_loop_tests PRIVATE TESTBED_EXE="$<TARGET_FILE:testbed>"
                                                     PLANNER_BENCH="$<TARGET_FILE:planner_bench>"
                                                     TESTBED_SCENARIOS="${CMAKE_SOURCE_DIR}/scenarios")
add_dependencies(closed_loop_tests testbed planner_bench)
# ShippedScenario has one test per scenarios/*.yaml, found when the tests are discovered (after
# linking): a scenario added or removed re-globs at the next build and relinks, so ctest sees it.
file(GLOB shipped_scenarios CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/scenarios/*.yaml")
set_property(TARGET closed_loop_tests APPEND PROPERTY LINK_DEPENDS ${shipped_scenarios})
gtest_discover_tests(closed_loop_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${TESTBED_TEST_ENV} TIMEOUT 300)

# Rendering: known scenes pixel by pixel, and run folders drawn by the testbed executable.
add_executable(render_tests sim/render/test_render.cpp sim/render/test_run_data.cpp)
target_link_libraries(render_tests PRIVATE sim_render sim_loop GTest::gtest_main)  # loop: run_json
target_compile_definitions(render_tests PRIVATE TESTBED_EXE="$<TARGET_FILE:testbed>"
                                                TESTBED_SCENARIOS="${CMAKE_SOURCE_DIR}/scenarios"
                                                PLANNER_BENCH="$<TARGET_FILE:planner_bench>")
add_dependencies(render_tests testbed planner_bench)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${TESTBED_TEST_ENV} TIMEOUT 300)

# Random scenario families (no SUMO): draws checked against the maps.
add_executable(random_family_tests sim/campaign/test_random_family.cpp)
target_link_libraries(random_family_tests PRIVATE sim_campaign sim_loop GTest::gtest_main)
target_compile_definitions(random_family_tests PRIVATE TESTBED_MAPS="${CMAKE_SOURCE_DIR}/maps"
                                                       TESTBED_FAMILIES="${CMAKE_SOURCE_DIR}/scenarios/families")
gtest_discover_tests(random_family_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${TESTBED_TEST_ENV})

# Campaigns: statistics, score, campaign files (no SUMO), then the driver end to end through the
# testbed executable (one process: the tests share one straight-through run as their baseline).
add_executable(campaign_tests sim/campaign/test_stats.cpp sim/campaign/test_score.cpp
                              sim/campaign/test_campaign_file.cpp sim/campaign/test_aggregate.cpp)
target_link_libraries(campaign_tests PRIVATE sim_campaign GTest::gtest_main)
target_compile_definitions(campaign_tests PRIVATE TESTBED_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(campaign_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${TESTBED_TEST_ENV})

add_executable(campaign_e2e_tests sim/campaign/test_campaign_e2e.cpp)
target_link_libraries(campaign_e2e_tests PRIVATE sim_io sim_render GTest::gtest_main)
target_compile_definitions(campaign_e2e_tests PRIVATE TESTBED_EXE="$<TARGET_FILE:testbed>"
                                                      TESTBED_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                      TESTBED_SCENARIOS="${CMAKE_SOURCE_DIR}/scenarios")
add_dependencies(campaign_e2e_tests testbed)
add_test(NAME campaign_e2e COMMAND campaign_e2e_tests)
set_tests_properties(campaign_e2e PROPERTIES TIMEOUT 900 LABELS campaign RUN_SERIAL TRUE
                                              ${TESTBED_TEST_ENV})

# Across machines: a real single-node Slurm cluster, and GNU parallel, each against a single run.
add_test(NAME campaign_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim/campaign/slurm_test.sh
         $<TARGET_FILE:testbed> ${CMAKE_SOURCE_DIR})
add_test(NAME campaign_parallel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim/campaign/parallel_test.sh
         $<TARGET_FILE:testbed> ${CMAKE_SOURCE_DIR})
set_tests_properties(campaign_slurm campaign_parallel PROPERTIES TIMEOUT 600 LABELS campaign
                     RUN_SERIAL TRUE)

# Bad input and faults (issue 9): each hostile input through the executables, checked on disk.
add_executable(bad_input_tests sim/tools/test_bad_input.cpp)
target_link_libraries(bad_input_tests PRIVATE sim_io GTest::gtest_main
                                              ${CMAKE_DL_LIBS})
target_compile_definitions(bad_input_tests PRIVATE TESTBED_EXE="$<TARGET_FILE:testbed>"
                                                   PLANNER_BENCH="$<TARGET_FILE:planner_bench>"
                                                   TESTBED_SCENARIOS="${CMAKE_SOURCE_DIR}/scenarios")
add_dependencies(bad_input_tests testbed planner_bench)
gtest_discover_tests(bad_input_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${TESTBED_TEST_ENV} TIMEOUT 300)

# Fuzz test of the input files (label fuzz, about 2-3 minutes on 2 cores): mutants of the shipped
# scenarios and of tests/data's problems, each under a time and a memory limit.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(TESTBED_FUZZ_VMEM_MB 2048)
if(TESTBED_SANITIZE)
  set(TESTBED_FUZZ_VMEM_MB 0)  # AddressSanitizer reserves terabytes of address space
endif()
add_test(NAME fuzz_inputs
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_inputs.py
                 --testbed $<TARGET_FILE:testbed> --bench $<TARGET_FILE:planner_bench>
                 --scenarios ${CMAKE_SOURCE_DIR}/scenarios --problems ${CMAKE_CURRENT_SOURCE_DIR}/data
                 --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_work --seed 9 --scenario-mutants 100
                 --problem-mutants 60 --limit-s 90 --vmem-mb ${TESTBED_FUZZ_VMEM_MB} --jobs 2)
set_tests_properties(fuzz_inputs PROPERTIES LABELS fuzz TIMEOUT 600 RUN_SERIAL TRUE)
