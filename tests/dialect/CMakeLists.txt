# The four executables speak one command-line dialect: --help ends with the exit-code table,
# --version prints the version string, both exit 0; -o/--output names the output.
if(TARGET valvegen AND TARGET aortagen AND TARGET fsirun AND TARGET valvemetrics)
  hv_add_gtest(dialect_cli SOURCES dialect_test.cc LIBS hv_common LABELS unit dialect)
  target_compile_definitions(dialect_cli PRIVATE VALVEGEN_EXE="$<TARGET_FILE:valvegen>"
    AORTAGEN_EXE="$<TARGET_FILE:aortagen>" FSIRUN_EXE="$<TARGET_FILE:fsirun>"
    VALVEMETRICS_EXE="$<TARGET_FILE:valvemetrics>")
  add_dependencies(dialect_cli valvegen aortagen fsirun valvemetrics)
endif()
