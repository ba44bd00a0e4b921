eugene_module(exporters eugene_mocap eugene_scenes ${OpenCV_LIBS})
# SYSTEM: OpenCV 4.6 headers warn under C++20 (enum arithmetic), not our code.
target_include_directories(eugene_exporters SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# assimp stays behind the module's .cpp files (DESIGN §2).
target_link_libraries(eugene_exporters PRIVATE assimp::assimp nlohmann_json::nlohmann_json)
# The frame renderer: OpenGL over EGL (Mesa's surfaceless platform without a
# GPU), MP4 through OpenCV's video writer.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(OpenCV REQUIRED COMPONENTS videoio)
target_link_libraries(eugene_exporters PRIVATE OpenGL::OpenGL OpenGL::EGL opencv_videoio)
# FBX goes through headless Blender (fbx_export.cpp) and its scripts here.
target_compile_definitions(eugene_exporters PRIVATE EUGENE_BLENDER_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/tools/blender")
