// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/runner.cpp: trials and the counterexample search in this process; each symbolic proof in a child
// process, so a runaway expansion is stopped after the time limit without stopping the run.
#include "proofs/runner.hpp"

#include "core/lang/error.hpp"
#include "core/format.hpp"
#include "proofs/condition.hpp"
#include "proofs/degree.hpp"
#include "proofs/exact.hpp"
#include "proofs/prove.hpp"
#include "proofs/shrink.hpp"
#include "proofs/sides.hpp"
#include "proofs/trial.hpp"
#include "proofs/wire.hpp"
#include "proofs/worker.hpp"

#include <poll.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <new>
#include <random>
#include <set>

namespace mathc::proofs {
namespace {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point start) {
  return std::chrono::duration<double>(clock_type::now() - start).count();
}

/// The inputs of `p` that the identity uses, for reports.
std::vector<input_value> shown_inputs(const identity& id, const point& p) {
  std::vector<std::string> const used = used_inputs(id);
  std::vector<input_value> out;
  for (const auto& v : p)
    if (std::find(used.begin(), used.end(), v.name) != used.end()) out.push_back(v);
  return out;
}

/// The evidence gathered in this process: the trials and, where one failed, a checked counterexample.
struct numeric_evidence {
  trial_outcome trials;
  std::optional<counterexample> counter;
  std::size_t false_alarms = 0;  ///< trial failures that the exact check showed to be rounding
};

/// A trial failure as an exact counterexample, or nullopt when it was rounding. Without `given`, the shrunk point
/// (or the one found) is evaluated exactly; with one, the point is first moved exactly onto the condition, since a
/// trial's point is on it only up to rounding.
std::optional<counterexample> checked(const identity& id, const point& found, bool shrinkable,
                                      const std::vector<GiNaC::ex>& condition) {
  if (id.given_lhs) {
    std::optional<GiNaC::exmap> const on = project(id, condition, found);
    if (!on) return std::nullopt;
    exact_result const e = exact_at(id, *on);
    if (!e.defined || !e.on_condition || e.zero) return std::nullopt;
    counterexample c = counterexample_at(id, {*on, e});
    c.first_found = shown_inputs(id, found);
    return c;
  }
  point const small = shrinkable ? shrink(id, found) : found;
  for (const point* p : {&small, &found}) {
    exact_result const e = exact_at(id, *p);
    if (e.defined && !e.zero) {
      return counterexample{shown_inputs(id, *p), shown_inputs(id, found), e.difference, true, replay_token(id, *p)};
    }
  }
  return std::nullopt;
}

/// The condition's equations, for moving trial failures onto it; none when it cannot be evaluated symbolically.
std::vector<GiNaC::ex> equations_of(const identity& id) {
  try {
    return condition_equations(id);
  } catch (const std::exception&) {
    return {};
  }
}

numeric_evidence gather(const identity& id, const run_options& options) {
  numeric_evidence out;
  if (options.replay) {
    point const p = parse_replay(id, *options.replay);
    point_check const c = check_at(id, p);
    out.trials.trials = c.outcome == check::undefined ? 0 : 1;
    out.trials.skipped = c.outcome == check::undefined ? 1 : 0;
    out.trials.skip_reason = c.reason;
    if (c.outcome != check::undefined) {
      if (auto ce = checked(id, p, false, equations_of(id))) out.counter = ce;
      else out.trials.max_error = c.error;
    }
    return out;
  }
  out.trials = run_trials(id, options.trials, identity_seed(options.seed, id));
  std::vector<GiNaC::ex> const condition = out.trials.failures.empty() ? std::vector<GiNaC::ex>{} : equations_of(id);
  for (const point& p : out.trials.failures) {
    if ((out.counter = checked(id, p, true, condition))) break;
    ++out.false_alarms;
  }
  return out;
}

/// Exact evaluation at random integer points, Maple's testeq: the first point where LHS - RHS is not 0 is an exact
/// counterexample; if it vanishes at all of them, a non-zero numerator of degree d would have done so with
/// probability at most (d/|S|)^k (Schwartz-Zippel), S the integers drawn from and k the points where it is
/// defined.
struct random_evaluation {
  std::optional<counterexample> counter;
  std::size_t points = 0;  ///< where the identity was defined
  std::size_t set_size = 0;
};

random_evaluation evaluate_randomly(const identity& id, std::uint64_t seed, int range, int attempts) {
  random_evaluation out;
  out.set_size = static_cast<std::size_t>(2 * range + 1);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> draw(-range, range);
  for (int attempt = 0; attempt < attempts; ++attempt) {
    point p;
    for (const auto& b : id.scope) {
      if (b->from != binding::source::input) continue;
      input_value v{b->name, lang::is_complex(b->kind), {}, {}};
      for (std::size_t c = 0; c < lang::components(b->kind); ++c)
        v.components.emplace_back(draw(rng), v.complex ? draw(rng) : 0);
      p.push_back(std::move(v));
    }
    exact_result const e = exact_at(id, p);
    if (!e.defined) continue;
    ++out.points;
    if (!e.zero) {
      out.counter = counterexample{shown_inputs(id, p), shown_inputs(id, p), e.difference, true, replay_token(id, p)};
      return out;
    }
  }
  return out;
}

/// "holds at 8 exact random points ...; error probability <= (d/|S|)^k = p".
std::string schwartz_zippel_note(const identity& id, const random_evaluation& e) {
  std::string note = "holds at " + std::to_string(e.points) + " exact random points of [-" +
                     std::to_string(e.set_size / 2) + ", " + std::to_string(e.set_size / 2) + "]";
  auto const d = numerator_degree_bound(id);
  if (!d) return note + " (no degree bound: the identity is not rational, so no error probability)";
  double const p = std::pow(static_cast<double>(*d) / static_cast<double>(e.set_size), static_cast<double>(e.points));
  return note + ", error probability <= (" + std::to_string(*d) + "/" + std::to_string(e.set_size) + ")^" +
         std::to_string(e.points) + " = " + num::format_number(std::min(p, 1.0));
}

std::string plural(std::size_t n, const char* word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

/// The verdict from the two kinds of evidence; `pr` is empty when the proof did not finish (or, replaying, was not
/// run).
result combine(const identity& id, const run_options& options, numeric_evidence ev, const std::optional<proof>& pr,
               double seconds) {
  result r;
  r.suite = id.suite;
  r.name = id.name;
  r.statement = id.statement();
  r.expected = id.expected;
  r.trials = ev.trials.trials;
  r.skipped = ev.trials.skipped;
  r.max_error = ev.trials.max_error;
  r.seconds = seconds;
  std::vector<std::string> notes;
  if (r.skipped) notes.push_back("skipped " + plural(r.skipped, "input") + " where it is undefined: " + ev.trials.skip_reason);
  if (!ev.trials.note.empty()) notes.push_back(ev.trials.note);

  bool const refuted_numerically = ev.counter.has_value();
  if (options.replay) {
    // No search and no proof: the replayed inputs alone.
    r.got = refuted_numerically ? verdict::refuted : r.trials ? verdict::numeric : verdict::error;
    if (!refuted_numerically && r.trials) notes.insert(notes.begin(), "holds at the replayed inputs");
  } else if (!pr) {
    // The proof did not finish (the caller says why): exact values at random points are the second opinion.
    if (!refuted_numerically && !id.given_lhs) {
      random_evaluation const e = evaluate_randomly(id, identity_seed(options.seed, id) + 2, 1000, 8);
      if (e.counter) ev.counter = e.counter;
      else if (e.points) notes.insert(notes.begin(), schwartz_zippel_note(id, e));
    }
    r.got = ev.counter ? verdict::refuted : r.trials ? verdict::numeric : verdict::error;
  } else if (pr->outcome == proof::status::error) {
    notes.insert(notes.begin(), pr->message);
    // A second check that disagreed is an error whatever else was found; otherwise an exact counterexample stands.
    if (pr->counter) ev.counter = pr->counter;
    r.got = refuted_numerically && !pr->counter ? verdict::refuted : verdict::error;
  } else if (pr->outcome == proof::status::zero) {
    if (refuted_numerically) {
      r.got = verdict::error;
      notes.insert(notes.begin(), "the symbolic proof and the exact counterexample disagree: a bug in a backend");
    } else {
      r.got = verdict::proved;
    }
    notes.insert(notes.end(), pr->notes.begin(), pr->notes.end());
  } else {
    // Not 0, or not shown to be: only an exact counterexample refutes, and a condition needs one off it.
    r.residual = pr->residual;
    r.condition = pr->condition();
    r.condition_factors = pr->condition_factors;
    if (!ev.counter) ev.counter = pr->counter;
    if (!ev.counter && !id.given_lhs) {
      // Small exact points find where, then larger ones.
      ev.counter = evaluate_randomly(id, identity_seed(options.seed, id) + 1, 3, 40).counter;
      if (!ev.counter) ev.counter = evaluate_randomly(id, identity_seed(options.seed, id) + 3, 1000, 12).counter;
    }
    notes.insert(notes.end(), pr->notes.begin(), pr->notes.end());
    if (!ev.counter) {
      r.got = verdict::numeric;
      if (pr->outcome == proof::status::nonzero)
        notes.insert(notes.begin(), "the residual is not 0, but no exact counterexample was found");
    } else {
      r.got = r.condition && !id.given_lhs ? verdict::conditional : verdict::refuted;
    }
  }
  if (r.trials == 0 && r.skipped > 0 && r.got != verdict::proved && !ev.counter) {
    r.got = verdict::error;
    notes.insert(notes.begin(), "undefined at every input tried");
  }
  r.counter = ev.counter;
  if (!notes.empty()) {
    std::string m;
    for (const auto& n : notes) m += (m.empty() ? "" : "; ") + n;
    r.message = m;
  }
  return r;
}

result failed(const identity& id, const std::string& why, double seconds) {
  result r;
  r.suite = id.suite;
  r.name = id.name;
  r.statement = id.statement();
  r.expected = id.expected;
  r.got = verdict::error;
  r.message = why;
  r.seconds = seconds;
  return r;
}

/// The verdict of `id`, with a provisional one sent first: what the trials (and, without `given`, exact random
/// points) say if the proof does not finish. A worker runs it; decide() runs it here.
result decide_stages(const identity& id, const run_options& options, const std::function<void(const result&)>& provisional) {
  auto const start = clock_type::now();
  try {
    numeric_evidence ev = gather(id, options);
    if (options.replay) return combine(id, options, std::move(ev), std::nullopt, seconds_since(start));
    if (provisional) provisional(combine(id, options, ev, std::nullopt, seconds_since(start)));
    proof const pr = prove(id);
    return combine(id, options, std::move(ev), pr, seconds_since(start));
  } catch (const std::bad_alloc&) {
    throw;  // the worker reports it as the memory limit
  } catch (const lang::located_error& e) {
    result r = failed(id, e.what(), seconds_since(start));
    r.diagnostic = lang::diagnostic_of(id.file, e);
    return r;
  } catch (const std::exception& e) {
    return failed(id, e.what(), seconds_since(start));
  }
}

/// SIGINT and SIGTERM while run() works: the signal is noted, and the loop stops the workers and returns.
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void note_signal(int signal) { stop_signal = signal; }

/// Installs note_signal for SIGINT and SIGTERM for as long as it lives.
class signal_watch {
 public:
  signal_watch() {
    stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = note_signal;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, &old_int_);
    ::sigaction(SIGTERM, &action, &old_term_);
  }
  ~signal_watch() {
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
  }
  signal_watch(const signal_watch&) = delete;
  signal_watch& operator=(const signal_watch&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

/// An identity being decided in a worker.
struct running {
  std::size_t index;
  worker process;
};

/// The result a finished worker leaves: its final message, else its provisional one with the reason the work
/// stopped in front of its message, else an error saying why.
result collect(const identity& id, running& r) {
  worker_end const end = r.process.finish();
  double const seconds = r.process.elapsed();
  const std::vector<std::string>& messages = r.process.messages();
  std::optional<result> last;
  bool final = false;
  try {
    for (const auto& m : messages) {
      if (m.empty()) continue;
      final = m[0] == 'F';
      last = deserialize(m.substr(1));
      if (last->diagnostic) last->diagnostic->file = id.file;
    }
  } catch (const std::exception& e) {
    return failed(id, e.what(), seconds);
  }
  if (end == worker_end::finished && last && final) return *last;
  std::string why = r.process.describe(end == worker_end::finished ? worker_end::died : end);
  if (!last) return failed(id, end == worker_end::timed_out ? why + " before its trials ended" : why, seconds);
  last->message = why + (last->message ? "; " + *last->message : "");
  last->seconds = seconds;
  return *last;
}

}  // namespace

result decide(const identity& id, const run_options& options) { return decide_stages(id, options, {}); }

std::vector<result> run(const std::vector<const identity*>& ids, const run_options& options,
                        const std::function<void(std::size_t, std::size_t)>& progress) {
  signal_watch const watch;
  std::vector<std::optional<result>> results(ids.size());
  std::vector<running> busy;
  std::size_t next = 0, done = 0;
  int const jobs = std::max(1, options.jobs);
  limits const bounds{options.timeout, options.max_memory};

  while (done < ids.size() && !stop_signal) {
    while (next < ids.size() && static_cast<int>(busy.size()) < jobs) {
      std::size_t const index = next++;
      const identity& id = *ids[index];
      busy.push_back({index, worker([&](const worker::sender& send) {
                        result const r = decide_stages(id, options, [&](const result& p) { send("P" + serialize(p)); });
                        send("F" + serialize(r));
                      }, bounds)});
    }
    std::vector<pollfd> fds;
    for (const auto& b : busy) fds.push_back({b.process.fd(), POLLIN, 0});
    ::poll(fds.data(), fds.size(), 50);  // a signal cuts it short
    for (std::size_t k = 0; k < busy.size();) {
      running& b = busy[k];
      bool const ended = (fds[k].revents & (POLLIN | POLLHUP | POLLERR)) && b.process.read_some();
      if (!ended && !b.process.expired()) {
        ++k;
        continue;
      }
      results[b.index] = collect(*ids[b.index], b);
      ++done;
      if (progress) progress(done, ids.size());
      fds.erase(fds.begin() + static_cast<std::ptrdiff_t>(k));
      busy.erase(busy.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }
  busy.clear();  // kills and reaps the workers still running
  std::vector<result> out;
  for (auto& r : results)
    if (r) out.push_back(std::move(*r));
  if (stop_signal) throw interrupted(stop_signal, std::move(out));
  return out;
}

}  // namespace mathc::proofs
