// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/runner.hpp: deciding identities. Each identity gets random numeric trials (proofs/trial.hpp), a shrunk and
// exactly checked counterexample when one fails (proofs/shrink.hpp), and a symbolic proof (proofs/prove.hpp) run
// in a child process that a time limit can stop without stopping the run.
#pragma once

#include "proofs/suite.hpp"
#include "proofs/verdict.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mathc::proofs {

struct run_options {
  std::size_t trials = 1000;
  std::uint64_t seed = 0;  ///< every run prints it; each identity's inputs derive from it and its name
  double timeout = 10;     ///< seconds per identity for the symbolic proof
  int jobs = 1;            ///< identities decided at once; results do not depend on it
  std::optional<std::string> replay;  ///< a counterexample token: check these inputs only, no search
};

/// Decides one identity in this process, without a time limit.
result decide(const identity& id, const run_options& options);

/// Decides each identity, `options.jobs` at a time, each symbolic proof in a child process stopped after
/// `options.timeout` seconds. `progress(done, total)` is called as results come in. Results are in the
/// order of `ids`.
std::vector<result> run(const std::vector<const identity*>& ids, const run_options& options,
                        const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace mathc::proofs
