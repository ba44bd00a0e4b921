find_package(ompl REQUIRED)
eugene_test_suite(pipeline eugene_pipeline)
# OMPL is the reference for Reeds–Shepp lengths only; the pipeline library never links it.
target_include_directories(test_pipeline_steering SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(test_pipeline_steering PRIVATE ${OMPL_LIBRARIES})
