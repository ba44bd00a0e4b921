find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
set(render_library "")
if(EUGENE_WITH_RENDERER)
  set(render_library eugene_render)  # GLB read back for the cameras' round trip
endif()
eugene_test_suite(exporters eugene_exporters ${render_library})
target_include_directories(test_exporters_velocity_space_plot SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(test_exporters_velocity_space_plot PRIVATE opencv_core opencv_imgcodecs)
