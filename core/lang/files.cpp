// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/files.cpp: bounded reads of regular files, and writes by rename that never follow a planted name.
#include "core/lang/files.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace mathc::lang {
namespace {

/// A descriptor closed on every path out.
class descriptor {
 public:
  explicit descriptor(int fd) : fd_(fd) {}
  descriptor(const descriptor&) = delete;
  descriptor& operator=(const descriptor&) = delete;
  ~descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  /// Closes it now, returning close's errno (0 when it succeeded): a write error can surface only here.
  int close() {
    int const fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0 ? 0 : errno;
  }

 private:
  int fd_;
};

error file_failure(std::string why) { return error(std::move(why), error_kind::file); }

error system_error(int e) { return file_failure(std::strerror(e)); }

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a plain file";
}

error not_regular(mode_t mode) { return file_failure(std::string("not a regular file (") + kind_of(mode) + ")"); }

int write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    ssize_t const n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

/// Removes the `PATH.tmp.PID[.N]` names of writers that no longer run.
void remove_stale_temporaries(const std::filesystem::path& target) {
  namespace fs = std::filesystem;
  std::string const prefix = target.filename().string() + ".tmp.";
  std::error_code ec;
  fs::path const dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::string const name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    std::string const rest = name.substr(prefix.size());
    std::string const pid = rest.substr(0, rest.find('.'));
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) continue;
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) fs::remove(entry.path(), ec);
  }
}

/// A name beside `path` that no file has, `PATH.tmp.PID.N`, linked to the unnamed file `fd` when it is one, or
/// else created empty (O_EXCL | O_NOFOLLOW: a link planted at the name fails the open). Returns the name.
std::string fresh_name(const std::string& path, int* fd, bool unnamed) {
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string const name =
        path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
    if (unnamed) {
      std::string const self = "/proc/self/fd/" + std::to_string(*fd);
      if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) return name;
    } else {
      *fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
      if (*fd >= 0) return name;
    }
    if (errno != EEXIST) throw system_error(errno);
  }
  throw file_failure("no free temporary name beside it");
}

}  // namespace

std::string read_file(const std::string& path, std::size_t limit, const std::string& too_large) {
  // O_NONBLOCK: opening a FIFO without a writer would block before fstat could refuse it.
  descriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY));
  if (fd.get() < 0) throw system_error(errno);
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0) throw system_error(errno);
  if (!S_ISREG(info.st_mode)) throw not_regular(info.st_mode);
  if (static_cast<std::uintmax_t>(info.st_size) > limit) throw file_failure(too_large);
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    ssize_t const n = ::read(fd.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw system_error(errno);
    if (n == 0) return text;
    // A file that grows while it is read (a log) is held to the limit too.
    if (text.size() + static_cast<std::size_t>(n) > limit) throw file_failure(too_large);
    text.append(buffer, static_cast<std::size_t>(n));
  }
}

void check_replaceable(const std::string& path) {
  struct stat info {};
  if (::lstat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode)) throw not_regular(info.st_mode);
}

void replace_file(const std::string& path, std::string_view contents) {
  check_replaceable(path);
  std::filesystem::path const target(path);
  remove_stale_temporaries(target);
  std::string const dir = target.parent_path().empty() ? "." : target.parent_path().string();
  int raw = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  bool const unnamed = raw >= 0;
  std::string name;
  if (!unnamed) name = fresh_name(path, &raw, false);
  descriptor fd(raw);
  int failure = write_all(fd.get(), contents);
  if (failure == 0 && ::fsync(fd.get()) != 0) failure = errno;
  if (failure == 0 && unnamed) name = fresh_name(path, &raw, true);  // on a throw, fd closes and no name is left
  if (int const closed = fd.close(); failure == 0) failure = closed;
  if (failure == 0 && std::rename(name.c_str(), path.c_str()) != 0) failure = errno;
  if (failure != 0) {
    if (!name.empty()) ::unlink(name.c_str());
    throw system_error(failure);
  }
}

}  // namespace mathc::lang
