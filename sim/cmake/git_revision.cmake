# Writes OUT with the source tree's git revision (with -dirty for uncommitted changes), only when
# it changed, so that every build records the revision it was built from without rebuilding
# when nothing changed. Run at build time: cmake -DSRC=... -DOUT=... -P git_revision.cmake
execute_process(COMMAND git describe --always --dirty --abbrev=7 WORKING_DIRECTORY ${SRC}
                OUTPUT_VARIABLE rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT rev)
  set(rev "unknown")
endif()
set(text "#define TESTBED_GIT_REVISION \"${rev}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
