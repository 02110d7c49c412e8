# C++ programs using the library. Built in-tree, and also standalone against an installed
# phigs (`cmake -S examples -B out -DCMAKE_PREFIX_PATH=<prefix>`), which CI does to prove that
# find_package(phigs) works.
cmake_minimum_required(VERSION 3.25)
if(NOT TARGET phigs::traversal)
  project(phigs_examples LANGUAGES C CXX)  # C: VTK's config looks for MPI's C component
  set(CMAKE_CXX_STANDARD 20)
  find_package(phigs REQUIRED OPTIONAL_COMPONENTS vtk)
  enable_testing()
endif()

add_executable(example_19_1 example_19_1.cpp)
target_link_libraries(example_19_1 PRIVATE phigs::traversal)

add_executable(editing_tour editing_tour.cpp)
target_link_libraries(editing_tour PRIVATE phigs::traversal)

add_executable(slerp_vs_euler slerp_vs_euler.cpp)
target_link_libraries(slerp_vs_euler PRIVATE phigs::animation phigs::traversal)

# The examples are documentation that runs: their output is checked.
add_test(NAME example.19_1.prints_the_textbook_table COMMAND example_19_1)
set_tests_properties(example.19_1.prints_the_textbook_table PROPERTIES
  PASS_REGULAR_EXPRESSION "return\\(7->4\\) +\\| L42\\*L41 +\\| G41 +\\| G41\\*L42\\*L41")
add_test(NAME example.editing_tour.runs COMMAND editing_tour)
set_tests_properties(example.editing_tour.runs PROPERTIES
  PASS_REGULAR_EXPRESSION "hand at x=1\\.70711 y=0\\.707107")

# At t = 0.5 SLERP's tip is on the circle; Euler's is 0.2391 off it (|cos 45° + sin 45° − 1|/√3).
add_test(NAME example.slerp_vs_euler.shows_the_euler_detour COMMAND slerp_vs_euler)
set_tests_properties(example.slerp_vs_euler.shows_the_euler_detour PROPERTIES
  PASS_REGULAR_EXPRESSION "0\\.50 \\| \\( 0\\.6667,  0\\.6667, -0\\.3333\\) +0\\.0000 \\| \\( 0\\.7071,  0\\.7071,  0\\.0000\\) +0\\.2391")

if(TARGET phigs::vtk)
  add_executable(offscreen_picture offscreen_picture.cpp)
  target_link_libraries(offscreen_picture PRIVATE phigs::vtk)
  add_test(NAME example.offscreen_picture.draws_the_square COMMAND offscreen_picture
           ${CMAKE_CURRENT_BINARY_DIR}/offscreen_picture.png)
  set_tests_properties(example.offscreen_picture.draws_the_square PROPERTIES
    PASS_REGULAR_EXPRESSION "\\(200x200\\), pixel \\(50,50\\) = 255,0,0")
  add_executable(vector_picture vector_picture.cpp)
  target_link_libraries(vector_picture PRIVATE phigs::vtk)
  add_test(NAME example.vector_picture.writes_a_pdf COMMAND vector_picture
           ${CMAKE_CURRENT_BINARY_DIR}/vector_picture.pdf)
  set_tests_properties(example.vector_picture.writes_a_pdf PROPERTIES
    PASS_REGULAR_EXPRESSION "vector_picture\\.pdf: 1 area, 0 strokes, 1 text run")
endif()

# The same programs in C, on the ISO C binding.
if(TARGET phigs::c)
  add_subdirectory(c)
endif()
