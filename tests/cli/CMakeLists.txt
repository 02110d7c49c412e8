phigs_add_test(test_cli SOURCES test_cli.cpp test_text_diff.cpp LIBS phigs::cli)

# The real executable: version and usage exit codes.
add_test(NAME PhigsCli.VersionFlagPrintsTheVersion COMMAND phigs --version)
set_tests_properties(PhigsCli.VersionFlagPrintsTheVersion PROPERTIES PASS_REGULAR_EXPRESSION "^phigs ${PROJECT_VERSION}")
add_test(NAME PhigsCli.MissingSubcommandIsAUsageError COMMAND phigs)
set_tests_properties(PhigsCli.MissingSubcommandIsAUsageError PROPERTIES WILL_FAIL TRUE)
