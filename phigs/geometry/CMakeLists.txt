# phigs::geometry — planar geometry the workstations and exporters share: filling contours by
# PHIGS's odd-even rule (the GLU tessellator, which needs no OpenGL context), hatch lines and
# pattern cells.
# Depends on core's point types and GLU only.
# CMake 3.25's FindOpenGL has no GLU component (asking for one fails even with libGLU present);
# it defines OpenGL::GLU whenever it finds the library.
find_package(OpenGL REQUIRED)
if(NOT TARGET OpenGL::GLU)
  message(FATAL_ERROR "phigs::geometry needs GLU (libglu1-mesa-dev)")
endif()
add_library(phigs_geometry
  src/hatch.cpp
  src/plane.cpp
  src/tessellation.cpp
)
add_library(phigs::geometry ALIAS phigs_geometry)
set_target_properties(phigs_geometry PROPERTIES EXPORT_NAME geometry OUTPUT_NAME phigs_geometry)
target_include_directories(phigs_geometry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(phigs_geometry PUBLIC phigs_core PRIVATE OpenGL::GLU $<BUILD_INTERFACE:phigs_warnings>)
target_compile_features(phigs_geometry PUBLIC cxx_std_20)
install(TARGETS phigs_geometry EXPORT phigsTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
