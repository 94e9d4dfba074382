// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/run/worker.cpp: fork, limits, and a line protocol. Each line the child writes starts with its kind (a
// `frame`): a message of the work, what the work threw, or that memory ran out. The parent's lines reach the child
// through a socket, which (unlike a pipe) can be written to with MSG_NOSIGNAL: a child that died is an error to
// the write, not a SIGPIPE to the parent.
#include "proofs/run/worker.hpp"

#include "proofs/prove/polynomial.hpp"

#include "core/lang/error.hpp"

#include <cln/malloc.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MATHC_ADDRESS_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define MATHC_ADDRESS_SANITIZER 1
#endif

namespace mathc::proofs {
namespace {

/// The kinds of line a child writes, each its first byte.
enum class frame : char {
  message = 'm',        ///< a message of the work, for messages()
  failure = 'f',        ///< what the work threw
  out_of_memory = 'o',  ///< an allocation failed
};

void write_all(int fd, const std::string& text) {
  for (std::size_t done = 0; done < text.size();) {
    ssize_t const n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent is gone or stopped listening: nothing more to say
    done += static_cast<std::size_t>(n);
  }
}

/// Writes one line of kind `kind`; newlines in `text` become spaces, so that it stays one.
void write_frame(int fd, frame kind, std::string text = {}) {
  for (char& c : text)
    if (c == '\n') c = ' ';
  write_all(fd, static_cast<char>(kind) + text + "\n");
}

/// CLN's own allocator would report a failed allocation as its own exception; as std::bad_alloc it is recognised
/// as memory running out wherever it happens.
void* throwing_malloc(std::size_t size) {
  if (void* p = std::malloc(size)) return p;
  throw std::bad_alloc();
}

/// The child's channel to the parent, for the one report made outside the work's own: memory running out where no
/// exception can be thrown.
int report_fd = -1;
[[noreturn]] void out_of_memory_in_library() {
  write_frame(report_fd, frame::out_of_memory);
  _exit(0);
}

/// What the child does between fork and the work: tie its life to the parent's, let go of the terminal's
/// standard input and output, and take the limits.
void become_worker(pid_t parent, const limits& l) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) _exit(1);  // the parent died before the line above
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  ::signal(SIGPIPE, SIG_IGN);
  int const null = ::open("/dev/null", O_RDWR | O_CLOEXEC);
  if (null >= 0) {
    ::dup2(null, STDIN_FILENO);
    ::dup2(null, STDOUT_FILENO);  // a worker left running must not keep `run | tee` waiting
  }
  limit_address_space(l.max_memory);
  cln::malloc_hook = throwing_malloc;
}

/// Lines from `fd`, one at a time, for the child's receiver.
class line_reader {
 public:
  explicit line_reader(int fd) : fd_(fd) {}
  std::optional<std::string> next() {
    for (;;) {
      if (auto end = buffer_.find('\n'); end != std::string::npos) {
        std::string line = buffer_.substr(0, end);
        buffer_.erase(0, end + 1);
        return line;
      }
      char chunk[4096];
      ssize_t const n = ::read(fd_, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return std::nullopt;
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

 private:
  int fd_;
  std::string buffer_;
};

}  // namespace

void limit_address_space(std::uint64_t bytes) {
#ifndef MATHC_ADDRESS_SANITIZER
  rlimit const memory{bytes, bytes};
  ::setrlimit(RLIMIT_AS, &memory);
#else
  (void)bytes;
#endif
}

std::string format_bytes(std::uint64_t bytes) {
  for (auto [unit, shift] : {std::pair{"GiB", 30}, std::pair{"MiB", 20}, std::pair{"KiB", 10}}) {
    std::uint64_t const size = std::uint64_t{1} << shift;
    if (bytes >= size && bytes % size == 0) return std::to_string(bytes / size) + " " + unit;
  }
  return std::to_string(bytes) + " bytes";
}

worker::worker(const job& work, const limits& l) : limits_(l), start_(std::chrono::steady_clock::now()) {
  int fds[2], in[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw error(std::string("cannot create a pipe for a worker: ") + std::strerror(errno));
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, in) != 0) {
    int const e = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw error(std::string("cannot create a socket for a worker: ") + std::strerror(e));
  }
  pid_t const parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) {
    int const e = errno;
    for (int fd : {fds[0], fds[1], in[0], in[1]}) ::close(fd);
    throw error(std::string("cannot start a worker process: ") + std::strerror(e));
  }
  if (pid_ == 0) {
    ::close(fds[0]);
    ::close(in[1]);
    int const out = fds[1];
    become_worker(parent, l);
    report_fd = out;
    on_allocation_failure(out_of_memory_in_library);
    line_reader lines(in[0]);
    try {
      work([out](const std::string& message) { write_frame(out, frame::message, message); }, [&] { return lines.next(); });
    } catch (const std::bad_alloc&) {
      write_frame(out, frame::out_of_memory);
    } catch (const std::exception& e) {
      write_frame(out, frame::failure, e.what());
    } catch (...) {
      write_frame(out, frame::failure, "an exception that is not a std::exception");
    }
    _exit(0);  // no destructors, no atexit handlers: they belong to the parent
  }
  ::close(fds[1]);
  ::close(in[0]);
  fd_ = fds[0];
  input_ = in[1];
}

