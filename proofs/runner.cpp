// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/runner.cpp: each identity decided in a worker process, by the stages gather (proofs/evidence.hpp),
// prove (proofs/prove.hpp) and judge (proofs/judge.hpp), under the run's limits; interruptions stop the workers.
#include "proofs/runner.hpp"

#include "core/lang/error.hpp"
#include "proofs/evidence.hpp"
#include "proofs/judge.hpp"
#include "proofs/prove.hpp"
#include "proofs/wire.hpp"
#include "proofs/worker.hpp"

#include <poll.h>
#include <sys/resource.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <deque>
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

/// How a worker decides an identity: by every stage, or, after a worker broke a limit on it, with exact random
/// points in the place of the proof.
enum class stages { all, without_proof };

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
    if (which == stages::without_proof) {
      auto const points = exact_points(id, options, ev, std::nullopt);
      return judge(id, options, std::move(ev), std::nullopt, points, seconds_since(start));
    }
    if (provisional) provisional(judge(id, options, ev, std::nullopt, std::nullopt, seconds_since(start)));
    std::optional<proof> const pr = prove(id, options.max_terms);
    auto const points = exact_points(id, options, ev, pr);
    return judge(id, options, std::move(ev), pr, points, seconds_since(start));
  } catch (const std::bad_alloc&) {
    throw;  // the worker reports it as the memory limit
  } catch (const error& e) {
    result r = failed(id, e.what(), seconds_since(start));
    if (e.span()) r.diagnostic = lang::diagnostic_of(e, id.file);
    return r;
  } catch (const std::exception& e) {
    return failed(id, message_of(e), seconds_since(start));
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
/// An identity whose proof broke a limit, waiting for a worker to draw its exact random points.
struct follow_up {
  std::size_t index;
  std::string why;  ///< the limit the proof broke
  result stopped;   ///< the verdict without them, `why` in its message
};

struct slot {
  worker process;
  std::optional<std::size_t> index;  ///< the identity it is deciding; none while it waits
  std::optional<follow_up> follow;   ///< when it decides that identity without proof
};

/// The result of `id` from its worker's messages: the final one, else the provisional one with `why` the work
/// stopped in front of its message, else an error saying why.
result from_messages(const identity& id, const std::vector<std::string>& messages, const std::string& why,
                     bool stopped, double seconds) {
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
  if (!stopped && last && final) return *last;
  if (!last) return failed(id, why, seconds);
  last->message = why + (last->message ? "; " + *last->message : "");
  last->seconds = seconds;
  return *last;
}

bool has_final(const std::vector<std::string>& messages) {
  return std::any_of(messages.begin(), messages.end(), [](const std::string& m) { return !m.empty() && m[0] == 'F'; });
}

}  // namespace

result decide(const identity& id, const run_options& options) { return decide_stages(id, options, stages::all, {}); }

