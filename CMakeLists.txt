cmake_minimum_required(VERSION 3.25)
project(pfsph VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Pairwise-force SPH for droplets on reactor walls")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PFSPH_BUILD_APPS "Build the pfsph program and its output library" ON)
option(PFSPH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PFSPH_WERROR "Treat warnings in project code as errors" ON)
option(PFSPH_NATIVE "Tune for the build machine (-march=native)" OFF)
option(PFSPH_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks in tests/bench if Google Benchmark is found" ON)
option(PFSPH_BUILD_FUZZERS "Build the libFuzzer harnesses in tests/fuzz (clang only; scripts/fuzz.sh)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PfsphWarnings)
include(GNUInstallDirs)
include(PfsphLibrary)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CGAL 5.5 REQUIRED)   # header-only; private to libwall (STL repair, distance queries)

if(PFSPH_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PFSPH_BUILD_FUZZERS needs clang with libFuzzer (configure with CXX=clang++; scripts/fuzz.sh does)")
  endif()
  # Everything is instrumented for coverage and checked by ASan and UBSan; a finding aborts.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(libsph)
add_subdirectory(libwall)
if(PFSPH_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(PFSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PFSPH_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(tests/bench)
  else()
    message(STATUS "Google Benchmark not found: the micro-benchmarks in tests/bench are not built")
  endif()
endif()
if(PFSPH_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# ---- install and export: an outside project does find_package(pfsph) and links pfsph::sph ----
include(CMakePackageConfigHelpers)
install(EXPORT pfsphTargets NAMESPACE pfsph::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pfsph)
configure_package_config_file(cmake/pfsphConfig.cmake.in
        ${CMAKE_CURRENT_BINARY_DIR}/pfsphConfig.cmake
        INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pfsph)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pfsphConfigVersion.cmake
        COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pfsphConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/pfsphConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pfsph)
