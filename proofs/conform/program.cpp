// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/program.cpp: an implementation in another process, spoken to one JSON object a line
// (docs/conform.md, "The line protocol"). Every reply is waited for with a bound: a program that stops answering
// is stopped, never waited on for ever.
#include "proofs/conform/implementation.hpp"

#include "core/lang/error.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mathc::proofs::conform {
namespace {

/// A reply longer than this is not one: the program is not speaking the protocol.
constexpr std::size_t max_line = 1 << 20;

double number_from(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();  // how JSON writers print a NaN
  if (j.is_string()) {
    std::string const s = j.get<std::string>();
    if (s == "inf" || s == "Infinity") return std::numeric_limits<double>::infinity();
    if (s == "-inf" || s == "-Infinity") return -std::numeric_limits<double>::infinity();
    if (s == "nan" || s == "NaN") return std::numeric_limits<double>::quiet_NaN();
  }
  throw error("not a number: " + j.dump());
}

/// `line` with the bare NaN, Infinity and -Infinity that Python's json and JavaScript's writers print made strings,
/// which number_from() reads: JSON itself has no such numbers.
std::string with_non_finite_quoted(const std::string& line) {
  std::string out;
  bool in_string = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    char const c = line[k];
    if (in_string) {
      out += c;
      if (c == '\\' && k + 1 < line.size()) out += line[++k];
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    bool matched = false;
    for (const char* word : {"-Infinity", "Infinity", "NaN"}) {
      std::size_t const n = std::strlen(word);
      if (line.compare(k, n, word) == 0) {
        out += '"' + std::string(word) + '"';
        k += n - 1;
        matched = true;
        break;
      }
    }
    if (!matched) out += c;
  }
  return out;
}

/// 10, 1.5: a duration as the user wrote it.
std::string seconds(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

class program final : public implementation {
 public:
  program(const std::string& command, double timeout_seconds) : command_(command), timeout_(timeout_seconds) {
    int to_child[2], from_child[2];
    if (::pipe2(to_child, O_CLOEXEC) != 0 || ::pipe2(from_child, O_CLOEXEC) != 0)
      throw error(std::string("cannot start the program: ") + std::strerror(errno));
    pid_ = ::fork();
    if (pid_ < 0) throw error(std::string("cannot start the program: ") + std::strerror(errno));
    if (pid_ == 0) {
      ::dup2(to_child[0], 0);
      ::dup2(from_child[1], 1);
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(to_child[0]);
    ::close(from_child[1]);
    in_ = to_child[1];
    out_ = from_child[0];
    std::signal(SIGPIPE, SIG_IGN);  // a program that exits early is an EPIPE here, reported, not a signal
  }

  /// Asks which operators the program provides. Apart from the constructor, so that a failure stops the program.
  void handshake() {
    nlohmann::json const reply = ask(nlohmann::ordered_json{{"request", "operators"}});
    if (!reply.contains("operators") || !reply["operators"].is_array())
      throw error("the program " + command_ + " answered " + reply.dump() + " to the request for its operators; " +
                  "expected {\"operators\": [\"hamilton\", ...]}");
    for (const auto& name : reply["operators"]) {
      auto const id = name.is_string() ? operator_named(name.get<std::string>()) : std::nullopt;
      if (!id) throw error("the program " + command_ + " names an operator conform does not know: " + name.dump());
      provided_.insert(*id);
    }
  }

  ~program() override {
    ::close(in_);  // end of input: the program's cue to exit
    ::close(out_);
    // It is given the reply timeout to exit, then stopped.
    auto const until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_);
    int status = 0;
    while (::waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > until) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        break;
      }
      ::usleep(1000);  // a poll of the child's exit, bounded above
    }
  }
  program(const program&) = delete;
  program& operator=(const program&) = delete;

  std::string name() const override { return command_; }
  bool provides(op id) const override { return provided_.count(id) != 0; }

  std::vector<answer> evaluate(const std::vector<call>& calls) override {
    std::vector<answer> out;
    out.reserve(calls.size());
    for (const call& c : calls) out.push_back(answer_of(c, ask(request_of(c))));
    return out;
  }

