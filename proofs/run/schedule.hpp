// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/run/schedule.hpp: which identity a free worker decides next, with what budget of time, and what an identity's
// result is once its worker has finished or stopped: the runner's decisions, apart from its processes, so that
// tests drive them without forking. The runner (proofs/run/runner.cpp) owns the workers and their messages.
#pragma once

#include "proofs/identity/options.hpp"
#include "proofs/run/runner.hpp"
#include "proofs/identity/suite.hpp"
#include "proofs/judge/verdict.hpp"
#include "proofs/run/wire.hpp"

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace mathc::proofs {

/// A piece of work for a worker: a request, and the seconds it may take.
struct assignment {
  proofs::request request;
  double budget = 0;
};

class schedule {
 public:
  /// `ids` must outlive the schedule. `progress` is called as each result is final.
  schedule(const std::vector<const identity*>& ids, const run_options& options, progress_callback progress = {});

  /// The work for a free worker: an identity whose proof broke a limit first (its exact random points, in what
  /// is left of --timeout), else the next identity (in three quarters of --timeout where a follow-up may take the
  /// rest); none when nothing waits or the run is over.
  std::optional<assignment> next();
  /// Work a worker could not take (it was gone), to be given out again first.
  void give_back(const assignment& a);
  /// Pieces of work waiting for a worker.
  std::size_t waiting() const;

  /// The final reply to `a`, after `seconds` of its worker.
  void finished(const assignment& a, result r, double seconds);
  /// The worker on `a` stopped after `seconds` without a final reply, for `why` (`timed out after 7.5 s`); `limit`
  /// when that was a time or memory limit. `provisional` is what it sent before: the trials.
  void stopped(const assignment& a, std::optional<result> provisional, const std::string& why, bool limit,
               double seconds);
  /// No follow-up is given out after this: the run was interrupted, and what it stopped is final as it is.
  void interrupt() { interrupted_ = true; }

  /// Every identity decided, or, with --exit-first, a result that is not the expected verdict.
  bool over() const;
  /// The results so far, in the order of the identities; those not decided left out.
  std::vector<result> results() &&;

 private:
  /// An identity whose proof broke a limit, waiting for a worker to draw its exact random points.
  struct follow_up {
    std::size_t index;
    std::string why;  ///< the limit the proof broke
    result stopped;   ///< the verdict without them, `why` its first step
  };

  bool followed_up(std::size_t index) const;
  void finish(std::size_t index, result r);
  const follow_up* follow_up_of(const assignment& a) const;

  const std::vector<const identity*>& ids_;
  run_options options_;
  progress_callback progress_;
  std::vector<std::optional<result>> results_;
  std::deque<assignment> returned_;
  std::deque<follow_up> waiting_follow_ups_;
  std::vector<follow_up> running_follow_ups_;
  std::size_t next_ = 0, done_ = 0;
  bool first_unexpected_ = false, interrupted_ = false;
};

}  // namespace mathc::proofs
