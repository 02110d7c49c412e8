phigs_add_test(test_cli SOURCES test_cli.cpp test_text_diff.cpp LIBS phigs::cli)

# Files read and written (issue 10); some tests run the real executable in a process of its own.
phigs_add_test(test_files SOURCES test_files.cpp LIBS phigs::cli phigs::files)
target_compile_definitions(test_files PRIVATE PHIGS_BINARY="$<TARGET_FILE:phigs>")
add_dependencies(test_files phigs)
if(TARGET phigs_vtk)
  target_compile_definitions(test_files PRIVATE PHIGS_TEST_WITH_VTK=1)
endif()

# The real executable: version and usage exit codes.
add_test(NAME PhigsCli.VersionFlagPrintsTheVersion COMMAND phigs --version)
set_tests_properties(PhigsCli.VersionFlagPrintsTheVersion PROPERTIES PASS_REGULAR_EXPRESSION "^phigs ${PROJECT_VERSION}")
add_test(NAME PhigsCli.MissingSubcommandIsAUsageError COMMAND phigs)
set_tests_properties(PhigsCli.MissingSubcommandIsAUsageError PROPERTIES WILL_FAIL TRUE)
