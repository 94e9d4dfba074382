// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/run/worker.hpp: work in a child process under a time and a memory limit. The child dies with its parent
// (PR_SET_PDEATHSIG), never holds the parent's standard output, and sends its messages back as lines through a
// pipe; any exception it throws becomes a message, never a `terminate`. The parent may send it lines too, so
// that one child, forked once, takes piece after piece of work (the runner's persistent workers).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mathc::proofs {

struct limits {
  double timeout = 10;                             ///< seconds of wall time
  std::uint64_t max_memory = std::uint64_t{2} << 30;  ///< bytes of address space (RLIMIT_AS)
};

/// Limits this process's address space to `bytes` (RLIMIT_AS), as every worker's is; nothing under
/// AddressSanitizer, whose shadow memory needs terabytes of it. The commands that evaluate in their own process
/// (`eval`, `doctest`, `repl`) take their --max-memory so.
void limit_address_space(std::uint64_t bytes);

/// "2 GiB", "512 MiB", "65536 bytes".
std::string format_bytes(std::uint64_t bytes);

/// Why a worker ended.
enum class worker_end {
  finished,       ///< its work returned
  failed,         ///< its work threw: `message` says what
  timed_out,      ///< past limits::timeout, and killed
  out_of_memory,  ///< an allocation failed under limits::max_memory
  died,           ///< killed by a signal, or exited without saying why
};

/// A child process doing one piece of work. Killed and reaped on destruction if it is still running.
class worker {
 public:
  /// Sends one message (a line: it must not contain '\n') to the parent.
  using sender = std::function<void(const std::string&)>;
  /// The next line the parent sent (send()), waiting for it; nullopt once the parent closed its end or died.
  using receiver = std::function<std::optional<std::string>()>;
  using job = std::function<void(const sender&, const receiver&)>;

  worker(const job& work, const limits& l);
  worker(worker&& other) noexcept;
  worker& operator=(worker&& other);
  worker(const worker&) = delete;
  ~worker();

  int fd() const { return fd_; }
  /// Reads what the pipe holds; true once the child has closed it (it ended).
  bool read_some();
  /// The complete messages of the work received so far, in order.
  const std::vector<std::string>& messages() const { return messages_; }
  /// Forgets the messages so far: those of a piece of work that is done.
  void clear_messages() { messages_.clear(); }
  /// Sends a line (without '\n') to the child's receiver; false when the child is gone.
  bool send(const std::string& line);
  /// Seconds since the worker started, or since restart_clock(): the time of the current piece of work.
  double elapsed() const;
  /// Starts the clock of a piece of work that may take `budget` seconds (at most limits::timeout).
  void restart_clock(double budget) {
    start_ = std::chrono::steady_clock::now();
    budget_ = std::min(budget, limits_.timeout);
  }
  bool expired() const { return elapsed() > budget_; }
  /// Kills the child if it still runs, reaps it, and says how it ended. Call once.
  worker_end finish();
  /// What the work threw, for worker_end::failed; how it died, for worker_end::died.
  const std::string& message() const { return message_; }
  /// "timed out after 10 s" (the budget of the piece of work), "exceeded the memory limit of 2 GiB
  /// (--max-memory)", "its process died: ...".
  std::string describe(worker_end end) const;

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  int input_ = -1;  ///< the parent's end of the socket the child's receiver reads
  bool out_of_memory_ = false, failed_ = false;
  limits limits_;
  std::chrono::steady_clock::time_point start_;
  double budget_ = limits_.timeout;  ///< seconds the current piece of work may take
  std::string pending_;
  std::vector<std::string> messages_;
  std::string message_;
  bool closed_ = false;
};

/// Runs `work` in a worker under `l` and returns the text it returns; a mathc::error naming the limit it broke, or
/// carrying the message of what it threw. For `expand`, `matrix` and the like.
std::string run_limited(const std::function<std::string()>& work, const limits& l);

}  // namespace mathc::proofs
