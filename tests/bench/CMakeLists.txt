# SPDX-License-Identifier: GPL-2.0-or-later
# Benchmarks (Google Benchmark), built by default and never run by CTest, since a time is only meaningful as a
# ratio against a baseline in the same run: tests/bench/run.sh runs them all (docs/performance.md).
add_executable(mathc_bench evaluate_bench.cpp trials_bench.cpp trials_peer.cpp)
# The trials' strongest peer, vectorized for the CPU it runs on: the target the shipped, portable evaluator is held to.
set_source_files_properties(trials_peer.cpp PROPERTIES COMPILE_OPTIONS "-O3;-march=native")
target_link_libraries(mathc_bench PRIVATE mathc::proofs benchmark::benchmark benchmark::benchmark_main)
mathc_setup_target(mathc_bench)

# The plugin interface's rate, with a plugin of tests/conform/ (built where the tests are).
if(TARGET conform-good)
  target_sources(mathc_bench PRIVATE conform_bench.cpp)
  target_compile_definitions(mathc_bench PRIVATE MATHC_BENCH_PLUGIN="$<TARGET_FILE:conform-good>")
  target_link_libraries(mathc_bench PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(mathc_bench conform-good)
endif()
