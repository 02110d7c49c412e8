# phigs::files — how phigs reads and writes files: atomic replacement that keeps the target's
# mode, follows links and writes special files directly; bounded reads; archive locks.
# POSIX and the standard library only, so script, vtk and cli can all use it (it uses none).
add_library(phigs_files
  src/output_file.cpp
  src/input_file.cpp
  src/file_lock.cpp
  src/file_name.cpp
  src/markup_text.cpp
)
add_library(phigs::files ALIAS phigs_files)
set_target_properties(phigs_files PROPERTIES EXPORT_NAME files OUTPUT_NAME phigs_files)
target_include_directories(phigs_files PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(phigs_files PRIVATE $<BUILD_INTERFACE:phigs_warnings>)
target_compile_features(phigs_files PUBLIC cxx_std_20)
install(TARGETS phigs_files EXPORT phigsTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
