cmake_minimum_required(VERSION 3.25)
project(eugene VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(EUGENE_WERROR "Treat warnings as errors (on in CI)" OFF)
option(EUGENE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EUGENE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(EUGENE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(EUGENE_WITH_RENDERER "Build render/ (OpenGL over EGL) and the render and compare commands" ON)
option(EUGENE_WITH_FBX "FBX export through headless Blender (--format fbx)" ON)
option(EUGENE_WITH_OMPL "Build the OMPL peers of the benchmarks and the Reeds-Shepp reference test" ON)
option(EUGENE_FUZZ "Build the libFuzzer targets in fuzz/ (clang++-19; scripts/setup.sh --fuzz installs it)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # g++ 12 reports -Wrestrict inside std::string's own inlined code (GCC bug
  # 105651), a false positive that -Werror would turn into a failed build.
  add_compile_options(-Wno-restrict)
endif()
if(EUGENE_WERROR)
  add_compile_options(-Werror)
endif()
if(EUGENE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "EUGENE_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++-19")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(EUGENE_SANITIZE)
  # g++ 12's flow analysis misreads its own instrumented library code
  # (std::regex, std::function) as uninitialized reads.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fcl REQUIRED)
find_package(assimp 5.2 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)

include(cmake/EugeneModule.cmake)

# Eugene finds its data at run time in share/eugene beside or above the
# executable (core/data_dir.h): the build tree links it there, an install
# copies it under the prefix.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/eugene)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/assets ${PROJECT_BINARY_DIR}/share/eugene/assets SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/tools/blender ${PROJECT_BINARY_DIR}/share/eugene/blender SYMBOLIC)

# Modules, in their one-way order of use (docs/architecture.md).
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

if(EUGENE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(EUGENE_FUZZ)
  add_subdirectory(fuzz)
endif()
if(EUGENE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

install(TARGETS eugene RUNTIME DESTINATION bin)
install(DIRECTORY assets/ DESTINATION share/eugene/assets)
install(DIRECTORY tools/blender/ DESTINATION share/eugene/blender)
