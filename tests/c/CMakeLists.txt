# The C binding called from C++: it links the binding's objects statically (phigs_c_objects) to
# reach the C++ session behind them (phigs/c/src/session.hpp).
phigs_add_test(test_c_binding SOURCES test_c_binding.cpp LIBS phigs_c_objects)
target_include_directories(test_c_binding PRIVATE ${PROJECT_SOURCE_DIR}/phigs/c/src)
