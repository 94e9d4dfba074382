// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/run/runner.hpp: deciding identities. Each identity gets random numeric trials (proofs/gather/trial.hpp), a shrunk and
// exactly checked counterexample when one fails (proofs/gather/shrink.hpp), and a symbolic proof (proofs/prove/prove.hpp) run
// in a child process that a time limit can stop without stopping the run.
#pragma once

#include "proofs/identity/options.hpp"
#include "proofs/identity/suite.hpp"
#include "proofs/judge/verdict.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mathc::proofs {

/// Decides one identity in this process, without a time limit.
result decide(const identity& id, const run_options& options);

/// run() stopped by SIGINT or SIGTERM: the workers are stopped, and the results decided so far kept.
class interrupted : public std::runtime_error {
 public:
  interrupted(int signal, std::vector<result> decided)
      : std::runtime_error("interrupted"), signal_(signal), decided_(std::move(decided)) {}
  int signal() const { return signal_; }
  /// In the order of the identities given to run(), those that were not decided left out.
  const std::vector<result>& decided() const { return decided_; }

 private:
  int signal_;
  std::vector<result> decided_;
};

/// Called as each result comes in, in the order decided: `done` of `total` are decided, `r` last.
using progress_callback = std::function<void(std::size_t done, std::size_t total, const result& r)>;

/// Decides each identity, `options.jobs` at a time, each in a worker process (proofs/run/worker.hpp) stopped after
/// `options.timeout` seconds or `options.max_memory` bytes; what the trials found still decides one whose proof
/// did not finish. `progress` is called as results come in. Results are in the order of `ids`.
/// SIGINT or SIGTERM meanwhile stops the workers and throws `interrupted`. With `options.exit_first`, the first
/// result that is not the expected verdict stops them too, and the identities not decided are left out.
std::vector<result> run(const std::vector<const identity*>& ids, const run_options& options,
                        const progress_callback& progress = {});

}  // namespace mathc::proofs
