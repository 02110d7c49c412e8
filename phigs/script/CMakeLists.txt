# phigs::script — structure programs: parser, interpreter, statement table, archive writer.
add_library(phigs_script
  src/source.cpp
  src/parser.cpp
  src/interpreter.cpp
  src/statements.cpp
  src/archive.cpp
  src/archive_file.cpp
  src/animation_statements.cpp
)
add_library(phigs::script ALIAS phigs_script)
set_target_properties(phigs_script PROPERTIES EXPORT_NAME script OUTPUT_NAME phigs_script)
target_include_directories(phigs_script PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(phigs_script PUBLIC phigs_core phigs_files phigs_animation PRIVATE $<BUILD_INTERFACE:phigs_warnings>)
install(TARGETS phigs_script EXPORT phigsTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
