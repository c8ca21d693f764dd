cmake_minimum_required(VERSION 3.25)
project(ibvalve VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Heart-valve simulation with the immersed boundary method: fibregen, ibsolve, ibpost")

# ---- build options --------------------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(IB_WERROR   "Treat compiler warnings as errors (CI turns this on)" OFF)
option(IB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(IB_BUILD_TESTS "Build the tests" ON)
option(IB_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(IB_NATIVE "Optimise for this CPU with -march=native (opt-in, see docs/benchmarks.md)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

# Warnings live on one interface target that every project target links, so that
# third-party code and imported targets are not affected.
add_library(ib_warnings INTERFACE)
target_compile_options(ib_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${IB_WERROR}>:-Werror>)
# Every project target gets the same -march, so that Eigen's alignment of fixed-size types
# agrees across translation units (it changes with AVX). Off by default: binaries stay
# portable, and on AVX-512 machines GCC 12 gives false -Wmaybe-uninitialized warnings inside
# avx512fintrin.h (with Eigen), which IB_WERROR turns into errors.
if(IB_NATIVE)
  add_compile_options(-march=native)
endif()
if(IB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies: Debian's packages only (scripts/install-deps.sh) --------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(FFTW REQUIRED)
find_package(Gmsh REQUIRED)
find_package(assimp REQUIRED)
find_package(CGAL REQUIRED)
find_package(VTK REQUIRED COMPONENTS IOXML)   # without components it looks for Qt5

# ---- version header shared by the tools ------------------------------------------------
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                OUTPUT_VARIABLE IB_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE _git_rc)
if(NOT _git_rc EQUAL 0)
  set(IB_GIT_REVISION "unknown")
endif()
configure_file(cmake/version.hpp.in "${PROJECT_BINARY_DIR}/generated/ibvalve/version.hpp" @ONLY)
add_library(ib_version INTERFACE)
target_include_directories(ib_version INTERFACE "${PROJECT_BINARY_DIR}/generated")

# ---- the code, in the order of the data flow --------------------------------------------
add_subdirectory(libfibregen)   # network file, element math, mesh import, network construction
add_subdirectory(libib)         # the IB solver
add_subdirectory(tools)         # fibregen, ibsolve, ibpost

if(IB_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  find_package(GTest REQUIRED)
  include(cmake/ib_add_test.cmake)
  add_subdirectory(tests)
endif()
if(IB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
