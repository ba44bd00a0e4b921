find_package(ompl REQUIRED)
eugene_test_suite(planning eugene_planning)
# OMPL is the reference for Reeds–Shepp lengths only; the planning library never links it.
target_include_directories(test_planning_steering SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(test_planning_steering PRIVATE ${OMPL_LIBRARIES})
