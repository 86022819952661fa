# Geometry, errors, the planner settings and their field table, problem files, the problem log,
# plan outputs and provenance: no SUMO, no OpenCV, no YAML.
add_library(sim_io
  src/geometry.cpp
  src/loop_settings.cpp
  src/plan_io.cpp
  src/planner_settings.cpp
  src/problem_io.cpp
  src/problem_log.cpp
)
target_include_directories(sim_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim_io PUBLIC planner nlohmann_json::nlohmann_json)
target_include_directories(sim_io PRIVATE ${CMAKE_BINARY_DIR}/sim/generated)
target_compile_definitions(sim_io PRIVATE TESTBED_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
add_dependencies(sim_io git_revision)
