# OpenCV draws the plots and top views; assimp writes glTF (DESIGN §2): both
# stay behind the module's .cpp files.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
eugene_module(exporters PUBLIC eugene_locomotion eugene_robots eugene_scenes
              PRIVATE opencv_core opencv_imgproc opencv_imgcodecs assimp::assimp nlohmann_json::nlohmann_json)
target_include_directories(eugene_exporters SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
if(EUGENE_WITH_FBX)
  target_compile_definitions(eugene_exporters PRIVATE EUGENE_WITH_FBX)
endif()
