# phigs::traversal — traversal state list, traverser, symbolic matrices, trace workstation.
add_library(phigs_traversal
  src/traverser.cpp
  src/checksum_observer.cpp
  src/traversal_size.cpp
  src/symbolic_matrix.cpp
  src/trace.cpp
  src/trace_format.cpp
  src/spatial_search.cpp
)
add_library(phigs::traversal ALIAS phigs_traversal)
set_target_properties(phigs_traversal PROPERTIES EXPORT_NAME traversal OUTPUT_NAME phigs_traversal)
target_include_directories(phigs_traversal PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(phigs_traversal PUBLIC phigs_core
  PRIVATE $<BUILD_INTERFACE:phigs_warnings> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
install(TARGETS phigs_traversal EXPORT phigsTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
