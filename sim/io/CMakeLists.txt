# Geometry, errors, the planner settings and their field table, problem files, the problem log,
# plan outputs, provenance, and the one reader of YAML input files (yaml_reader: scenarios,
# campaign files, random families): no SUMO, no OpenCV.
add_library(sim_io
  src/geometry.cpp
  src/loop_settings.cpp
  src/plan_io.cpp
  src/planner_settings.cpp
  src/problem_io.cpp
  src/problem_log.cpp
  src/yaml_reader.cpp
)
target_include_directories(sim_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim_io PUBLIC planner nlohmann_json::nlohmann_json yaml-cpp)  # yaml: yaml_reader.hpp
target_include_directories(sim_io PRIVATE ${CMAKE_BINARY_DIR}/sim/generated)
target_compile_definitions(sim_io PRIVATE TESTBED_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
add_dependencies(sim_io git_revision)
