// SPDX-License-Identifier: GPL-2.0-or-later
// cli/command.hpp: the table of mathc-verify's commands. Each registers its subcommand and options and returns
// what runs it; the dispatcher runs the one given through guarded(), the one place where what a command throws
// becomes a message and exit status 2.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace mathc::cli {

/// What a command runs once its options are parsed: its exit status.
using action = std::function<int()>;

/// A subcommand: `add` registers `name`, its options and help on the application and returns its action.
struct command {
  const char* name;
  action (*add)(CLI::App& app);
};

/// Every command, in the order `--help` lists them.
const std::vector<command>& commands();

/// `run()`, with what it throws reported on `err` as `mathc-verify NAME: error: message` (a read, definitions or
/// suite error with its place instead) and exit status 2. An interruption and running out of memory go on to
/// main's handlers.
int guarded(const std::string& name, std::ostream& err, const action& run);

action add_eval_command(CLI::App& app);      // cli/cmd_eval.cpp
action add_doctest_command(CLI::App& app);   // cli/cmd_doctest.cpp
action add_run_command(CLI::App& app);       // cli/cmd_run.cpp
action add_prove_command(CLI::App& app);     // cli/cmd_prove.cpp
action add_list_command(CLI::App& app);      // cli/cmd_list.cpp
action add_diff_command(CLI::App& app);      // cli/cmd_diff.cpp
action add_expand_command(CLI::App& app);    // cli/cmd_expand.cpp
action add_matrix_command(CLI::App& app);    // cli/cmd_matrix.cpp
action add_classify_command(CLI::App& app);  // cli/cmd_classify.cpp
action add_repl_command(CLI::App& app);      // cli/cmd_repl.cpp
action add_conform_command(CLI::App& app);   // cli/cmd_conform.cpp
action add_merge_command(CLI::App& app);     // cli/cmd_merge.cpp

/// `run --impl IMPL FILES`, which is `conform --suites FILES` under IMPL: a plugin (a path ending in .so), an
/// adapter's name, or else a program's command line (cli/cmd_conform.cpp).
int run_under_implementation(const std::string& impl, const std::vector<std::string>& files, std::size_t trials,
                             std::uint64_t seed, std::ostream& out);

struct limit_settings;  // cli/option_checks.hpp

/// `mathc-verify repl` on the standard streams under `bounds` (cli/cmd_repl.cpp); `eval` on a terminal without
/// statements too.
int repl(const limit_settings& bounds, const std::vector<std::string>& loads = {});

}  // namespace mathc::cli
