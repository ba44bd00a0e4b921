# FCL, assimp, yaml-cpp and nlohmann-json stay behind the module's .cpp files
# (DESIGN §2); yaml_fields.h, which names yaml-cpp, is private to scenes/.
eugene_module(scenes PUBLIC eugene_core PRIVATE fcl assimp::assimp yaml-cpp nlohmann_json::nlohmann_json)
