include(GoogleTest)
add_library(eugene_test_support STATIC support/test_paths.cpp)
target_include_directories(eugene_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eugene_test_support PUBLIC eugene_core GTest::gtest)

add_subdirectory(core)
add_subdirectory(mocap)
add_subdirectory(app)
