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
add_subdirectory(traversal)
foreach(module script cli golden fuzz vtk hardening bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
