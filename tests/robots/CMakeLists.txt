eugene_test_suite(robots eugene_robots)
# orocos KDL and kdl_parser are an independent forward kinematics, the oracle
# of the robots' FK test only (DESIGN §6); the product never links them.
if(TARGET test_robots_forward_kinematics)
  find_package(orocos_kdl REQUIRED)
  # kdl_parser's own CMake package pulls in the ROS build system (ament):
  # the library and its header are found directly.
  find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
  find_path(KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
  target_include_directories(test_robots_forward_kinematics PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${KDL_PARSER_INCLUDE_DIR})
  target_link_libraries(test_robots_forward_kinematics PRIVATE ${KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES})
endif()
