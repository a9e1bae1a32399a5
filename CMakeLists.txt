cmake_minimum_required(VERSION 3.25)
project(SMArmWorkbench VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Simulate, teach and tune the adaptive control of an SMA-actuated arm")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(SMARM_BUILD_TESTS "Build the test suite" ON)
option(SMARM_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(SMARM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
set(SMARM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined or thread")

# Every target of ours gets the same warnings through this interface library.
add_library(smarm_warnings INTERFACE)
target_compile_options(smarm_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(SMARM_WARNINGS_AS_ERRORS)
  target_compile_options(smarm_warnings INTERFACE -Werror)
endif()
if(SMARM_SANITIZE)
  target_compile_options(smarm_warnings INTERFACE -fsanitize=${SMARM_SANITIZE} -fno-omit-frame-pointer)
  target_link_options(smarm_warnings INTERFACE -fsanitize=${SMARM_SANITIZE})
endif()

find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)

add_subdirectory(core)
add_subdirectory(app)

if(SMARM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(SMARM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
