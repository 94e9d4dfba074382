// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/cli.hpp"

#include "cli/command.hpp"
#include "cli/option_checks.hpp"
#include "cli/report.hpp"
#include "cli/suggest.hpp"
#include "cli/version.hpp"
#include "core/lang/source.hpp"
#include "proofs/run/runner.hpp"
#include "proofs/identity/suite.hpp"

#include <CLI/CLI.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>
#include <iostream>
#include <new>

namespace mathc::cli {

namespace {

/// The last resort: an exception that escapes a noexcept function or a destructor is still a message and exit 2,
/// never an abort.
[[noreturn]] void on_terminate() {
  std::string what = "an unknown error";
  try {
    if (auto const e = std::current_exception()) std::rethrow_exception(e);
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
  }
  std::fputs(("mathc-verify: internal error: " + what + "\n").c_str(), stderr);
  std::_Exit(exit_bad_input);
}

/// The long options `cmd` takes, `--trials`, and those of the command line as a whole.
std::vector<std::string> long_options(const CLI::App& cmd) {
  std::vector<std::string> out;
  for (const CLI::App* a = &cmd; a; a = a->get_parent())
    for (const CLI::Option* o : a->get_options())
      for (const auto& name : o->get_lnames()) out.push_back("--" + name);
  return out;
}

/// An unknown command or long option, named with the nearest known one: CLI11 would say only "A subcommand is
/// required", or take `--trails 10` as the file `10`.
std::optional<std::string> unknown_word(const CLI::App& app, int argc, char** argv) {
  int k = 1;
  while (k < argc && argv[k][0] == '-') {
    std::string_view const arg = argv[k];
    bool const takes_value = arg == "--max-input" || arg == "--color" || arg == "--allow-load";
    if (takes_value) ++k;
    else if (!arg.starts_with("--max-input=") && !arg.starts_with("--color=") && !arg.starts_with("--allow-load="))
      return std::nullopt;  // --help: CLI11's
    ++k;
  }
  if (k >= argc) return std::nullopt;
  std::string const word = argv[k];
  const CLI::App* cmd = nullptr;
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    names.push_back(sub->get_name());
    if (sub->get_name() == word) cmd = sub;
  }
  if (!cmd) {
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
    std::string const near = did_you_mean(word, names);
    return "mathc-verify: error: unknown command '" + word + "'" + (near.empty() ? "." : near) + " The commands: " +
           all + " (mathc-verify --help)\n";
  }
  std::vector<std::string> const options = long_options(*cmd);
  for (int j = k + 1; j < argc; ++j) {
    std::string_view const arg = argv[j];
    if (arg == "--") break;
    if (!arg.starts_with("--") || arg == "--help") continue;
    std::string const name(arg.substr(0, arg.find('=')));
    if (std::find(options.begin(), options.end(), name) == options.end())
      return "mathc-verify " + word + ": error: unknown option '" + name + "'" + did_you_mean(name, options) +
             " (mathc-verify " + word + " --help lists them)\n";
  }
  return std::nullopt;
}

/// An option of `cmd` or of the command line as a whole named `name` (`-j`, `--vars`), or null.
const CLI::Option* find_option(const CLI::App& cmd, const std::string& name) {
  for (const CLI::App* a = &cmd; a; a = a->get_parent())
    if (const CLI::Option* o = a->get_option_no_throw(name)) return o;
  return nullptr;
}

/// argv with each argument that CLI11 would take for options though it is Math-c (`expand '-hU'` printed the
/// help, `eval -x0` was "not expected") written `--NAME=ARG`, NAME being the command's positional that also has
/// a long form (`expression`, `statements`, `identity`).
std::vector<std::string> math_arguments(const CLI::App& app, int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  std::size_t k = 1;
  while (k < args.size() && args[k].starts_with("-")) k += args[k].find('=') == std::string::npos ? 2 : 1;
  if (k >= args.size()) return args;
  const CLI::App* cmd = nullptr;
  for (const CLI::App* sub : app.get_subcommands({}))
    if (sub->get_name() == args[k]) cmd = sub;
  if (!cmd) return args;
  std::string alias;
  for (const CLI::Option* o : cmd->get_options())
    if (o->get_positional() && !o->get_lnames().empty()) alias = "--" + o->get_lnames().front();
  if (alias.empty()) return args;
  bool value_next = false;
  for (std::size_t j = k + 1; j < args.size(); ++j) {
    std::string& arg = args[j];
    if (arg == "--") break;
    if (value_next || arg.size() < 2 || arg[0] != '-') {
      value_next = false;
      continue;
    }
    bool is_option = false;
    if (arg.starts_with("--")) {
      const CLI::Option* o = find_option(*cmd, arg.substr(0, arg.find('=')));
      is_option = o != nullptr;
      value_next = o && o->get_expected_max() != 0 && arg.find('=') == std::string::npos;
    } else if (const CLI::Option* o = find_option(*cmd, arg.substr(0, 2))) {
      // `-j4` and `-j 4` are options; a flag only alone, or in a cluster of flags (`-xq`).
      if (o->get_expected_max() != 0) {
        is_option = true;
        value_next = arg.size() == 2;
      } else {
        is_option = true;
        for (std::size_t c = 2; c < arg.size() && is_option; ++c) {
          const CLI::Option* f = find_option(*cmd, std::string("-") + arg[c]);
          is_option = f && f->get_expected_max() == 0;
        }
      }
    }
    if (!is_option) arg = alias + "=" + arg;
  }
  return args;
}

/// Whether file descriptors 0, 1 and 2 were all open. Each closed one is opened on /dev/null, so that no file
/// the command opens later (a baseline, a cache) gets its number and receives the report.
bool standard_streams_open() {
  bool all = true;
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    all = all && fd != 1;
    int const null = ::open("/dev/null", O_RDWR);
    if (null >= 0 && null != fd) {
      ::dup2(null, fd);
      ::close(null);
    }
  }
  return all;
}

