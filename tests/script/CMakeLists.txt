phigs_add_test(test_script_parser SOURCES test_parser.cpp LIBS phigs::script)
phigs_add_test(test_script_interpreter SOURCES test_interpreter.cpp LIBS phigs::script)
phigs_add_test(test_script_archive SOURCES test_archive.cpp LIBS phigs::script)
phigs_add_test(test_script_hardening SOURCES test_hardening.cpp LIBS phigs::script)
