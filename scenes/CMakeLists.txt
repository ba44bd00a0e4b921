eugene_module(scenes eugene_mocap)
# FCL and assimp stay behind the module's .cpp files (DESIGN §2).
target_link_libraries(eugene_scenes PRIVATE fcl assimp::assimp)
target_link_libraries(eugene_scenes PRIVATE yaml-cpp)
target_link_libraries(eugene_scenes PRIVATE nlohmann_json::nlohmann_json)
