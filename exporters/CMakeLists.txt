eugene_module(exporters eugene_mocap eugene_scenes ${OpenCV_LIBS})
# SYSTEM: OpenCV 4.6 headers warn under C++20 (enum arithmetic), not our code.
target_include_directories(eugene_exporters SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# assimp stays behind the module's .cpp files (DESIGN §2).
target_link_libraries(eugene_exporters PRIVATE assimp::assimp nlohmann_json::nlohmann_json)
