# phigs::export — the structure network taken elsewhere: its diagram (the textbook's figure
# 19.3: DOT text from the store, laid out and drawn by Graphviz, Debian's libgvc, found through
# pkg-config; without it only .dot is written), and the network unfolded into a scene tree
# (scene.hpp) written as glTF 2.0 (gltf.hpp), X3D (x3d.hpp) or flattened OBJ + MTL (obj.hpp).
# Depends on core, traversal (the unfolding is a traversal observer), geometry (odd-even fill)
# and animation (its channels, scene_animation.hpp); never on vtk or script.
find_package(nlohmann_json 3 REQUIRED)
add_library(phigs_export
  src/network_graph.cpp
  src/scene.cpp
  src/gltf.cpp
  src/obj.cpp
  src/x3d.cpp
  src/scene_animation.cpp
)
add_library(phigs::export ALIAS phigs_export)
set_target_properties(phigs_export PROPERTIES EXPORT_NAME export OUTPUT_NAME phigs_export)
target_include_directories(phigs_export PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(phigs_export PUBLIC phigs_core phigs_animation
  PRIVATE phigs_traversal phigs_geometry phigs_files $<BUILD_INTERFACE:phigs_warnings>
          $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_compile_features(phigs_export PUBLIC cxx_std_20)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(phigs_gvc QUIET IMPORTED_TARGET libgvc)
endif()
set(PHIGS_EXPORT_WITH_GRAPHVIZ ${phigs_gvc_FOUND} CACHE INTERNAL "phigs::export links libgvc (for phigsConfig.cmake)")
if(phigs_gvc_FOUND)
  target_link_libraries(phigs_export PRIVATE PkgConfig::phigs_gvc)
  target_compile_definitions(phigs_export PRIVATE PHIGS_WITH_GRAPHVIZ=1)
else()
  message(STATUS "phigs::export: libgvc (libgraphviz-dev) not found: network diagrams as .dot only")
endif()
install(TARGETS phigs_export EXPORT phigsTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
