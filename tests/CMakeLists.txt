include(GoogleTest)
add_library(eugene_test_support STATIC support/test_paths.cpp)
target_include_directories(eugene_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eugene_test_support PUBLIC eugene_core GTest::gtest)
# Defaults for running a test binary by hand; ctest also sets them in the environment.
target_compile_definitions(eugene_test_support PRIVATE EUGENE_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}"
                                                       EUGENE_BINARY_DIR_DEFAULT="${PROJECT_BINARY_DIR}")

# The parts a build may leave out (README, building options): tests of
# what is there run, the rest are not built.
foreach(part RENDERER FBX OMPL)
  if(EUGENE_WITH_${part})
    add_compile_definitions(EUGENE_WITH_${part})
  endif()
endforeach()
if(NOT EUGENE_WITH_RENDERER)
  set(EUGENE_TESTS_LEFT_OUT golden_scenes renderer image_compare video)
endif()

add_subdirectory(core)
add_subdirectory(mocap)
add_subdirectory(kinematics)
add_subdirectory(locomotion)
add_subdirectory(scenes)
add_subdirectory(robots)
add_subdirectory(planning)
add_subdirectory(pipeline)
add_subdirectory(exporters)
if(EUGENE_WITH_RENDERER)
  add_subdirectory(render)
endif()
add_subdirectory(jobs)
add_subdirectory(app)
add_subdirectory(tools)

# What the sanitizer run of the bad-input tests needs built (README):
# `cmake --build BUILD --target bad-input-tests`.
get_property(bad_input_targets GLOBAL PROPERTY EUGENE_BAD_INPUT_TARGETS)
add_custom_target(bad-input-tests)
add_dependencies(bad-input-tests eugene ${bad_input_targets})
