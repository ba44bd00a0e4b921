# libFuzzer targets, one per parser of user files (EUGENE_FUZZ=ON, clang).
# Run one: build-fuzz/fuzz/fuzz_bvh -max_total_time=300 CORPUS_DIR
function(eugene_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

eugene_fuzzer(fuzz_bvh eugene_mocap)
eugene_fuzzer(fuzz_scene eugene_scenes)
eugene_fuzzer(fuzz_roadmap eugene_planning)
eugene_fuzzer(fuzz_mesh_check eugene_scenes)
eugene_fuzzer(fuzz_urdf eugene_robots)
