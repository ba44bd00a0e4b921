file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(eugene ${sources})
target_link_libraries(eugene PRIVATE eugene_pipeline eugene_exporters eugene_render nlohmann_json::nlohmann_json)
target_compile_definitions(eugene PRIVATE EUGENE_VERSION="${PROJECT_VERSION}"
                                         EUGENE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
set_target_properties(eugene PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
