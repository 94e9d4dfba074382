// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_conform.cpp: `mathc-verify conform`, a user's implementation of the operators held against the
// reference (docs/conform.md): a plugin, a program, or a shipped adapter.
#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "cli/conform_report.hpp"
#include "cli/option_checks.hpp"
#include "cli/report.hpp"
#include "cli/run_options.hpp"

#include "core/lang/diagnostic.hpp"
#include "core/lang/error.hpp"
#include "proofs/conform/conform.hpp"
#include "proofs/conform/storage.hpp"
#include "proofs/conform/suites.hpp"
#include "proofs/identity/select.hpp"

#include <CLI/CLI.hpp>

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <new>
#include <sstream>

namespace mathc::cli {
namespace {

namespace cf = proofs::conform;

/// A shipped adapter: a plugin of the C interface, or a program of the line protocol run by python3.
struct adapter {
  const char* name;
  const char* what;
  const char* file;
  bool program;
};

constexpr adapter adapters[] = {
    {"eigen", "Eigen's Eigen::Quaterniond (storage x y z w, as Eigen keeps it)", "mathc-adapter-eigen.so", false},
    {"boost", "Boost.Math's boost::math::quaternion<double>", "mathc-adapter-boost.so", false},
    {"sympy", "SymPy's Quaternion, exactly, through the line protocol (python3 with sympy)", "sympy_adapter.py", true},
};

/// Where the adapters are: $MATHC_ADAPTERS, else lib/mathc-verify/adapters beside this program's bin/ (installed,
/// or the build tree's).
std::filesystem::path adapter_dir() {
  if (char const* chosen = std::getenv("MATHC_ADAPTERS"); chosen && *chosen) return chosen;
  std::error_code ec;
  std::filesystem::path const self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return self.parent_path().parent_path() / "lib" / "mathc-verify" / "adapters";
}

const adapter& adapter_named(const std::string& name) {
  for (const adapter& a : adapters)
    if (name == a.name) return a;
  std::string known;
  for (const adapter& a : adapters) known += std::string(known.empty() ? "" : ", ") + a.name;
  throw error("no adapter '" + name + "'; the adapters are " + known + " (conform --list-adapters)");
}

struct conform_settings {
  std::vector<std::string> plugins, programs, adapter_names, ops, suites;
  bool under_suites = false;  ///< --suites given, with files or without
  std::size_t trials = 200;
  std::string mode = "both", format = "text", at, storage = "wxyz";
  std::size_t random = 500;
  std::uint64_t seed = 1;
  double ulps = 16, timeout = 10;
  bool list = false;
};

/// An implementation to test, and the words that select it again.
struct selected {
  std::unique_ptr<cf::implementation> impl;
  std::string name, selector;
};

std::vector<selected> select_implementations(const conform_settings& s) {
  std::vector<selected> out;
  for (const auto& p : s.plugins) out.push_back({cf::load_plugin(p), p, "--plugin " + shell_quote(p)});
  for (const auto& c : s.programs) out.push_back({cf::start_program(c, s.timeout), c, "--exec " + shell_quote(c)});
  for (const auto& n : s.adapter_names) {
    const adapter& a = adapter_named(n);
    std::filesystem::path const file = adapter_dir() / a.file;
    if (!std::filesystem::exists(file))
      throw error(std::string("the adapter ") + a.name + " is not installed: no " + file.string(), error_kind::file);
    out.push_back({a.program ? cf::start_program("python3 " + shell_quote(file.string()), s.timeout)
                             : cf::load_plugin(file.string()),
                   a.name, "--adapter " + std::string(a.name)});
  }
  cf::storage const order = *cf::parse_storage(s.storage);
  for (selected& i : out) {
    i.impl = cf::reordered(std::move(i.impl), order);
    if (order != cf::storage::scalar_first) i.selector += " --storage " + s.storage;
  }
  return out;
}

std::vector<quat_mode> modes_of(const std::string& mode) {
  if (mode == "both") return {quat_mode::standard, quat_mode::dual};
  return {*parse_mode(mode)};
}

/// `--at '1 2 3 4; 0 1 0 0'`: the arguments of one call, `;` between them, as replay lines write them.
cf::call parse_at(const std::string& text, cf::op id, quat_mode mode) {
  const cf::operator_info& o = cf::info(id);
  cf::call c{id, {}, mode};
  std::stringstream arguments(text);
  std::string argument;
  int a = 0;
  while (std::getline(arguments, argument, ';')) {
    if (a == o.arguments) break;
    std::stringstream words(argument);
    std::string word;
    int k = 0;
    while (words >> word) {
      char* end = nullptr;
      double const v = std::strtod(word.c_str(), &end);
      if (*end != '\0' || !std::isfinite(v))
        throw error("--at: '" + word + "' in argument " + std::to_string(a + 1) + " is not a finite number");
      if (k == o.width) break;
      c.x[a * o.width + k++] = v;
    }
    if (k != o.width || words >> word)
      throw error("--at: argument " + std::to_string(a + 1) + " of " + o.name + " takes " + std::to_string(o.width) +
                  " numbers" + (o.width == 8 ? " (the real parts, then the imaginary parts)" : ""));
    ++a;
  }
  if (a != o.arguments || std::getline(arguments, argument, ';'))
    throw error(std::string("--at: ") + o.name + " takes " + std::to_string(o.arguments) +
                " argument(s), separated by ';'");
  return c;
}

/// The suites of `files` (every one of proofs/suites when none) under `impl`: exit 1 when an identity's trials differ.
int suites_under(selected& impl, const std::vector<std::string>& files, std::size_t trials, std::uint64_t seed,
                 std::ostream& out) {
  proofs::loaded_suites const loaded = proofs::load_suites(proofs::suite_files(files, proofs_dirs()));
  for (const auto& e : loaded.errors) std::cerr << proofs::render(e);
  if (!loaded.errors.empty()) return exit_bad_input;
  auto const results = cf::run_suites(*impl.impl, loaded.suites, trials, seed);
  write_suites_text(out, impl.name, results, trials);
  bool const differs = std::any_of(results.begin(), results.end(), [](const auto& r) { return r.differs(); });
  return differs ? exit_unexpected_verdict : exit_ok;
}

int list_adapters(std::ostream& out) {
  std::filesystem::path const dir = adapter_dir();
  for (const adapter& a : adapters) {
    bool const here = std::filesystem::exists(dir / a.file);
    out << std::left << std::setw(7) << a.name << "  " << a.what << (here ? "" : "  [not installed]") << "\n";
  }
  return exit_ok;
}

int conform_command(const conform_settings& s, std::ostream& out) {
  std::vector<cf::op> only;
  for (const auto& name : s.ops) {
    auto const id = cf::operator_named(name);
    if (!id) {
      std::string known;
      for (const auto& o : cf::operators()) known += std::string(known.empty() ? "" : " ") + o.name;
      throw error("--op: no operator '" + name + "'; the operators are " + known);
    }
    only.push_back(*id);
  }
  std::vector<selected> impls = select_implementations(s);
  if (impls.empty()) throw error("name an implementation: --plugin LIB.so, --exec 'COMMAND' or --adapter NAME");
  if (s.under_suites) {
    if (impls.size() != 1) throw error("--suites runs the suites under one implementation");
    return suites_under(impls[0], s.suites, s.trials, s.seed, out);
  }
  if (!s.at.empty()) {
    if (only.size() != 1 || impls.size() != 1) throw error("--at replays one call: give one implementation and one --op");
    if (!impls[0].impl->provides(only[0])) throw error(impls[0].name + " does not provide " + s.ops[0]);
    cf::call const c = parse_at(s.at, only[0], modes_of(s.mode).front());
    cf::replayed const r = cf::replay(*impls[0].impl, c, s.ulps);
    write_replay(out, c, r, s.ulps);
    return cf::fails(r.how.what) ? exit_unexpected_verdict : exit_ok;
  }
  cf::conform_options options;
  options.only = only;
  options.modes = modes_of(s.mode);
  options.random = s.random;
  options.seed = s.seed;
  options.ulps = s.ulps;
  std::vector<conform_run> runs;
  bool passed = true;
  for (selected& i : impls) {
    conform_run run{cf::conform(*i.impl, options), i.selector};
    run.report.implementation = i.name;
    if (run.report.results.empty())
      throw error(i.name + " provides none of the operators asked for");
    passed = passed && run.report.passed();
    runs.push_back(std::move(run));
  }
  if (s.format == "json") write_conform_json(out, runs);
  else if (s.format == "junit") write_conform_junit(out, runs);
  else if (s.format == "md") write_conform_table(out, runs);
  else write_conform_text(out, runs);
  return passed ? exit_ok : exit_unexpected_verdict;
}

/// The watched child's activity page, for its fault handler.
cf::plugin_activity* watched_activity = nullptr;
struct sigaction fault_handlers[NSIG];

/// A fault in the child: inside a plugin's call, the child dies of it, for the parent to report; anywhere else it
/// goes back to what handled it before (a sanitizer's report, the default core dump), which the faulting
/// instruction, run again, then meets.
void on_fault(int signal) {
  if (watched_activity && watched_activity->entered.load() != watched_activity->returned.load()) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  ::sigaction(signal, &fault_handlers[signal], nullptr);
}

/// `body` run in a child process, its plugins' activity in memory shared with this one: a plugin that crashes
/// is reported with the function it was in, one whose call has not returned for `timeout` seconds is stopped
/// and reported likewise, each an error, exit status 2; otherwise the child's own exit status.
int watched(const char* command, double timeout, const std::function<int()>& body) {
  void* page = ::mmap(nullptr, sizeof(cf::plugin_activity), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (page == MAP_FAILED) return body();  // no shared page: run unwatched rather than not at all
  auto* activity = new (page) cf::plugin_activity;
  std::cout.flush();
  std::cerr.flush();
  pid_t const child = ::fork();
  if (child < 0) {
    ::munmap(page, sizeof(cf::plugin_activity));
    return body();
  }
  if (child == 0) {
    cf::record_plugin_activity(activity);
    watched_activity = activity;
    for (int signal : {SIGSEGV, SIGBUS, SIGILL, SIGFPE}) {
      struct sigaction on{};
      on.sa_handler = on_fault;
      ::sigaction(signal, &on, &fault_handlers[signal]);
    }
    int const code = guarded(command, std::cerr, body);
    std::cout.flush();
    std::cerr.flush();
    ::_exit(code);
  }
  using clock = std::chrono::steady_clock;
  std::uint64_t seen = ~std::uint64_t(0);
  auto since = clock::now();
  int status = 0;
  // A poll of the child, 10 ms apart: what it waits for is the child's exit, or a plugin call past its timeout.
  while (::waitpid(child, &status, WNOHANG) == 0) {
    std::uint64_t const entered = activity->entered.load(), returned = activity->returned.load();
    if (entered == returned || entered != seen) {
      seen = entered == returned ? ~std::uint64_t(0) : entered;
      since = clock::now();
    } else if (std::chrono::duration<double>(clock::now() - since).count() > timeout) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      std::cerr << "mathc-verify " << command << ": error: the plugin's " << activity->function
                << " did not return within " << timeout << " s (--timeout); it was stopped\n";
      ::munmap(page, sizeof(cf::plugin_activity));
      return exit_bad_input;
    }
    ::usleep(10000);
  }
  std::string const function = activity->function;
  bool const inside = activity->entered.load() != activity->returned.load();
  ::munmap(page, sizeof(cf::plugin_activity));
  if (WIFSIGNALED(status)) {
    int const signal = WTERMSIG(status);
    if (signal == SIGINT || signal == SIGTERM) return signal_status(signal);
    std::cerr << "mathc-verify " << command << ": error: the implementation crashed (signal " << signal << ", "
              << ::strsignal(signal) << ")" << (inside ? " in the plugin's " + function : std::string()) << "\n";
    return exit_bad_input;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : exit_bad_input;
}

}  // namespace

int run_under_implementation(const std::string& impl, const std::vector<std::string>& files, std::size_t trials,
                             std::uint64_t seed, std::ostream& out) {
  conform_settings s;
  bool const adapter = std::any_of(std::begin(adapters), std::end(adapters), [&](const auto& a) { return impl == a.name; });
  if (adapter) s.adapter_names = {impl};
  else if (impl.size() > 3 && impl.compare(impl.size() - 3, 3, ".so") == 0) s.plugins = {impl};
  else s.programs = {impl};
  return watched("run", s.timeout, [&] {
    std::vector<selected> impls = select_implementations(s);
    return suites_under(impls[0], files, trials, seed, out);
  });
}

action add_conform_command(CLI::App& app) {
  auto s = std::make_shared<conform_settings>();
  auto* cmd = app.add_subcommand("conform", "Hold your own implementation of the operators against the reference");
  cmd->add_option("--plugin", s->plugins, "A shared library exporting mathc_<operator> functions (mathc_conform.h)")
      ->type_name("LIB.so");
  cmd->add_option("--exec", s->programs, "A program speaking the line protocol on stdin/stdout (docs/conform.md)")
      ->type_name("'COMMAND ARGS'");
  cmd->add_option("--adapter", s->adapter_names, "A shipped adapter: eigen, boost or sympy")->type_name("NAME");
  cmd->add_flag("--list-adapters", s->list, "List the shipped adapters and whether each is installed");
  cmd->add_option("--op", s->ops, "Test only these operators (hamilton, cb, conj, qinv, ...)")
      ->delimiter(',')
      ->type_name("NAME[,NAME...]");
  cmd->add_option("--mode", s->mode, "The complex quaternions' mode: default, dual or both")
      ->check(CLI::IsMember({"default", "dual", "both"}))
      ->capture_default_str();
  cmd->add_option("--storage", s->storage,
                  "The implementation's component order: wxyz (scalar first, as Math-c) or xyzw (scalar last, as Eigen)")
      ->check(CLI::IsMember({"wxyz", "xyzw"}))
      ->capture_default_str();
  cmd->add_option("--calls", s->random, "Random calls per operator and mode, after the edge cases")
      ->check(count_check(100000000))
      ->capture_default_str();
  cmd->add_option("--seed", s->seed, "The seed of the random calls")->capture_default_str();
  cmd->add_option("--ulps", s->ulps, "The tolerance: each component within ULPS * 2^-52 * the operation's scale")
      ->check(positive_check())
      ->capture_default_str();
  cmd->add_option("--timeout", s->timeout, "Seconds a program may take to answer a request, a plugin to return")
      ->check(seconds_check())
      ->capture_default_str();
  auto* suites = cmd->add_option("--suites", s->suites,
                                 "Run the identity suites (FILES, or every one of proofs/suites) with the "
                                 "implementation's operators in place of the reference's, numerically, and report "
                                 "the identities whose trials differ")
                     ->expected(0, 1 << 20)
                     ->type_name("[FILES...]");
  cmd->add_option("--trials", s->trials, "With --suites, random trials per identity")
      ->check(count_check(100000000))
      ->capture_default_str();
  cmd->add_option("--at", s->at, "Replay one call of --op: its arguments, ';' between them")->type_name("'ARGS'");
  cmd->add_option("--format", s->format, "text, json, junit, or md (the table of conventions)")
      ->check(CLI::IsMember({"text", "json", "junit", "md"}))
      ->capture_default_str();
  cmd->footer(
      "Exit status: 0 when every operator agrees with the reference, 1 on a disagreement, 2 on bad usage or an\n"
      "implementation that cannot be driven (a plugin that does not load, a program that stops answering).\n"
      "Example: mathc-verify conform --plugin ./libmyquat.so\n"
      "         mathc-verify conform --adapter eigen --adapter boost --adapter sympy --format md\n"
      "         mathc-verify conform --exec 'python3 mine.py' --op hamilton,qinv");
  return [s, suites] {
    s->under_suites = suites->count() > 0;
    std::erase(s->suites, std::string());  // what CLI11 stores for `--suites` without files
    if (s->list) return list_adapters(std::cout);
    return watched("conform", s->timeout, [s] { return conform_command(*s, std::cout); });
  };
}

}  // namespace mathc::cli
