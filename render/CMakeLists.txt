# The frame renderer: OpenGL over EGL (Mesa's surfaceless platform without a
# GPU), PNG and MP4 through OpenCV, GLB reading through assimp; all behind the
# module's .cpp files.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio quality)
eugene_module(render PUBLIC eugene_exporters
              PRIVATE OpenGL::OpenGL OpenGL::EGL opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio
                      opencv_quality assimp::assimp)
target_include_directories(eugene_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
