cmake_minimum_required(VERSION 3.20)
project(vcrf VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VCRF_BUILD_TESTS "Build the vcrf tests" ON)
option(VCRF_BUILD_BENCHMARKS "Build the ray-kernel micro-benchmarks (when Google Benchmark is found)" ON)
option(VCRF_WARNINGS_AS_ERRORS "Treat warnings as errors (top-level builds only)" ON)
option(VCRF_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (any report aborts)" OFF)
option(VCRF_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
option(VCRF_PRECOMPILE_HEADERS "Precompile the standard library, Eigen, gtest and boost::program_options headers" ON)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(VCRF_TOP_LEVEL ON)
else()
  set(VCRF_TOP_LEVEL OFF)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(xsimd 8 REQUIRED)  # the vectorised batch rays (src/rays/ray_batch*)
find_package(CGAL REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(Threads REQUIRED)
# STEP and IGES import (src/part/cad_import.cpp); Debian's libocct-*-dev 7.6.
find_package(OpenCASCADE REQUIRED)
# Debian's OCCT config names /usr/lib/.../libtbb.so and libtbbmalloc.so in its targets' link interfaces,
# files only libtbb-dev installs; the toolkits already carry their TBB dependency (DT_NEEDED), so library
# paths that do not exist are dropped rather than failing the link.
foreach(toolkit IN LISTS OpenCASCADE_LIBRARIES)
  if(TARGET ${toolkit})
    get_target_property(toolkit_links ${toolkit} INTERFACE_LINK_LIBRARIES)
    if(toolkit_links)
      set(existing_links)
      foreach(link IN LISTS toolkit_links)
        if(NOT (IS_ABSOLUTE "${link}" AND NOT EXISTS "${link}"))
          list(APPEND existing_links "${link}")
        endif()
      endforeach()
      set_target_properties(${toolkit} PROPERTIES INTERFACE_LINK_LIBRARIES "${existing_links}")
    endif()
  endif()
endforeach()

add_library(vcrf_warnings INTERFACE)
target_compile_options(vcrf_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  # GCC 12 reports false -Wrestrict positives inside std::string's operator+ at -O3 (GCC bug 105651),
  # and with the standard headers precompiled false -Wstringop-overflow and -Warray-bounds ones there
  # too (a memcpy bound "between 2^63 and 2^64" in "," + std::string, in 8 files). The sanitized build
  # (clang, ASan) still checks bounds, at run time.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<BOOL:${VCRF_PRECOMPILE_HEADERS}>>:-Wno-stringop-overflow -Wno-array-bounds>)
if(VCRF_TOP_LEVEL AND VCRF_WARNINGS_AS_ERRORS)
  target_compile_options(vcrf_warnings INTERFACE -Werror)
endif()

if(VCRF_SANITIZE)
  # Every report is fatal (-fno-sanitize-recover), so a test that triggers one fails.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# The few translation units that instantiate CGAL's templates (given VCRF_UNINSTRUMENTED_OPTIONS in
# src/CMakeLists.txt and tests/CMakeLists.txt) take most of a build's time, several times as long under
# the sanitizers. OFF compiles them without instrumentation (CI does; docs/hostile-inputs.md says what
# that misses): the rest of the program is checked as before, their code runs uninstrumented.
option(VCRF_SANITIZE_CGAL_SOURCES "With VCRF_SANITIZE: instrument the CGAL-heavy translation units too" ON)
if(VCRF_SANITIZE AND NOT VCRF_SANITIZE_CGAL_SOURCES)
  set(VCRF_UNINSTRUMENTED_OPTIONS -fno-sanitize=all -g0)
else()
  set(VCRF_UNINSTRUMENTED_OPTIONS)
endif()

# Precompiled headers: the standard library and Eigen, which every translation unit parses (1.6 s of
# each compile), and per target what most of its files add (gtest, boost::program_options). Units
# with flags of their own (the CGAL units of a sanitized build, OCCT's) skip them.
set(VCRF_COMMON_PCH <algorithm> <array> <cmath> <cstdio> <filesystem> <functional> <limits> <map> <memory>
  <numbers> <optional> <sstream> <string> <vector> <Eigen/Core> <Eigen/Geometry>)
function(vcrf_precompile target)
  if(VCRF_PRECOMPILE_HEADERS)
    target_precompile_headers(${target} PRIVATE ${VCRF_COMMON_PCH} ${ARGN})
  endif()
endfunction()

add_subdirectory(src)
add_subdirectory(apps)

if(VCRF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VCRF_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()
if(VCRF_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
