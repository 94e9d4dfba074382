// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/console_doctest.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace mathc::cli {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool is_fence(const std::string& line) { return line.rfind("```", 0) == 0; }

}  // namespace

std::vector<console_example> console_examples(const std::string& markdown) {
  std::vector<std::string> const lines = lines_of(markdown);
  std::vector<console_example> out;
  // Adds the examples of the block of lines [begin, end), each indented by `indent`.
  auto const block = [&](std::size_t begin, std::size_t end, std::size_t indent) {
    for (std::size_t k = begin; k < end; ++k) {
      std::string const line = lines[k].substr(std::min(indent, lines[k].size()));
      if (line.rfind("$ ", 0) != 0) continue;
      console_example e{k, line.substr(2), k + 1, k + 1, indent, {}};
      while (e.end_output < end && lines[e.end_output].substr(std::min(indent, lines[e.end_output].size())).rfind("$ ", 0) != 0) {
        e.expected += lines[e.end_output].substr(std::min(indent, lines[e.end_output].size())) + "\n";
        ++e.end_output;
      }
      out.push_back(std::move(e));
      k = out.back().end_output - 1;
    }
  };
  bool fenced = false;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (is_fence(lines[k])) {
      if (fenced || lines[k] != "```console") {
        // Skip to the closing fence of any other block, so that its contents are not read as indented ones.
        std::size_t close = k + 1;
        while (close < lines.size() && !is_fence(lines[close])) ++close;
        k = close;
        continue;
      }
      std::size_t close = k + 1;
      while (close < lines.size() && !is_fence(lines[close])) ++close;
      block(k + 1, close, 0);
      k = close;
      continue;
    }
    bool const indented_start = lines[k].rfind("    $ mathc-verify", 0) == 0 && (k == 0 || lines[k - 1].empty());
    if (!indented_start) continue;
    std::size_t end = k;
    while (end < lines.size() && lines[end].rfind("    ", 0) == 0) ++end;
    block(k, end, 4);
    k = end;
  }
  return out;
}

std::string run_console_command(const std::string& command, const std::string& program, const std::string& folder,
                                double seconds) {
  // `mathc-verify` on the PATH is this program: a folder of one link, first on the PATH.
  std::error_code ec;
  std::filesystem::path const bin = std::filesystem::temp_directory_path() /
                                    ("mathc-doctest-" + std::to_string(::getpid()));
  std::filesystem::create_directories(bin, ec);
  std::filesystem::remove(bin / "mathc-verify", ec);
  std::filesystem::create_symlink(program, bin / "mathc-verify", ec);

  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) return "doctest: cannot make a pipe\n";
  pid_t const child = ::fork();
  if (child < 0) return "doctest: cannot fork\n";
  if (child == 0) {
    ::setpgid(0, 0);  // its own group, so that a stop reaches the commands of its pipeline too
    ::dup2(pipe_fds[1], STDOUT_FILENO);
    ::dup2(pipe_fds[1], STDERR_FILENO);
    int const null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, STDIN_FILENO);
    std::string const path = bin.string() + ":" + (std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin");
    ::setenv("PATH", path.c_str(), 1);
    ::setenv("MATHC_PROGRESS", "none", 1);
    ::setenv("NO_COLOR", "1", 1);
    if (::chdir(folder.c_str()) != 0) ::_exit(126);
    ::execl("/bin/bash", "bash", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  std::string out;
  auto const deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  bool stopped = false;
  for (char buffer[4096];;) {
    auto const left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      ::kill(-child, SIGKILL);
      stopped = true;
      break;
    }
    pollfd p{pipe_fds[0], POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    ssize_t const n = ::read(pipe_fds[0], buffer, sizeof buffer);
    if (n <= 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(pipe_fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  std::filesystem::remove_all(bin, ec);
  if (stopped) out += "doctest: stopped after " + std::to_string(seconds) + " s (--timeout)\n";
  if (!out.empty() && out.back() != '\n') out += "\n";
  return out;
}

std::string with_outputs(const std::string& markdown, const std::vector<console_example>& examples,
                         const std::vector<std::string>& outputs) {
  std::vector<std::string> const lines = lines_of(markdown);
  std::string out;
  std::size_t next = 0;
  for (std::size_t k = 0; k < examples.size(); ++k) {
    const auto& e = examples[k];
    for (; next < e.first_output; ++next) out += lines[next] + "\n";
    for (const auto& line : lines_of(outputs[k])) out += (line.empty() ? "" : std::string(e.indent, ' ')) + line + "\n";
    next = e.end_output;
  }
  for (; next < lines.size(); ++next) out += lines[next] + "\n";
  if (!markdown.empty() && markdown.back() != '\n' && !out.empty()) out.pop_back();
  return out;
}

}  // namespace mathc::cli
