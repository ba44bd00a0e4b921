find_package(OpenCV REQUIRED COMPONENTS core videoio)
eugene_test_suite(render eugene_render)
target_include_directories(test_render_video SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(test_render_video PRIVATE opencv_core opencv_videoio)