 private:
  answer answer_of(const call& c, const nlohmann::json& reply) const {
    const operator_info& o = info(c.id);
    answer a;
    if (reply.contains("undefined")) {
      a.reason = reply["undefined"].is_string() ? reply["undefined"].get<std::string>() : reply["undefined"].dump();
      return a;
    }
    auto bad = [&](const std::string& why) {
      return error("the program " + command_ + " answered " + reply.dump() + " to " + request_of(c).dump() + ": " + why);
    };
    if (!reply.contains("value")) throw bad("expected {\"value\": ...} or {\"undefined\": \"why\"}");
    nlohmann::json v = reply["value"];
    if (!v.is_array()) v = nlohmann::json::array({v});
    if (static_cast<int>(v.size()) != o.result_width)
      throw bad("a value of " + std::to_string(o.result_width) + " number(s) was expected");
    try {
      for (int k = 0; k < o.result_width; ++k) a.value[k] = number_from(v[k]);
    } catch (const error& e) {
      throw bad(e.message());
    }
    a.defined = true;
    return a;
  }

  nlohmann::json ask(const nlohmann::ordered_json& message) {
    std::string const reply = read_line(send(message.dump() + "\n"));
    try {
      return nlohmann::json::parse(with_non_finite_quoted(reply));
    } catch (const nlohmann::json::exception&) {
      throw error("the program " + command_ + " answered a line that is not JSON: " + reply.substr(0, 200));
    }
  }

  /// Writes LINE to the program's input; false when it has closed its input (EPIPE). That alone is no error: a
  /// program may answer, then exit, before the request is written (`echo '{"operators": []}'`). Its answer is
  /// still read, and only a missing answer is reported.
  bool send(const std::string& line) {
    for (std::size_t sent = 0; sent < line.size();) {
      ssize_t const n = ::write(in_, line.data() + sent, line.size() - sent);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      sent += static_cast<std::size_t>(n);
    }
    return true;
  }

  /// The program's next line, within the timeout. SENT: whether the request it answers was written.
  std::string read_line(bool sent) {
    auto const until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_);
    for (;;) {
      std::size_t const end = buffer_.find('\n');
      if (end != std::string::npos) {
        std::string line = buffer_.substr(0, end);
        buffer_.erase(0, end + 1);
        return line;
      }
      if (buffer_.size() > max_line) throw error("the program " + command_ + " wrote a line over 1 MiB");
      auto const left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
      if (left.count() <= 0)
        throw error("the program " + command_ + (sent ? "" : " stopped reading its input and") +
                    " did not answer within " + seconds(timeout_) + " s");
      pollfd p{out_, POLLIN, 0};
      int const ready = ::poll(&p, 1, static_cast<int>(left.count()));
      if (ready < 0 && errno == EINTR) continue;
      if (ready <= 0) continue;  // the deadline is checked above
      char chunk[4096];
      ssize_t const n = ::read(out_, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw error("the program " + command_ + " exited before it answered");
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

  std::string command_;
  double timeout_;
  pid_t pid_ = -1;
  int in_ = -1, out_ = -1;
  std::string buffer_;
  std::set<op> provided_;
};

}  // namespace

nlohmann::ordered_json request_of(const call& c) {
  const operator_info& o = info(c.id);
  nlohmann::ordered_json args = nlohmann::ordered_json::array();
  for (int a = 0; a < o.arguments; ++a)
    args.push_back(std::vector<double>(c.x.begin() + a * o.width, c.x.begin() + (a + 1) * o.width));
  nlohmann::ordered_json r = {{"op", o.name}, {"args", args}};
  if (o.moded) r["mode"] = to_string(c.mode);
  return r;
}

std::unique_ptr<implementation> start_program(const std::string& command, double timeout_seconds) {
  auto p = std::make_unique<program>(command, timeout_seconds);
  p->handshake();
  return p;
}

}  // namespace mathc::proofs::conform
