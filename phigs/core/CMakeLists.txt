# phigs::core — central structure store, elements, matrix utilities, errors.
# Depends only on the standard library and GLM.
add_library(phigs_core
  src/error.cpp
  src/matrix.cpp
  src/half_space.cpp
  src/element.cpp
  src/gdp.cpp
  src/number_text.cpp
  src/colour_model.cpp
  src/workstation.cpp
  src/bundles.cpp
  src/structure_store.cpp
  src/phigs.cpp
  src/input.cpp
  src/workstation_description.cpp
)
add_library(phigs::core ALIAS phigs_core)
set_target_properties(phigs_core PROPERTIES EXPORT_NAME core OUTPUT_NAME phigs_core)
target_include_directories(phigs_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(phigs_core PUBLIC glm::glm PRIVATE $<BUILD_INTERFACE:phigs_warnings>)
target_compile_features(phigs_core PUBLIC cxx_std_20)
install(TARGETS phigs_core EXPORT phigsTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
