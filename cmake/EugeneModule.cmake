# eugene_module(NAME [PUBLIC DEPS...] [PRIVATE DEPS...]): one static library
# per module folder, eugene_NAME (alias Eugene::NAME), built from every .cpp in
# it, with the repository root as include root ("mocap/bvh.h"). PUBLIC: what
# its headers use (other modules, Eigen); PRIVATE: what only its .cpp files use
# (the third-party libraries it wraps, DESIGN §2).
function(eugene_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "PUBLIC;PRIVATE")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(eugene_${name} STATIC ${sources})
  add_library(Eugene::${name} ALIAS eugene_${name})
  target_include_directories(eugene_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(eugene_${name} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
endfunction()

# eugene_test_suite(MODULE DEPS...): one GoogleTest executable per test file
# of a module's test folder (test_<module>_<file>), each test registered with
# ctest. Tests find the repository through EUGENE_SOURCE_DIR and ../shared
# beside it (tests that need it skip when it is absent). The files that feed
# Eugene hostile input get the label "bad-input", which the sanitizer build
# runs (README).
set(EUGENE_BAD_INPUT_TESTS "bad_input|bad_input_mesh|bvh_bad_input|output_safety|output_folder|isolated|mesh_import|scene_loader|files|roadmap_trust|urdf_loader|robot_inspect")
function(eugene_test_suite name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  foreach(source ${sources})
    get_filename_component(stem ${source} NAME_WE)
    string(REGEX REPLACE "_test$" "" stem ${stem})
    if(stem IN_LIST EUGENE_TESTS_LEFT_OUT)
      continue()
    endif()
    set(target test_${name}_${stem})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE eugene_test_support ${ARGN} GTest::gtest_main GTest::gmock)
    # LABELS first, and only when there is one: the discovery script flattens
    # the ENVIRONMENT list, whose second entry would otherwise swallow the
    # next property's name, and drops an empty value.
    set(properties "")
    if(stem MATCHES "^(${EUGENE_BAD_INPUT_TESTS})$")
      list(APPEND properties LABELS bad-input)
      set_property(GLOBAL APPEND PROPERTY EUGENE_BAD_INPUT_TARGETS ${target})
    endif()
    gtest_discover_tests(${target}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      DISCOVERY_TIMEOUT 60
      PROPERTIES ${properties}
                 ENVIRONMENT "EUGENE_SOURCE_DIR=${PROJECT_SOURCE_DIR};EUGENE_BINARY_DIR=${PROJECT_BINARY_DIR}")
  endforeach()
endfunction()

# eugene_benchmark(NAME SOURCE DEPS...): a Google Benchmark program in bench/.
function(eugene_benchmark name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()
