eugene_test_suite(planning eugene_planning)
if(EUGENE_WITH_OMPL)
  # OMPL is the reference for Reeds–Shepp lengths only; the planning library never links it.
  find_package(ompl REQUIRED)
  target_include_directories(test_planning_steering SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(test_planning_steering PRIVATE ${OMPL_LIBRARIES})
endif()
