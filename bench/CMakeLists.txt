# Google Benchmark programs (figures and the commands that made them: docs/benchmarks.md).
add_executable(bench_network_io bench_network_io.cpp)
target_link_libraries(bench_network_io PRIVATE fg::network benchmark::benchmark ib_warnings)

# ib::core (issue 4): FFT round trips, spreading/interpolation per point, whole IB steps.
foreach(_b bench_fft bench_coupling bench_step)
  add_executable(${_b} ${_b}.cpp)
  target_link_libraries(${_b} PRIVATE ib::core benchmark::benchmark ib_warnings)
endforeach()
target_link_libraries(bench_step PRIVATE ib::forces)

# ibpost (issue 5): one 1e6-element frame processed and written.
add_executable(bench_ibpost bench_ibpost.cpp)
target_link_libraries(bench_ibpost PRIVATE fg::post benchmark::benchmark ib_warnings)

# fibregen (issue 3): import, checks, build, hash and CBOR write of a 1e6-quad .msh.
add_executable(bench_fibregen bench_fibregen.cpp)
target_link_libraries(bench_fibregen PRIVATE fg::fibregen benchmark::benchmark fmt::fmt ib_warnings)

# ib::forces, ib::statics (issues 4 and 7): force models per segment/element/point and the
# static membrane solve; the membranes come from the tests' quad-net helpers.
add_executable(bench_forces bench_forces.cpp
  ${PROJECT_SOURCE_DIR}/tests/libib/forces/quad_net.cpp
  ${PROJECT_SOURCE_DIR}/tests/libib/statics/membrane_cases.cpp)
target_include_directories(bench_forces PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/libib/forces ${PROJECT_SOURCE_DIR}/tests/libib/statics)
target_link_libraries(bench_forces PRIVATE ib::statics benchmark::benchmark ib_warnings)

# Whole-case benchmarks (issue 9): bench/cases.py runs ibsolve (and gmsh + fibregen) on
# Taylor-Green, the Laplace sphere, the clamped membrane and the mitral valve (static over mesh
# sizes, flow 4 over grids; and fibregen's and ibpost's stages, each on and off, on the mitral
# valve) and writes docs/benchmarks-cases.md.
# CI runs only its --smoke variant (tiny grids, < 60 s): the script runs end to end and the
# errors fall under refinement where they must. It writes into its own folder of the build.
find_program(IB_BENCH_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(IB_BENCH_GMSH gmsh)
if(IB_BUILD_TESTS AND IB_BENCH_PYTHON AND IB_BENCH_GMSH AND TARGET ibsolve AND TARGET fibregen)
  set(_smoke_dir "${CMAKE_CURRENT_BINARY_DIR}/cases_smoke")
  add_test(NAME bench.cases_smoke
           COMMAND "${IB_BENCH_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/cases.py" --smoke
                   --tools "$<TARGET_FILE_DIR:ibsolve>" --out "${_smoke_dir}/out" --work "${_smoke_dir}/work")
  set_tests_properties(bench.cases_smoke PROPERTIES LABELS "unit;bench" TIMEOUT 180)
  # bench/flow_study.py end to end on a tiny grid (~10 s): networks, scene, run, report.
  set(_flow_dir "${CMAKE_CURRENT_BINARY_DIR}/flow_study_smoke")
  add_test(NAME bench.flow_study_smoke
           COMMAND "${IB_BENCH_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/flow_study.py" --valves mitral --flows 4
                   --grid 16 16 32 --end 0.01 --tools "$<TARGET_FILE_DIR:ibsolve>" --work "${_flow_dir}/work"
                   --report "${_flow_dir}/flow-study.md")
  set_tests_properties(bench.flow_study_smoke PROPERTIES LABELS "unit;bench" TIMEOUT 180)
  # bench/cycles_study.py end to end: two 10 ms cycles on a tiny grid, analysed cycle by cycle.
  set(_cycles_dir "${CMAKE_CURRENT_BINARY_DIR}/cycles_study_smoke")
  add_test(NAME bench.cycles_study_smoke
           COMMAND "${IB_BENCH_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/cycles_study.py" --smoke
                   --tools "$<TARGET_FILE_DIR:ibsolve>" --work "${_cycles_dir}")
  set_tests_properties(bench.cycles_study_smoke PROPERTIES LABELS "unit;bench" TIMEOUT 180)
  # bench/aortic_pressure_sweep.py end to end (~5 s): one short static-ib run on 16^3.
  add_test(NAME bench.aortic_pressure_sweep_smoke
           COMMAND "${IB_BENCH_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/aortic_pressure_sweep.py" --smoke
                   --tools "$<TARGET_FILE_DIR:ibsolve>" --work "${CMAKE_CURRENT_BINARY_DIR}/aortic_sweep_smoke")
  set_tests_properties(bench.aortic_pressure_sweep_smoke PROPERTIES LABELS "unit;bench" TIMEOUT 180)
endif()
