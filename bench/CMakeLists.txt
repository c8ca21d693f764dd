# Google Benchmark programs; bench/run_benchmarks.sh runs the whole-case benchmarks.
