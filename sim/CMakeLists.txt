find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(pugixml REQUIRED)
find_library(SUMOCPP sumocpp REQUIRED)
find_library(TRACICPP tracicpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)

# The git revision recorded in every output, refreshed at each build (not only at configure).
set(TESTBED_GIT_REV_FILE ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.inc)
add_custom_target(git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${TESTBED_GIT_REV_FILE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${TESTBED_GIT_REV_FILE}
  COMMENT "git revision")

# One folder and one target per layer, each depending only on the ones above it:
#   io (files, settings, geometry) <- scenario (maps, scenario files) <- loop (the closed loop
#   and its phases) <- sumo (the one adapter to SUMO); io <- render (finished runs drawn);
#   loop, render <- campaign; tools: the executables.
add_subdirectory(io)
add_subdirectory(scenario)
add_subdirectory(loop)
add_subdirectory(sumo)
add_subdirectory(render)
add_subdirectory(campaign)
add_subdirectory(tools)
