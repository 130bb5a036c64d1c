cmake_minimum_required(VERSION 3.22)
project(hexable VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)
# GCC 12 reports false -Wrestrict positives inside std::string concatenation at -O2
# (GCC bug 105329); they are not in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

option(HEXABLE_FUZZ "Build libFuzzer targets, everything with ASan and UBSan (needs clang++)" OFF)
option(HEXABLE_BENCH "Build Google Benchmark targets" ON)

# Dependencies: Debian 12 packages only (scripts/install-deps.sh installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NAUTY REQUIRED IMPORTED_TARGET nauty)
find_package(CGAL REQUIRED)
if(HEXABLE_BENCH)
  find_package(benchmark REQUIRED)
endif()

# The checked-in data (tables, small meshes, the HexMe meshes of the tests and claims): tests,
# claims and the CLI's defaults read nothing outside the source tree.
set(HEXABLE_DATA_DIR "${CMAKE_SOURCE_DIR}/data")
# The full HexMe set (a folder of *.vtk tet meshes), read only by the benchmarks that say so;
# empty: those benchmarks report the folder missing and skip.
set(HEXABLE_HEXME_DIR "$ENV{HEXABLE_HEXME_DIR}" CACHE PATH "A folder of HexMe tet meshes for the benchmarks")

# The tests of the workflow scripts run on Debian's interpreter, the one with the packages of
# scripts/install-deps.sh (python3-matplotlib), before any other python3 on the PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()

enable_testing()
include(GoogleTest)
# Everything ctest runs (each folder adds its executables), and nothing else: scripts/test.sh
# builds this target, so a first run does not build the benchmarks.
add_custom_target(ctest_targets)

if(HEXABLE_FUZZ)
  # Everything is instrumented for coverage and the sanitizers; only the fuzz targets get the
  # libFuzzer main, so the same objects serve the fuzzers (scripts/fuzz.sh) and the sanitized
  # unit tests (scripts/sanitize.sh). UBSan findings abort: libFuzzer records them as crashes.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)
add_subdirectory(enumerate)
add_subdirectory(proofs)
add_subdirectory(tools)
add_subdirectory(tests)
add_subdirectory(fuzz)
add_subdirectory(workflow)
if(HEXABLE_BENCH)
  add_subdirectory(bench)
endif()
