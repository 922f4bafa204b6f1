# Hostile but fair inputs: every bad YAML value, flag and damaged structure file of the table
# ends in one line naming the file and key, a listed exit code, and nothing written.
add_test(NAME hostile_inputs_test COMMAND ${HV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/hostile_inputs_test.py)
set_tests_properties(hostile_inputs_test PROPERTIES LABELS "unit;hostile" TIMEOUT 900
  ENVIRONMENT "HV_BINARY_ROOT=${CMAKE_BINARY_DIR};HV_SOURCE_ROOT=${HV_SOURCE_ROOT}")