/// Why standard output did not receive everything written to it (`> /dev/full`, a closed pipe, `>&-`), if so.
std::optional<std::string> output_lost(bool stdout_closed) {
  if (stdout_closed) return std::string("standard output is closed");
  errno = 0;  // what the failing write of the flush leaves is the reason
  std::cout.flush();
  bool const failed = std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout;
  if (!failed) return std::nullopt;
  return std::string(errno ? std::strerror(errno) : "a write to standard output failed");
}

int dispatch(int argc, char** argv) {
  CLI::App app{"mathc-verify: the Math-c quaternion algebra, executable and checkable"};
  app.require_subcommand(1);
  app.fallthrough();
  app.set_version_flag("--version", version_text());
  std::string max_input = std::to_string(lang::input_limit());
  app.add_option("--max-input", max_input,
                 "Bytes that one suite, definitions file, Markdown page or standard input may hold (K, M, G suffixes)")
      ->check(bytes_check())
      ->capture_default_str();
  std::string colour = "auto";
  app.add_option("--color", colour, "Colour the text report: auto (on a terminal, unless NO_COLOR is set), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->capture_default_str();

  std::vector<std::string> load_folders;
  app.add_option("--allow-load", load_folders,
                 "A folder whose .m files a suite's `load` may read, besides the suite's own (repeatable)")
      ->type_name("FOLDER")
      ->check(CLI::ExistingDirectory);

  std::vector<std::pair<CLI::App*, action>> added;
  for (const command& c : commands()) {
    action run = c.add(app);
    added.emplace_back(app.get_subcommand(c.name), std::move(run));
  }

  if (auto const message = unknown_word(app, argc, argv)) {
    std::cerr << *message;
    return exit_bad_input;
  }
  std::vector<std::string> args = math_arguments(app, argc, argv);
  args.erase(args.begin());                 // the program's name
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e) == 0 ? exit_ok : exit_bad_input;  // --help, --version
    // CLI11's words, under the same prefix as every other error of the command.
    std::string command = "mathc-verify";
    for (const auto& [sub, run] : added)
      if (sub->parsed()) command += " " + sub->get_name();
    std::cerr << command << ": error: " << e.what() << "\n"
              << "Run '" << command << " --help' for more information.\n";
    return exit_bad_input;
  }
  lang::set_input_limit(*parse_bytes(max_input));
  set_colour_choice(*parse_colour_choice(colour));  // CLI11 checked it
  proofs::allow_loads_from(load_folders);

  for (const auto& [sub, run] : added)
    if (sub->parsed()) return guarded(sub->get_name(), std::cerr, run);
  return exit_bad_input;
}

}  // namespace

int main(int argc, char** argv) {
  std::set_terminate(on_terminate);
  bool const stdout_closed = !standard_streams_open();
  // A reader that goes away (`run | head -1`) is a write error to report, not a signal that ends the run before
  // the baseline it asked for is written.
  std::signal(SIGPIPE, SIG_IGN);
  // Each command reports its own errors; what escapes one is still a message and exit 2.
  try {
    int const status = dispatch(argc, argv);
    if (std::optional<std::string> const lost = output_lost(stdout_closed)) {
      std::cerr << "mathc-verify" << (argc > 1 && argv[1][0] != '-' ? std::string(" ") + argv[1] : "")
                << ": error: cannot write the output: " << *lost << "\n";
      return exit_bad_input;
    }
    return status;
  } catch (const proofs::interrupted& e) {
    std::cerr << "mathc-verify: interrupted by SIG" << ::sigabbrev_np(e.signal()) << "\n";
    return signal_status(e.signal());
  } catch (const std::bad_alloc&) {
    std::cerr << "mathc-verify: error: out of memory (--max-memory, or the address space the shell allows)\n";
  } catch (const std::exception& e) {
    std::cerr << "mathc-verify: error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "mathc-verify: error: an unknown error\n";
  }
  return exit_bad_input;
}

}  // namespace mathc::cli
