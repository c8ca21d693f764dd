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
