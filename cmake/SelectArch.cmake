# ib_select_arch(<choice> <out-var>): the compile options that select the instruction set.
#   auto      -march=x86-64-v3 (AVX2, FMA, BMI2) when the compiler accepts it and the build
#             machine runs it, else nothing (the compiler's baseline)
#   native    -march=native
#   baseline  nothing
#   other     -march=<choice>
include(CheckCXXCompilerFlag)
include(CheckCXXSourceRuns)

function(ib_select_arch choice out)
  if(choice STREQUAL "baseline" OR choice STREQUAL "")
    set(flags "")
  elseif(choice STREQUAL "auto")
    set(flags "")
    check_cxx_compiler_flag(-march=x86-64-v3 IB_COMPILER_HAS_X86_64_V3)
    if(IB_COMPILER_HAS_X86_64_V3 AND NOT CMAKE_CROSSCOMPILING)
      set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
      check_cxx_source_runs([[
        int main() { __builtin_cpu_init(); return __builtin_cpu_supports("x86-64-v3") ? 0 : 1; }
      ]] IB_HOST_RUNS_X86_64_V3)
      if(IB_HOST_RUNS_X86_64_V3)
        set(flags -march=x86-64-v3)
      endif()
    endif()
  elseif(choice STREQUAL "native")
    set(flags -march=native)
  else()
    set(flags -march=${choice})
  endif()
  message(STATUS "IB_ARCH=${choice}: instruction-set options '${flags}'")
  set(${out} "${flags}" PARENT_SCOPE)
endfunction()
