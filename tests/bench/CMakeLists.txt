# SPDX-License-Identifier: GPL-2.0-or-later
# Benchmarks (Google Benchmark), built by default and never run by CTest, since a time is only meaningful as a
# ratio against a baseline in the same run: tests/bench/run.sh runs them all (docs/performance.md).
add_executable(mathc_bench evaluate_bench.cpp trials_bench.cpp)
target_link_libraries(mathc_bench PRIVATE mathc::proofs benchmark::benchmark benchmark::benchmark_main)
mathc_setup_target(mathc_bench)