std::vector<result> run(const std::vector<const identity*>& ids, const run_options& options,
                        const progress_callback& progress) {
  signal_watch const watch;
  std::vector<std::optional<result>> results(ids.size());
  std::vector<slot> slots;
  std::deque<follow_up> follow_ups;
  std::size_t next = 0, done = 0;
  std::size_t const jobs = affordable_jobs(static_cast<std::size_t>(std::max(1, options.jobs)));
  limits const bounds{options.timeout, options.max_memory};
  // The child has the identities already, in the memory it was forked with: an index names one, after an E the
  // identity is decided without proof.
  auto spawn = [&] {
    return worker([&](const worker::sender& send, const worker::receiver& receive) {
      while (auto const line = receive()) {
        bool const without_proof = !line->empty() && line->front() == 'E';
        const identity& id = *ids.at(std::stoul(line->substr(without_proof ? 1 : 0)));
        result const r = decide_stages(id, options, without_proof ? stages::without_proof : stages::all,
                                       [&](const result& p) { send("P" + serialize(p)); });
        send("F" + serialize(r));
      }
    }, bounds);
  };
  bool first_unexpected = false;  // with exit_first: nothing more is given out, the workers are stopped
  auto finished = [&](std::size_t index, result r) {
    first_unexpected = first_unexpected || (options.exit_first && !r.ok());
    results[index] = std::move(r);
    ++done;
    if (progress) progress(done, ids.size(), *results[index]);
  };
  // --timeout bounds all the work on an identity. Where a proof that runs out of time is followed by exact random
  // points in a new worker, the proof's worker has three quarters of it, and the follow-up what is left.
  auto followed_up = [&](std::size_t index) { return !ids[index]->given_lhs && !options.replay; };
  auto assign = [&](slot& s, std::size_t index, std::optional<follow_up> follow) {
    if (!s.process.send((follow ? "E" : "") + std::to_string(index))) return false;
    s.process.restart_clock(follow ? options.timeout - follow->stopped.seconds
                                   : followed_up(index) ? 0.75 * options.timeout : options.timeout);
    s.index = index;
    s.follow = std::move(follow);
    return true;
  };

  while (done < ids.size() && !stop_signal && !first_unexpected) {
    // A worker per job while identities wait, each given the next one when it is free, follow-ups first.
    std::size_t idle = 0;
    for (const auto& s : slots) idle += !s.index;
    std::size_t const waiting = ids.size() - next + follow_ups.size();
    for (; slots.size() < jobs && idle < waiting; ++idle) slots.push_back({spawn(), std::nullopt, std::nullopt});
    for (auto& s : slots) {
      if (s.index) continue;
      if (!follow_ups.empty()) {
        if (assign(s, follow_ups.front().index, follow_ups.front())) follow_ups.pop_front();
      } else if (next < ids.size() && assign(s, next, std::nullopt)) {
        ++next;
      }
    }
    std::vector<pollfd> fds;
    for (const auto& s : slots) fds.push_back({s.process.fd(), POLLIN, 0});
    ::poll(fds.data(), fds.size(), 50);  // a signal cuts it short
    for (std::size_t k = 0, f = 0; k < slots.size(); ++f) {
      slot& s = slots[k];
      bool const ended = (fds[f].revents & (POLLIN | POLLHUP | POLLERR)) && s.process.read_some();
      if (s.index && has_final(s.process.messages())) {
        if (s.follow) {
          // The reason the proof stopped stays in front; the time is both workers'.
          result r = from_messages(*ids[*s.index], s.process.messages(), s.follow->why, true,
                                   s.follow->stopped.seconds + s.process.elapsed());
          r.limit = s.follow->why;
          finished(*s.index, std::move(r));
        } else {
          finished(*s.index, from_messages(*ids[*s.index], s.process.messages(), "", false, s.process.elapsed()));
        }
        s.process.clear_messages();
        s.index.reset();
        s.follow.reset();
      }
      bool const stopped = ended || (s.index && s.process.expired());
      // A worker with nothing left to do is let go at once: it holds memory.
      if (!stopped && (s.index || next < ids.size() || !follow_ups.empty())) {
        ++k;
        continue;
      }
      double const seconds = s.process.elapsed();
      worker_end const end = s.process.finish();
      if (s.index && s.follow) {
        finished(*s.index, std::move(s.follow->stopped));  // it broke a limit too: what the first worker left
      } else if (s.index) {
        std::string why = s.process.describe(end == worker_end::finished ? worker_end::died : end);
        if (end == worker_end::timed_out && s.process.messages().empty()) why += " before its trials ended";
        result r = from_messages(*ids[*s.index], s.process.messages(), why, true, seconds);
        if (end == worker_end::timed_out || end == worker_end::out_of_memory) r.limit = why;
        // The trials ended and the proof did not: exact random points, in a new worker, are the second opinion.
        bool const trials_ended = !s.process.messages().empty();
        if (trials_ended && !stop_signal && followed_up(*s.index)) {
          follow_ups.push_back({*s.index, why, std::move(r)});
        } else {
          finished(*s.index, std::move(r));
        }
      }
      slots.erase(slots.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }
  slots.clear();  // kills and reaps the workers still running
  std::vector<result> out;
  for (auto& r : results)
    if (r) out.push_back(std::move(*r));
  if (stop_signal) throw interrupted(stop_signal, std::move(out));
  return out;
}

}  // namespace mathc::proofs
