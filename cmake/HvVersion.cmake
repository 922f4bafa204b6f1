# Program version for provenance: project version plus the git commit, fixed at configure time.
execute_process(COMMAND git describe --always --dirty --abbrev=12
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  OUTPUT_VARIABLE HV_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT HV_GIT_DESCRIBE)
  set(HV_GIT_DESCRIBE "unknown")
endif()
set(HV_VERSION_STRING "${PROJECT_VERSION}+${HV_GIT_DESCRIBE}")
