# Benchmarks: built with the project, run by hand (see README "Benchmarks").
eugene_benchmark(bench_collision bench_collision.cpp eugene_scenes)
eugene_benchmark(bench_steering bench_steering.cpp eugene_planning)
# OMPL is the Reeds–Shepp peer of this benchmark only; the pipeline library never links it.
find_package(ompl REQUIRED)
target_include_directories(bench_steering SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(bench_steering PRIVATE ${OMPL_LIBRARIES})
eugene_benchmark(bench_velocity_space bench_velocity_space.cpp eugene_locomotion)
eugene_benchmark(bench_bvh bench_bvh.cpp eugene_mocap)
target_compile_definitions(bench_bvh PRIVATE EUGENE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
eugene_benchmark(bench_arm_ik bench_arm_ik.cpp eugene_kinematics)
eugene_benchmark(bench_locomotion bench_locomotion.cpp eugene_locomotion)
target_compile_definitions(bench_locomotion PRIVATE EUGENE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# OMPL's PRM, LazyPRM and RRTConnect are the peers of the planning core here only.
eugene_benchmark(bench_planner bench_planner.cpp eugene_planning)
target_include_directories(bench_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(bench_planner PRIVATE ${OMPL_LIBRARIES})
eugene_benchmark(bench_renderer bench_renderer.cpp eugene_render)
target_compile_definitions(bench_renderer PRIVATE EUGENE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
