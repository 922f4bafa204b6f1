# The whole tree is clang-formatted (.clang-format): a file that is not fails this test.
add_test(NAME format_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${HV_SOURCE_ROOT})
set_tests_properties(format_check PROPERTIES LABELS "unit;format" TIMEOUT 300)
