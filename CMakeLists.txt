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
option(CODI_FUZZ "Build the libFuzzer harnesses (clang)" OFF)
set(CODI_SANITIZE "" CACHE STRING
    "Sanitizers for the whole build: empty, 'address,undefined' or 'thread' (clang or gcc)")
# Grid sizes for which a Verilator model of the RTL is built (XxYxZ).
set(CODI_VERILATOR_SIZES "1x1x1;5x5x5;7x3x5;8x8x8;24x24x24" CACHE STRING
    "Sizes of the Verilator models to build")

if(CODI_SANITIZE)
  add_compile_options(-fsanitize=${CODI_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${CODI_SANITIZE})
endif()
if(CODI_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CODI_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++)")
  endif()
  # Coverage for libFuzzer in every library; each harness links the fuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(CodiWarnings)

set(CODI_RTL_DIR ${PROJECT_SOURCE_DIR}/rtl)

if(CODI_BUILD_TESTS)
  enable_testing()
endif()

# Numbers are formatted by fmt (Debian: libfmt-dev), JSON written and read by nlohmann-json
# (nlohmann-json3-dev), for every folder below.
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# MPI (Debian: libopenmpi-dev) spreads codi's batches over ranks; without it codi runs on one.
option(CODI_MPI "Use MPI when it is found" ON)
if(CODI_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C interface only
  find_package(MPI COMPONENTS CXX)
endif()

add_subdirectory(rtl)
add_subdirectory(common)
add_subdirectory(format)
add_subdirectory(robot)
add_subdirectory(sim)
add_subdirectory(analysis)
add_subdirectory(host)
add_subdirectory(platform)
if(CODI_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(CODI_BUILD_BENCH)
  add_subdirectory(bench)
endif()
