# Google Benchmark programs; bench/run_benchmarks.sh runs the whole-case benchmarks.
add_executable(bench_network_io bench_network_io.cpp)
target_link_libraries(bench_network_io PRIVATE fg::network benchmark::benchmark ib_warnings)
