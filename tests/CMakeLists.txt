find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per module; test names are Fixture.Behaviour sentences.
function(phigs_add_test name)
  cmake_parse_arguments(ARG "" "ENVIRONMENT_MODIFICATION" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main phigs_warnings)
  set(extra "")
  if(ARG_ENVIRONMENT_MODIFICATION)
    set(extra ENVIRONMENT_MODIFICATION "${ARG_ENVIRONMENT_MODIFICATION}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "PHIGS_SOURCE_DIR=${PROJECT_SOURCE_DIR}" ${extra})
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(animation)
add_subdirectory(export)
add_subdirectory(traversal)
foreach(module script cli golden fuzz vtk hardening bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
if(TARGET phigs_c)
  add_subdirectory(c)
endif()

# The style checks of the ci preset: clang-tidy with the project's .clang-tidy over every source
# file of the library and the tools (not the generated ones in the build tree).
if(PHIGS_STYLE_CHECKS)
  find_program(PHIGS_RUN_CLANG_TIDY NAMES run-clang-tidy run-clang-tidy-14 REQUIRED)
  add_test(NAME Style.ClangTidy
    COMMAND ${PHIGS_RUN_CLANG_TIDY} -quiet -j 2 -p ${PROJECT_BINARY_DIR} "^${PROJECT_SOURCE_DIR}/phigs/.*\\.cpp$")
  set_tests_properties(Style.ClangTidy PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE)
  # The layout of every C++ source and header (.clang-format); the legacy C programs and the C
  # binding's headers keep the layout of the binding's own documents and are left out.
  find_program(PHIGS_CLANG_FORMAT NAMES clang-format clang-format-14 REQUIRED)
  file(GLOB_RECURSE phigs_formatted_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/phigs/*.cpp ${PROJECT_SOURCE_DIR}/phigs/*.hpp
    ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp
    ${PROJECT_SOURCE_DIR}/examples/*.cpp ${PROJECT_SOURCE_DIR}/examples/*.hpp)
  list(FILTER phigs_formatted_sources EXCLUDE REGEX "/node_modules/")
  add_test(NAME Style.ClangFormat
    COMMAND ${PHIGS_CLANG_FORMAT} --dry-run -Werror --style=file ${phigs_formatted_sources}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
