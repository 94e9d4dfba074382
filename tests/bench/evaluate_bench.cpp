// SPDX-License-Identifier: GPL-2.0-or-later
// tests/bench/evaluate_bench.cpp: the numeric evaluator walking the tree once for a batch of trials, against the
// baseline of one walk per trial, in the same process. Read the ratio of the two times per trial, not the
// times themselves: `mathc_bench --benchmark_counters_tabular=true`.
#include "core/lang/evaluate.hpp"
#include "core/numeric_backend.hpp"
#include "core/numeric_input.hpp"
#include "core/lang/parser.hpp"

#include <benchmark/benchmark.h>

#include <random>

namespace {

using namespace mathc::lang;
using mathc::num::numeric_backend;
using mathc::num::numeric_input;

/// The page's IK solution for B1, with r and s as inputs: a typical identity side.
constexpr const char* expression = "0.5*(qinv(x0*r)^[sumsq(r) 0 0 0]+qinv(x0*r)^s) * V * V";

Eigen::MatrixXcd random_lanes(Eigen::Index lanes, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXcd m(4, lanes);
  for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = normal(rng);
  return m;
}

void evaluate_lanes(benchmark::State& state, Eigen::Index lanes_per_walk) {
  source_file const file{"<bench>", expression};
  expr_ptr const e = parse_expression(file);
  Eigen::Index const trials = 1000;
  Eigen::MatrixXcd const r = random_lanes(trials, 1), s = random_lanes(trials, 2), v = random_lanes(trials, 3);
  for (auto _ : state) {
    for (Eigen::Index begin = 0; begin < trials; begin += lanes_per_walk) {
      numeric_backend backend(lanes_per_walk);
      scope<numeric_backend::value> env;
      env.variables["r"] = numeric_input(backend, input_kind::quat, r.middleCols(begin, lanes_per_walk));
      env.variables["s"] = numeric_input(backend, input_kind::quat, s.middleCols(begin, lanes_per_walk));
      env.variables["V"] = numeric_input(backend, input_kind::quat, v.middleCols(begin, lanes_per_walk));
      evaluator<numeric_backend> eval(backend, env);
      benchmark::DoNotOptimize(eval.evaluate(*e));
    }
  }
  state.counters["trials/s"] = benchmark::Counter(static_cast<double>(trials), benchmark::Counter::kIsIterationInvariantRate);
}

/// The baseline: one tree walk per trial.
void per_trial(benchmark::State& state) { evaluate_lanes(state, 1); }
/// A batch of 250 trials per walk, as proofs/gather/trial.cpp evaluates them.
void batch_of_250(benchmark::State& state) { evaluate_lanes(state, 250); }
void batch_of_1000(benchmark::State& state) { evaluate_lanes(state, 1000); }

BENCHMARK(per_trial)->Unit(benchmark::kMillisecond);
BENCHMARK(batch_of_250)->Unit(benchmark::kMillisecond);
BENCHMARK(batch_of_1000)->Unit(benchmark::kMillisecond);

}  // namespace

