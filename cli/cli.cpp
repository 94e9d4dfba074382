// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/cli.hpp"

#include "cli/algebra.hpp"
#include "cli/option_checks.hpp"
#include "core/lang/source.hpp"
#include "proofs/runner.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <iostream>
#include <new>

namespace mathc::cli {

// The commands of issue 4 each register their own subcommand and options, and return what to run when it is
// given (cli/cmd_run.cpp, cli/cmd_prove.cpp, cli/cmd_list.cpp).
std::function<int()> add_run_command(CLI::App& app);
std::function<int()> add_prove_command(CLI::App& app);
std::function<int()> add_list_command(CLI::App& app);
std::function<int()> add_diff_command(CLI::App& app);  // cli/cmd_diff.cpp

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

int dispatch(int argc, char** argv) {
  CLI::App app{"mathc-verify: the Math-c quaternion algebra, executable and checkable"};
  app.require_subcommand(1);
  app.fallthrough();
  app.set_version_flag("--version", "mathc-verify 0.1.0");
  std::string max_input = std::to_string(lang::input_limit());
  app.add_option("--max-input", max_input,
                 "Bytes that one suite, definitions file, Markdown page or standard input may hold (K, M, G suffixes)")
      ->check(bytes_check())
      ->capture_default_str();

  std::string statements;
  auto* eval_cmd = app.add_subcommand("eval", "Run Math-c statements and print what Math-c prints");
  eval_cmd->add_option("statements", statements, "Statements; read from standard input when omitted or '-'");
  eval_cmd->footer("Example: mathc-verify eval 'q = cos(pi/6) <-> sin(pi/6)*[0 0 1]; q^[0 1 0 0]^q°'");

  std::vector<std::string> files;
  auto* doctest_cmd =
      app.add_subcommand("doctest", "Run the `>>>` transcripts of Markdown files and compare their output");
  doctest_cmd->add_option("files", files, "Markdown files")->required()->check(CLI::ExistingFile);

  auto const run_action = add_run_command(app);
  auto const prove_action = add_prove_command(app);
  auto const list_action = add_list_command(app);
  auto const diff_action = add_diff_command(app);
  auto const algebra_action = add_algebra_commands(app);  // expand, matrix, classify: cli/algebra.hpp

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int const status = app.exit(e);
    return status == 0 ? exit_ok : exit_bad_input;
  }
  lang::set_input_limit(*parse_bytes(max_input));

  if (*eval_cmd) {
    if (statements.empty() || statements == "-") {
      try {
        return eval(lang::read_source(std::cin, "<stdin>").text, "<stdin>", std::cout, std::cerr);
      } catch (const lang::read_error& e) {
        std::cerr << e.rendered();
        return exit_bad_input;
      }
    }
    return eval(statements, "<eval>", std::cout, std::cerr);
  }
  if (*doctest_cmd) return doctest(files, std::cout, std::cerr);
  if (app.got_subcommand("run")) return run_action();
  if (app.got_subcommand("prove")) return prove_action();
  if (app.got_subcommand("list")) return list_action();
  if (app.got_subcommand("diff")) return diff_action();
  if (auto const status = algebra_action()) return *status;
  return exit_bad_input;
}

}  // namespace

int main(int argc, char** argv) {
  std::set_terminate(on_terminate);
  // Each command reports its own errors; what escapes one is still a message and exit 2.
  try {
    return dispatch(argc, argv);
  } catch (const proofs::interrupted& e) {
    std::cerr << "mathc-verify: interrupted by SIG" << ::sigabbrev_np(e.signal()) << "\n";
    return signal_status(e.signal());
  } catch (const std::bad_alloc&) {
    std::cerr << "mathc-verify: error: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "mathc-verify: error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "mathc-verify: error: an unknown error\n";
  }
  return exit_bad_input;
}

}  // namespace mathc::cli
