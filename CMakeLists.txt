cmake_minimum_required(VERSION 3.25)
project(splkit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SPLKIT_BUILD_TESTS "Build the unit and integration tests" ON)
option(SPLKIT_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
# The simulator (Bullet), the splkit program and everything built on them. The NAO build leaves them out:
# what remains is what the robot runs, and it must build without them.
option(SPLKIT_BUILD_SIM "Build the simulator and the splkit program" ON)
option(SPLKIT_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SPLKIT_WERROR "Treat warnings as errors" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# GCC 12 reports -Wrestrict inside libstdc++'s std::string concatenation at -O2/-O3 (GCC bug 105651, a
# false positive fixed in GCC 13); keep the rest of the warnings fatal.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(SPLKIT_WERROR)
  add_compile_options(-Werror)
endif()
# A unity source #includes the .cpp files, so GCC takes a class that uses one from a file's anonymous
# namespace (a test fixture, a private Impl) for a header's and warns (-Wsubobject-linkage). That cannot
# happen to a file compiled once; the release build, never unity, keeps the warning where it means something.
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-subobject-linkage)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Sources include each other from the repository root: #include "framework/Memory.h".
set(SPLKIT_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(framework)
add_subdirectory(field)
add_subdirectory(motion)
add_subdirectory(perception)
add_subdirectory(teamcomm)
add_subdirectory(behaviour)
add_subdirectory(modules)

if(SPLKIT_BUILD_FUZZ AND SPLKIT_BUILD_SIM)
  add_subdirectory(tests/fuzz)
endif()

if(SPLKIT_BUILD_BENCH AND SPLKIT_BUILD_SIM)
  add_subdirectory(tests/bench)
endif()

if(SPLKIT_BUILD_TESTS AND SPLKIT_BUILD_SIM)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
