// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/run/schedule.hpp"

#include "proofs/judge/judge.hpp"

#include <algorithm>

namespace mathc::proofs {

schedule::schedule(const std::vector<const identity*>& ids, const run_options& options, progress_callback progress)
    : ids_(ids), options_(options), progress_(std::move(progress)), results_(ids.size()) {}

bool schedule::followed_up(std::size_t index) const { return !ids_[index]->given_lhs && !options_.replay; }

std::optional<assignment> schedule::next() {
  if (over()) return std::nullopt;
  if (!returned_.empty()) {
    assignment a = returned_.front();
    returned_.pop_front();
    return a;
  }
  if (!waiting_follow_ups_.empty() && !interrupted_) {
    follow_up f = std::move(waiting_follow_ups_.front());
    waiting_follow_ups_.pop_front();
    assignment const a{{f.index, stages::without_proof}, options_.timeout - f.stopped.seconds};
    running_follow_ups_.push_back(std::move(f));
    return a;
  }
  if (next_ >= ids_.size()) return std::nullopt;
  // --timeout bounds all the work on an identity. Where a proof that runs out of time is followed by exact random
  // points in a new worker, the proof's worker has three quarters of it, and the follow-up what is left.
  std::size_t const index = next_++;
  return assignment{{index, stages::all}, followed_up(index) ? 0.75 * options_.timeout : options_.timeout};
}

void schedule::give_back(const assignment& a) { returned_.push_front(a); }

std::size_t schedule::waiting() const {
  if (over()) return 0;
  return returned_.size() + (interrupted_ ? 0 : waiting_follow_ups_.size()) + (ids_.size() - next_);
}

const schedule::follow_up* schedule::follow_up_of(const assignment& a) const {
  if (a.request.which != stages::without_proof) return nullptr;
  auto const f = std::find_if(running_follow_ups_.begin(), running_follow_ups_.end(),
                              [&](const follow_up& u) { return u.index == a.request.index; });
  return f == running_follow_ups_.end() ? nullptr : &*f;
}

void schedule::finished(const assignment& a, result r, double seconds) {
  if (const follow_up* f = follow_up_of(a)) {
    // The reason the proof stopped stays in front; the time is both workers'.
    r.steps.insert(r.steps.begin(), step::stopped{f->why});
    r.seconds = f->stopped.seconds + seconds;
    r.limit = f->why;
  }
  finish(a.request.index, std::move(r));
}

void schedule::stopped(const assignment& a, std::optional<result> provisional, const std::string& why, bool limit,
                       double seconds) {
  std::size_t const index = a.request.index;
  if (const follow_up* f = follow_up_of(a)) {
    finish(index, f->stopped);  // it broke a limit too: what the first worker left
    return;
  }
  result r = provisional ? std::move(*provisional) : failed(*ids_[index], {failure::kind::stopped, why, {}}, seconds);
  if (provisional) {
    r.steps.insert(r.steps.begin(), step::stopped{why});
    r.seconds = seconds;
  }
  if (limit) r.limit = why;
  // The trials ended and the proof did not: exact random points, in a new worker, are the second opinion.
  if (provisional && !interrupted_ && followed_up(index)) waiting_follow_ups_.push_back({index, why, std::move(r)});
  else finish(index, std::move(r));
}

void schedule::finish(std::size_t index, result r) {
  r.strict = options_.strict;
  running_follow_ups_.erase(std::remove_if(running_follow_ups_.begin(), running_follow_ups_.end(),
                                           [&](const follow_up& f) { return f.index == index; }),
                            running_follow_ups_.end());
  first_unexpected_ = first_unexpected_ || (options_.exit_first && !r.ok());
  results_[index] = std::move(r);
  ++done_;
  if (progress_) progress_(done_, ids_.size(), *results_[index]);
}

bool schedule::over() const { return done_ == ids_.size() || first_unexpected_; }

std::vector<result> schedule::results() && {
  std::vector<result> out;
  for (auto& r : results_)
    if (r) out.push_back(std::move(*r));
  return out;
}

}  // namespace mathc::proofs
