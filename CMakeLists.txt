cmake_minimum_required(VERSION 3.25)
project(phigs VERSION 0.1.0
        DESCRIPTION "PHIGS (ISO 9592) structure store, traversal and VTK workstation"
        LANGUAGES C CXX)  # C: the C binding's examples and header checks

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PHIGS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PHIGS_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(PHIGS_BUILD_EXAMPLES "Build the C++ example programs" ON)
option(PHIGS_WITH_VTK "Build the VTK workstation (phigs::vtk)" ON)
option(PHIGS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The C binding is a shared library that absorbs the static ones, which are then compiled
# position-independent (-fPIC); OFF builds neither.
option(PHIGS_BUILD_C_BINDING "Build the ISO C binding (phigs::c, libphigs.so, pkg-config phigs)" ON)

if(PHIGS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The libFuzzer targets (clang only, tests/fuzz). Every library is compiled with libFuzzer's
# coverage instrumentation too: without it the fuzzer sees only its own harness and mutates blind.
option(PHIGS_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(PHIGS_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PHIGS_BUILD_FUZZERS needs clang (libFuzzer); the compiler is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
find_package(glm REQUIRED)

# Warnings for our own targets only (never for users of the installed package).
add_library(phigs_warnings INTERFACE)
target_compile_options(phigs_warnings INTERFACE
  $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)
# The CI build (preset ci) turns every warning of our own code into an error, so none lands.
option(PHIGS_WERROR "Treat warnings in phigs's own code as errors" OFF)
option(PHIGS_STYLE_CHECKS "Test the library and tool sources with clang-tidy (.clang-tidy)" OFF)
if(PHIGS_WERROR)
  target_compile_options(phigs_warnings INTERFACE $<BUILD_INTERFACE:-Werror>)
endif()

# One folder = one target; dependencies point one way:
#   core <- traversal <- vtk <- cli; core <- geometry (odd-even fill, GLU) <- vtk;
#   core <- animation (sensors, interpolators, routes: they edit the store) <- script <- cli;
#   traversal <- cli (traces);
#   core <- traversal <- export (the network diagram, Graphviz if found; glTF, X3D, OBJ; uses geometry
#   and animation) <- cli;
#   and files (how files are read and written,
#   standard library and POSIX only) used by script, vtk and cli;
#   {core, traversal, script, vtk} <- c (the ISO C binding, libphigs.so); nothing depends on c
add_subdirectory(phigs/files)
add_subdirectory(phigs/core)
add_subdirectory(phigs/geometry)
add_subdirectory(phigs/animation)
add_subdirectory(phigs/traversal)
add_subdirectory(phigs/export)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/phigs/script/CMakeLists.txt)
  add_subdirectory(phigs/script)
endif()
if(PHIGS_WITH_VTK AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/phigs/vtk/CMakeLists.txt)
  add_subdirectory(phigs/vtk)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/phigs/cli/CMakeLists.txt)
  add_subdirectory(phigs/cli)
endif()
if(PHIGS_BUILD_C_BINDING)
  add_subdirectory(phigs/c)
endif()

if(PHIGS_BUILD_TESTS)
  enable_testing()  # before examples/: their output checks are tests too
endif()
if(PHIGS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PHIGS_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# Install and export so that find_package(phigs) works for users.
include(CMakePackageConfigHelpers)
install(EXPORT phigsTargets NAMESPACE phigs:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/phigs)
configure_package_config_file(phigs/phigsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/phigsConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/phigs)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/phigsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/phigsConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/phigsConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/phigs)
