# 3.22 for gtest_discover_tests(TEST_FILTER) (tests/CMakeLists.txt); Debian 12 has 3.25, which
# CMakePresets.json needs.
cmake_minimum_required(VERSION 3.22)
project(polydem VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: the engine is useless when built without optimisation.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every library from Debian's packages, found by its own CMake config: no vendored copies.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS thread)
find_package(CGAL REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonMisc IOCore IOXML)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

# Bit-identical results for any thread count also need the compiler not to fuse a*b+c
# differently in different inlining contexts (ARCHITECTURE.md section 3).
add_compile_options(-Wall -Wextra -ffp-contract=off)

# Vector instructions: sse2, x86-64's baseline, runs on any x86-64 machine; avx2 (Haswell, Zen and
# later) lets the compiler use three-operand instructions, which need no register copies and ran
# heptagons faster (bench/HISTORY.md, "CMakeLists.txt: POLYDEM_SIMD=avx2"). Never FMA: a fused
# multiply-add rounds once where the portable build rounds twice, and the two builds must give
# the same bits (.ci/simd_identity.sh checks that they do).
set(POLYDEM_SIMD "sse2" CACHE STRING "x86-64 vector instructions: sse2 (portable) or avx2 (faster, same results)")
set_property(CACHE POLYDEM_SIMD PROPERTY STRINGS sse2 avx2)
if(POLYDEM_SIMD STREQUAL "avx2")
  add_compile_options(-mavx2 -mno-fma)
elseif(NOT POLYDEM_SIMD STREQUAL "sse2")
  message(FATAL_ERROR "POLYDEM_SIMD=${POLYDEM_SIMD}: give sse2 (the portable default) or avx2")
endif()
add_compile_definitions(POLYDEM_SIMD_NAME="${POLYDEM_SIMD}")
include(cmake/sanitizers.cmake)

add_subdirectory(engine)
add_subdirectory(plugins)
add_subdirectory(engine/app)
# The Python module (docs/python.md); needs pybind11-dev and python3-dev.
option(POLYDEM_PYTHON "build the Python module polydem" ON)
if(POLYDEM_PYTHON)
  add_subdirectory(python)
endif()

enable_testing()
add_subdirectory(tests)