bool worker::send(const std::string& line) {
  std::string const text = line + "\n";
  for (std::size_t done = 0; done < text.size();) {
    ssize_t const n = ::send(input_, text.data() + done, text.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

worker::worker(worker&& other) noexcept
    : pid_(other.pid_),
      fd_(other.fd_),
      input_(other.input_),
      out_of_memory_(other.out_of_memory_),
      failed_(other.failed_),
      limits_(other.limits_),
      start_(other.start_),
      budget_(other.budget_),
      pending_(std::move(other.pending_)),
      messages_(std::move(other.messages_)),
      message_(std::move(other.message_)),
      closed_(other.closed_) {
  other.pid_ = -1;
  other.fd_ = -1;
  other.input_ = -1;
}

worker& worker::operator=(worker&& other) {
  if (this == &other) return *this;
  if (pid_ > 0 || fd_ >= 0) finish();
  pid_ = other.pid_;
  fd_ = other.fd_;
  input_ = other.input_;
  out_of_memory_ = other.out_of_memory_;
  failed_ = other.failed_;
  limits_ = other.limits_;
  start_ = other.start_;
  budget_ = other.budget_;
  pending_ = std::move(other.pending_);
  messages_ = std::move(other.messages_);
  message_ = std::move(other.message_);
  closed_ = other.closed_;
  other.pid_ = -1;
  other.fd_ = -1;
  other.input_ = -1;
  return *this;
}

worker::~worker() {
  if (pid_ > 0 || fd_ >= 0 || input_ >= 0) finish();
}

bool worker::read_some() {
  if (closed_) return true;
  char buffer[1 << 14];
  ssize_t const n = ::read(fd_, buffer, sizeof buffer);
  if (n < 0 && (errno == EINTR || errno == EAGAIN)) return false;
  if (n <= 0) {
    closed_ = true;
    return true;
  }
  pending_.append(buffer, static_cast<std::size_t>(n));
  for (std::size_t end; (end = pending_.find('\n')) != std::string::npos;) {
    // The kinds of line: the work's messages are kept, without their mark.
    std::string const line = pending_.substr(0, end);
    pending_.erase(0, end + 1);
    if (line.empty()) continue;
    switch (static_cast<frame>(line[0])) {
      case frame::message: messages_.push_back(line.substr(1)); break;
      case frame::out_of_memory: out_of_memory_ = true; break;
      case frame::failure:
        failed_ = true;
        message_ = line.substr(1);
        break;
    }
  }
  return false;
}

double worker::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

worker_end worker::finish() {
  bool const killed = !closed_ && pid_ > 0;
  if (killed) ::kill(pid_, SIGKILL);
  int status = 0;
  if (pid_ > 0) {
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  if (fd_ >= 0) ::close(fd_);
  if (input_ >= 0) ::close(input_);
  pid_ = -1;
  fd_ = -1;
  input_ = -1;

  if (killed) return worker_end::timed_out;
  if (out_of_memory_) return worker_end::out_of_memory;
  if (failed_) return worker_end::failed;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    message_ = "it ended without its result";
    return worker_end::finished;
  }
  if (WIFSIGNALED(status)) {
    message_ = std::string("signal ") + std::to_string(WTERMSIG(status)) + " (" + ::strsignal(WTERMSIG(status)) + ")";
  } else {
    message_ = "exit status " + std::to_string(WEXITSTATUS(status));
  }
  return worker_end::died;
}

std::string worker::describe(worker_end end) const {
  switch (end) {
    case worker_end::finished: return "finished";
    case worker_end::failed: return message_;
    case worker_end::timed_out: {
      char text[64];
      std::snprintf(text, sizeof text, "timed out after %g s", budget_);
      return text;
    }
    case worker_end::out_of_memory:
      return "exceeded the memory limit of " + format_bytes(limits_.max_memory) + " (--max-memory)";
    case worker_end::died: return "its process died: " + message_;
  }
  return "";
}

std::string run_limited(const std::function<std::string()>& work, const limits& l) {
  worker w([&](const worker::sender& send, const worker::receiver&) {
    std::string text = work();
    // One message per line: the text's newlines travel escaped.
    std::string line;
    for (char c : text) {
      if (c == '\n') line += "\\n";
      else if (c == '\\') line += "\\\\";
      else line += c;
    }
    send(line);
  }, l);
  for (;;) {
    pollfd p{w.fd(), POLLIN, 0};
    double const left = l.timeout - w.elapsed();
    if (left <= 0) break;
    int const ready = ::poll(&p, 1, static_cast<int>(std::ceil(std::min(left, 1.0) * 1000)));
    if (ready > 0 && w.read_some()) break;
  }
  worker_end const end = w.finish();
  if (end != worker_end::finished || w.messages().empty()) {
    if (end == worker_end::failed) throw error(w.message());
    throw error(w.describe(end == worker_end::finished ? worker_end::died : end));
  }
  std::string out;
  const std::string& line = w.messages().back();
  for (std::size_t k = 0; k < line.size(); ++k) {
    if (line[k] == '\\' && k + 1 < line.size()) {
      out += line[k + 1] == 'n' ? '\n' : line[k + 1];
      ++k;
    } else {
      out += line[k];
    }
  }
  return out;
}

}  // namespace mathc::proofs
