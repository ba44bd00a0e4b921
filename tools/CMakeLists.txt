# Programs that generate the project's own assets.

# The walking model behind assets/motion/ (a library so tests can regenerate it).
add_library(eugene_gaitgen STATIC gaitgen/gait_curves.cpp gaitgen/mannequin.cpp gaitgen/gait_model.cpp
                                  gaitgen/clip_stats.cpp gaitgen/library.cpp)
target_include_directories(eugene_gaitgen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eugene_gaitgen PUBLIC eugene_locomotion)

add_executable(eugene-gaitgen gaitgen/main.cpp)
target_link_libraries(eugene-gaitgen PRIVATE eugene_gaitgen)
set_target_properties(eugene-gaitgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
