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
set(IB_ARCH "auto" CACHE STRING
    "Instruction set: auto (x86-64-v3 where the build machine has it), native, baseline, or an -march value")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

# Warnings live on one interface target that every project target links, so that
# third-party code and imported targets are not affected.
add_library(ib_warnings INTERFACE)
target_compile_options(ib_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${IB_WERROR}>:-Werror>)
# The instruction set. The IB coupling loops are Eigen fixed-size array operations on rows
# of 4 doubles: with AVX2 + FMA (x86-64-v3) one instruction does a row where SSE2 needs two,
# and interpolation drops from 33 to 20 ns per point, the whole step by a quarter
# (docs/benchmarks.md). "auto" takes x86-64-v3 when the build machine runs it (the binaries
# then need such a CPU: this is a code built where it runs), else the compiler's baseline.
# Not -march=native by default: on AVX-512 machines GCC 12 gives false -Wmaybe-uninitialized
# warnings inside avx512fintrin.h (with Eigen), which IB_WERROR turns into errors.
# Every project target gets the same -march, so that
# Eigen's alignment of fixed-size types agrees across translation units.
include(SelectArch)
ib_select_arch("${IB_ARCH}" IB_ARCH_FLAGS)
add_compile_options(${IB_ARCH_FLAGS})
# No silent fusing of a*b + c into one FMA (GCC fuses by default even in ISO C++ mode
# once FMA is available): it breaks exact discrete identities the tests check, e.g.
# dp*ap - dm*am = 0 for a uniform flow in the skew-symmetric convection, and makes results
# depend on the instruction set. Eigen's own kernels still use FMA explicitly.
add_compile_options(-ffp-contract=off)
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
find_package(UMFPACK REQUIRED)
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
