cmake_minimum_required(VERSION 3.25)
project(tgrsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TGRSIM_BUILD_TESTS "Build the unit tests" ON)
option(TGRSIM_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(TGRSIM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(TGRSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(cmake/TgrsimOptions.cmake)

find_package(Threads REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(common)
add_subdirectory(assignment)
add_subdirectory(camera_model)
add_subdirectory(dataset)
add_subdirectory(metrics)
add_subdirectory(sim)
add_subdirectory(scenarios)
add_subdirectory(apps)

if(TGRSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(TGRSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
