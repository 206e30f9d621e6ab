cmake_minimum_required(VERSION 3.25)
project(snell VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SNELL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SNELL_WERROR "Treat warnings as errors" OFF)
option(SNELL_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(SNELL_TESTS "Build the tests" ON)
option(SNELL_BENCH "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SnellOptions)

find_package(glm REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(CLI11 REQUIRED)

find_program(RE2C_EXECUTABLE re2c REQUIRED)

# Where snell finds its own include files at run time from the build tree.
set(SNELL_STDLIB_DIR "${CMAKE_CURRENT_SOURCE_DIR}/stdlib")

add_subdirectory(support)
add_subdirectory(grammar)
add_subdirectory(function)
add_subdirectory(scene)
add_subdirectory(interpreter)
add_subdirectory(render)
add_subdirectory(app)

if(SNELL_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_subdirectory(tests)
endif()
if(SNELL_BENCH)
    add_subdirectory(bench)
endif()
