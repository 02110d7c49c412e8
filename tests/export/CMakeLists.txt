find_package(nlohmann_json 3 REQUIRED)
phigs_add_test(test_export SOURCES test_network_graph.cpp test_scene.cpp test_obj.cpp
  LIBS phigs::export phigs::script phigs::traversal nlohmann_json::nlohmann_json)
