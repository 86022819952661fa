add_library(planner
  src/box_distance.cpp
  src/builtin_problems.cpp
  src/circles.cpp
  src/corridor.cpp
  src/corridor_cache.cpp
  src/initial_guess.cpp
  src/ipopt_adapter.cpp
  src/ipopt_clock.cpp
  src/ipopt_structure.cpp
  src/ipopt_version.cpp
  src/kinematics.cpp
  src/moving_obstacles.cpp
  src/multiplier_shift.cpp
  src/nlp.cpp
  src/nlp_constraints.cpp
  src/nlp_costs.cpp
  src/nlp_dynamics.cpp
  src/plan_guess.cpp
  src/plan_precheck.cpp
  src/plan_result.cpp
  src/plan_setup.cpp
  src/plan_solve.cpp
  src/planner.cpp
  src/polyline.cpp
  src/sparse_ldl.cpp
  src/validation.cpp
)
target_include_directories(planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# No public header uses Eigen or Ipopt: both are private (ifopt links Ipopt the same way).
target_link_libraries(planner PRIVATE Eigen3::Eigen PkgConfig::IPOPT Boost::headers amd ${CMAKE_DL_LIBS})
