eugene_module(exporters eugene_mocap ${OpenCV_LIBS})
# SYSTEM: OpenCV 4.6 headers warn under C++20 (enum arithmetic), not our code.
target_include_directories(eugene_exporters SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
