// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/run/runner.cpp: each identity decided in a worker process, by the stages gather (proofs/gather/gather.hpp), prove
// (proofs/prove/prove.hpp), exact points (proofs/exact/exact_points.hpp) and judge (proofs/judge/judge.hpp), under the run's limits;
// interruptions stop the workers.
#include "proofs/run/runner.hpp"

#include "core/lang/error.hpp"
#include "proofs/gather/gather.hpp"
#include "proofs/judge/judge.hpp"
#include "proofs/prove/prove.hpp"
#include "proofs/run/schedule.hpp"
#include "proofs/run/wire.hpp"
#include "proofs/run/worker.hpp"

#include <poll.h>
#include <sys/resource.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <csignal>
#include <new>

namespace mathc::proofs {
namespace {

/// `wanted` workers, or fewer if file descriptors run short: each holds two in this process, and starting one
/// briefly four. `-j 4096` under `ulimit -n 256` decides with fewer workers rather than failing midway.
std::size_t affordable_jobs(std::size_t wanted) {
  rlimit files{};
  if (::getrlimit(RLIMIT_NOFILE, &files) != 0 || files.rlim_cur == RLIM_INFINITY) return wanted;
  if (files.rlim_cur < files.rlim_max) {  // the soft limit may be raised to the hard one without privilege
    files.rlim_cur = std::min<rlim_t>(files.rlim_max, 1 << 16);
    ::setrlimit(RLIMIT_NOFILE, &files);
    ::getrlimit(RLIMIT_NOFILE, &files);
  }
  std::size_t open = 0;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator("/proc/self/fd", ec); !ec && it != std::filesystem::directory_iterator();
       it.increment(ec))
    ++open;
  std::size_t const spare = 16;  // for the baseline, the cache and the report
  std::size_t const free = files.rlim_cur > open + spare + 4 ? files.rlim_cur - open - spare - 4 : 0;
  return std::max<std::size_t>(1, std::min(wanted, free / 2));
}

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point start) {
  return std::chrono::duration<double>(clock_type::now() - start).count();
}

/// `r` with its counterexample made small, where it came from the proof or exact points rather than from the
/// trials, whose gather() made small already.
result with_smallest_counterexample(const identity& id, result r, const std::optional<std::string>& gathered) {
  if (r.counter && r.counter->exact && r.counter->replay != gathered) r.counter = smallest_counterexample(id, *r.counter);
  return r;
}

