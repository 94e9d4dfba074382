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
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <new>

namespace mathc::proofs {
namespace {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point start) {
  return std::chrono::duration<double>(clock_type::now() - start).count();
}

/// The verdict of `id`, with a provisional one sent first: what the trials (and, without `given`, exact random
/// points) say if the proof does not finish. A worker runs it; decide() runs it here.
result decide_stages(const identity& id, const run_options& options, const std::function<void(const result&)>& provisional) {
  auto const start = clock_type::now();
  try {
    numeric_evidence ev = gather(id, options);
    if (options.replay) return judge(id, options, std::move(ev), std::nullopt, std::nullopt, seconds_since(start));
    if (provisional) provisional(judge(id, options, ev, std::nullopt, exact_points(id, options, ev, std::nullopt), seconds_since(start)));
    std::optional<proof> const pr = prove(id);
    auto const points = exact_points(id, options, ev, pr);
    return judge(id, options, std::move(ev), pr, points, seconds_since(start));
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
