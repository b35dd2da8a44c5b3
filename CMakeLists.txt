cmake_minimum_required(VERSION 3.20)
project(codi LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CODI_WERROR "Treat compiler warnings in the project's own code as errors" OFF)
option(CODI_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(CODI_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
# Grid sizes for which a Verilator model of the RTL is built (XxYxZ).
set(CODI_VERILATOR_SIZES "1x1x1;5x5x5;7x3x5;8x8x8;24x24x24" CACHE STRING
    "Sizes of the Verilator models to build")

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(CodiWarnings)

set(CODI_RTL_DIR ${PROJECT_SOURCE_DIR}/rtl)

if(CODI_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(rtl)
add_subdirectory(common)
add_subdirectory(format)
add_subdirectory(robot)
add_subdirectory(sim)
add_subdirectory(host)
if(CODI_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(CODI_BUILD_BENCH)
  add_subdirectory(bench)
endif()
