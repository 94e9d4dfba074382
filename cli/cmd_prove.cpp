// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_prove.cpp: `mathc-verify prove 'LHS == RHS [given P == Q]' --vars 'U V : quat'`: one identity, decided
// by the engine `run` uses and reported the same way.
#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "cli/input_options.hpp"
#include "cli/option_checks.hpp"
#include "cli/run_options.hpp"

#include "core/lang/diagnostic.hpp"
#include "cli/report.hpp"
#include "proofs/run/runner.hpp"
#include "proofs/identity/select.hpp"
#include "proofs/identity/suite.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <functional>
#include <iostream>
#include <memory>

namespace mathc::cli {
namespace {

struct prove_settings : decision_settings {
  std::string statement;
  std::string vars;
  std::string mode = "default";
  std::string format = "text";
  std::string replay;
  std::vector<std::string> loads;
  std::string variant;
};

int prove_command(const prove_settings& s) {
  std::ostream& out = std::cout;
  std::ostream& err = std::cerr;
  proofs::run_options options = decision_options(s);
  if (!s.replay.empty()) options.replay = s.replay;
  quat_mode const mode = *parse_mode(s.mode);  // --mode is checked against the two names
  auto const format = *cli::parse_report_format(s.format);

  std::shared_ptr<const lang::definitions> variant;
  if (!s.variant.empty()) variant = lang::load_definitions(s.variant, lang::definitions_kind::variant);
  std::vector<proofs::suite> one;
  one.push_back(proofs::single_identity(s.statement, s.vars, mode, loaded_definitions(s.loads, variant)));
  std::vector<const proofs::identity*> const ids = proofs::identities_of(one);
  cli::progress_meter meter(err, ::isatty(STDERR_FILENO) == 1 ? progress_style::line : progress_style::none);
  cli::report rep;
  rep.seed = options.seed;
  rep.results = proofs::run(
      ids, options, [&](std::size_t done, std::size_t total, const proofs::result& r) { meter.update(done, total, r); });
  meter.finish();
  rep.replay_command = [&](const proofs::result& r) {
    std::string command = "mathc-verify prove " + cli::shell_quote(s.statement);
    if (!s.vars.empty()) command += " --vars " + cli::shell_quote(s.vars);
    if (mode == quat_mode::dual) command += " --mode dual";
    for (const auto& path : s.loads) command += " --load " + cli::shell_quote(path);
    if (!s.variant.empty()) command += " --variant " + cli::shell_quote(s.variant);
    return command + " --replay " + cli::shell_quote(r.counter->replay);
  };
  cli::write_report(out, rep, format, format == cli::report_format::text && cli::stdout_wants_colour());
  out << std::flush;
  return proofs::summarize(rep.results).ok == rep.results.size() ? exit_ok : exit_unexpected_verdict;
}

}  // namespace

action add_prove_command(CLI::App& app) {
  auto s = std::make_shared<prove_settings>();
  auto* cmd = app.add_subcommand("prove", "Decide one identity with the engine of `run`, and report it the same way");
  cmd->add_option("identity,--identity", s->statement, "The identity, 'LHS == RHS' or 'LHS == RHS given P == Q'")->required();
  add_input_options(*cmd, s->vars, s->mode);
  add_decision_options(*cmd, *s, "all the work on the identity: trials, exact checks, proof", false);
  add_load_option(*cmd, s->loads);
  add_variant_option(*cmd, s->variant);
  cmd->add_option("--format", s->format, "Report format")
      ->check(CLI::IsMember({"text", "json", "junit"}))
      ->capture_default_str();
  cmd->add_option("--replay", s->replay, "Check a counterexample's inputs only, from a report's replay line")
      ->type_name("TOKEN");
  cmd->footer(
      "The identity is expected to hold: exit status 0 when it is proved (or, unproved, survives the trials),\n"
      "1 when it is refuted, conditional or an error, 2 on bad usage or an identity that does not parse.\n"
      "Example: mathc-verify prove 'U*V == (x0*V)^(U*x0)' --vars 'U V : quat'");
  return [s] { return prove_command(*s); };
}

}  // namespace mathc::cli
