# SPDX-License-Identifier: GPL-2.0-or-later
# Benchmarks (Google Benchmark): built with -DMATHC_BUILD_BENCHMARKS=ON, never run by CTest, since a time is
# only meaningful as a ratio against a baseline in the same process.
find_package(benchmark REQUIRED)
add_executable(mathc_bench evaluate_bench.cpp)
target_link_libraries(mathc_bench PRIVATE mathc::core benchmark::benchmark)
mathc_setup_target(mathc_bench)