/// The verdict of `id`. With `provisional`, what the trials say is sent first, before the proof: the verdict if
/// the proof does not finish. A worker runs it so; decide() runs it here. Exact random points, the second opinion
/// where no proof finished, are drawn only then: after the proof, or in a new worker (stages::without_proof), so
/// that an identity proved pays nothing for them.
result decide_stages(const identity& id, const run_options& options, stages which,
                     const std::function<void(const result&)>& provisional) {
  auto const start = clock_type::now();
  try {
    numeric_evidence ev = gather(id, options);
    if (options.replay) return judge(id, options, std::move(ev), std::nullopt, std::nullopt, seconds_since(start));
    std::optional<std::string> const gathered = ev.counter ? std::optional(ev.counter->replay) : std::nullopt;
    if (which == stages::without_proof) {
      auto const points = draw_exact_points(id, options, ev, std::nullopt);
      return with_smallest_counterexample(id, judge(id, options, std::move(ev), std::nullopt, points, seconds_since(start)),
                                          gathered);
    }
    if (provisional) provisional(judge(id, options, ev, std::nullopt, std::nullopt, seconds_since(start)));
    std::optional<proof> const pr = prove(id, options.max_terms);
    auto const points = draw_exact_points(id, options, ev, pr);
    return with_smallest_counterexample(id, judge(id, options, std::move(ev), pr, points, seconds_since(start)), gathered);
  } catch (const std::bad_alloc&) {
    throw;  // the worker reports it as the memory limit
  } catch (const error& e) {
    result r = failed(id, {failure::kind::evaluation, e.what(), {}}, seconds_since(start));
    if (e.span()) r.diagnostic = lang::diagnostic_of(e, id.file);
    return r;
  } catch (const std::exception& e) {
    return failed(id, {failure::kind::evaluation, message_of(e), {}}, seconds_since(start));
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

/// A persistent worker: forked once, it decides identity after identity, each sent to it by index. It is replaced
/// when an identity times out, runs out of memory or kills it.
struct slot {
  worker process;
  std::optional<assignment> work;  ///< what it is deciding; none while it waits
  std::size_t read = 0;            ///< its messages read into `provisional` and `final`
  std::optional<result> provisional, final;
};

/// Reads the replies `s` has received since last time. A reply that cannot be read ends the work on its identity
/// as an error that says so.
void read_replies(slot& s, const identity& id) {
  const std::vector<std::string>& messages = s.process.messages();
  for (; s.read < messages.size() && !s.final; ++s.read) {
    try {
      reply r = parse_reply(messages[s.read]);
      if (r.outcome.diagnostic) r.outcome.diagnostic->file = id.file;
      (r.final ? s.final : s.provisional) = std::move(r.outcome);
    } catch (const std::exception& e) {
      s.final = failed(id, {failure::kind::stopped, e.what(), {}}, s.process.elapsed());
    }
  }
}

/// `s` ready for its next piece of work.
void clear(slot& s) {
  s.process.clear_messages();
  s.work.reset();
  s.read = 0;
  s.provisional.reset();
  s.final.reset();
}

}  // namespace

result decide(const identity& id, const run_options& options) { return decide_stages(id, options, stages::all, {}); }

std::vector<result> run(const std::vector<const identity*>& ids, const run_options& options,
                        const progress_callback& progress) {
  signal_watch const watch;
  schedule plan(ids, options, progress);
  std::vector<slot> slots;
  std::size_t const jobs = affordable_jobs(static_cast<std::size_t>(std::max(1, options.jobs)));
  limits const bounds{options.timeout, options.max_memory};
  // The child has the identities already, in the memory it was forked with: a request names one by its index.
  auto spawn = [&] {
    return worker([&](const worker::sender& send, const worker::receiver& receive) {
      while (auto const line = receive()) {
        request const q = parse_request(*line);
        result const r = decide_stages(*ids.at(q.index), options, q.which,
                                       [&](const result& p) { send(serialize(reply{false, p})); });
        send(serialize(reply{true, r}));
      }
    }, bounds);
  };
  while (!plan.over() && !stop_signal) {
    // A worker per job while identities wait, each given the next piece of work when it is free.
    std::size_t idle = 0;
    for (const auto& s : slots) idle += !s.work;
    for (; slots.size() < jobs && idle < plan.waiting(); ++idle) slots.push_back({spawn(), std::nullopt, 0, {}, {}});
    for (auto& s : slots) {
      if (s.work) continue;
      std::optional<assignment> const a = plan.next();
      if (!a) break;
      if (!s.process.send(serialize(a->request))) {
        plan.give_back(*a);
        continue;
      }
      s.process.restart_clock(a->budget);
      s.work = a;
    }
    std::vector<pollfd> fds;
    for (const auto& s : slots) fds.push_back({s.process.fd(), POLLIN, 0});
    ::poll(fds.data(), fds.size(), 50);  // a signal cuts it short
    for (std::size_t k = 0, f = 0; k < slots.size(); ++f) {
      slot& s = slots[k];
      bool const ended = (fds[f].revents & (POLLIN | POLLHUP | POLLERR)) && s.process.read_some();
      if (s.work) read_replies(s, *ids[s.work->request.index]);
      if (s.work && s.final) {
        plan.finished(*s.work, std::move(*s.final), s.process.elapsed());
        clear(s);
      }
      bool const stopped = ended || (s.work && s.process.expired());
      // A worker with nothing left to do is let go at once: it holds memory.
      if (!stopped && (s.work || plan.waiting())) {
        ++k;
        continue;
      }
      double const seconds = s.process.elapsed();
      worker_end const end = s.process.finish();
      if (s.work) {
        if (stop_signal) plan.interrupt();
        std::string why = s.process.describe(end == worker_end::finished ? worker_end::died : end);
        if (end == worker_end::timed_out && !s.provisional) why += " before its trials ended";
        plan.stopped(*s.work, std::move(s.provisional), why,
                     end == worker_end::timed_out || end == worker_end::out_of_memory, seconds);
      }
      slots.erase(slots.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }
  slots.clear();  // kills and reaps the workers still running
  std::vector<result> out = std::move(plan).results();
  if (stop_signal) throw interrupted(stop_signal, std::move(out));
  return out;
}

}  // namespace mathc::proofs
