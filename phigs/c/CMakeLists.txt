# phigs::c — the ISO C binding (ISO/IEC 9593-4): <phigs/phigs.h> (and <phigs.h>), implemented
# in C++ over core, traversal, script (archive files) and (when built) vtk. Nothing depends on it.
#
# It is a SHARED library, libphigs.so, that absorbs the static phigs libraries it is built on
# (compiled position-independent for it): a C program links `-lphigs` alone, not the C++
# runtime, VTK, cairo and the rest (pkg-config's Libs stays one line). Only the binding's
# functions are exported (-fvisibility=hidden, --exclude-libs). The tests link the same
# objects statically (phigs_c_objects) so that they can reach the C++ session behind them.
set(phigs_c_absorbed phigs_core phigs_traversal phigs_script phigs_animation phigs_files)
if(TARGET phigs_vtk)
  list(APPEND phigs_c_absorbed phigs_vtk phigs_geometry)
endif()
set_target_properties(${phigs_c_absorbed} PROPERTIES POSITION_INDEPENDENT_CODE ON)
# -fPIC alone lets every call to a function with external linkage be interposed, so GCC stops
# inlining them within a file: the traverser ran 8 % more instructions (callgrind, phigs bench
# of the (10,5) network). Nothing interposes phigs's own functions.
foreach(target IN LISTS phigs_c_absorbed)
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-semantic-interposition>)
endforeach()

add_library(phigs_c_objects OBJECT src/binding.cpp src/binding_input.cpp src/binding_description.cpp)
set_target_properties(phigs_c_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(phigs_c_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(phigs_c_objects PUBLIC phigs_traversal phigs_script PRIVATE $<BUILD_INTERFACE:phigs_warnings>)
if(TARGET phigs_vtk)
  target_link_libraries(phigs_c_objects PUBLIC phigs_vtk)
  target_compile_definitions(phigs_c_objects PRIVATE PHIGS_C_WITH_VTK)
endif()

add_library(phigs_c SHARED $<TARGET_OBJECTS:phigs_c_objects>)
add_library(phigs::c ALIAS phigs_c)
set_target_properties(phigs_c PROPERTIES EXPORT_NAME c OUTPUT_NAME phigs
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(phigs_c PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(phigs_c PRIVATE phigs_traversal phigs_script $<$<TARGET_EXISTS:phigs_vtk>:phigs_vtk>)
target_link_options(phigs_c PRIVATE LINKER:--exclude-libs,ALL)
install(TARGETS phigs_c EXPORT phigsTargets)
install(FILES include/phigs.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES include/phigs/phigs.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/phigs)

# pkg-config: `cc prog.c $(pkg-config --cflags --libs phigs)`; the run path lets the program
# find libphigs.so without LD_LIBRARY_PATH.
configure_file(phigs.pc.in ${CMAKE_CURRENT_BINARY_DIR}/phigs.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/phigs.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
