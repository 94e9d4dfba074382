// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_classify.cpp: `mathc-verify classify [FILE]`: the properties of each product, decided by the engine
// from proofs/suites/classify.mcv (or FILE) and laid out as a table (proofs/compare/classify.hpp).
#include "cli/algebra.hpp"

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "cli/option_checks.hpp"
#include "cli/run_options.hpp"

#include "cli/classify_report.hpp"
#include "proofs/compare/classify.hpp"
#include "cli/report.hpp"
#include "proofs/identity/select.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <fstream>
#include <functional>
#include <iostream>
#include <memory>

namespace mathc::cli {
namespace {

struct classify_settings : decision_settings {
  std::string file;
  std::string format = "text";
  bool transpose = false;
};

/// FILE, or classify.mcv in the first directory of proofs_dirs() that has it.
std::string suite_path(const std::string& named) {
  if (!named.empty()) return named;
  std::string tried;
  for (const auto& dir : proofs_dirs()) {
    std::string const candidate = dir + "/classify.mcv";
    if (std::ifstream(candidate)) return candidate;
    tried += (tried.empty() ? "" : ", ") + dir;
  }
  throw error("no classify.mcv in " + tried + ": name the suite file");
}

int classify_command(const classify_settings& s) {
  std::ostream& out = std::cout;
  std::ostream& err = std::cerr;
  proofs::run_options const options = decision_options(s);

  proofs::loaded_suites const loaded = proofs::load_suites({suite_path(s.file)});
  if (!loaded.errors.empty()) {
    for (const auto& e : loaded.errors) err << proofs::render(e);
    return exit_bad_input;
  }
  const proofs::suite& suite = loaded.suites.front();
  cli::progress_meter meter(err, ::isatty(STDERR_FILENO) == 1 ? progress_style::line : progress_style::none);
  proofs::classification const c = proofs::classify(
      suite, options, [&](std::size_t done, std::size_t total, const proofs::result& r) { meter.update(done, total, r); });
  meter.finish();
  write_classification(out, c, *parse_classify_format(s.format), s.transpose);
  out << std::flush;
  return proofs::all_ok(c) ? exit_ok : exit_unexpected_verdict;
}

}  // namespace

action add_classify_command(CLI::App& app) {
  auto s = std::make_shared<classify_settings>();
  auto* cmd = app.add_subcommand(
      "classify", "Decide which algebraic properties each product has, and print them as a table");
  cmd->add_option("suite", s->file, "The suite of properties; proofs/suites/classify.mcv when omitted")
      ->check(CLI::ExistingFile);
  cmd->add_option("--format", s->format, "text, md (Markdown) or json")
      ->check(CLI::IsMember({"text", "md", "markdown", "json"}))
      ->capture_default_str();
  cmd->add_flag("--transpose", s->transpose, "Swap rows and columns of the text or Markdown table");
  add_decision_options(*cmd, *s, "all the work on one identity");
  cmd->footer(
      "Each identity of the suite is named ROW.PROPERTY (cb.associative, hamilton.composition): a row per product\n"
      "(the CB product, the Hamilton product, complex quaternions in default and in dual mode), a column per\n"
      "property. A cell is proved, refuted, conditional, numeric (no counterexample, no proof in time) or error;\n"
      "a footnote gives the counterexample, the condition or the reason. Markdown and JSON have a row per product;\n"
      "the text table a row per property, to fit a terminal (--transpose swaps either). A cell marked ! does not\n"
      "meet the suite's expectation: exit status 1 then, 2 on bad usage or a suite that does not parse.\n"
      "Add a property: a line `holds cb.my_property: ...` in a copy of proofs/suites/classify.mcv, named as FILE.\n"
      "Example: mathc-verify classify --format md --jobs 2");
  return [s] { return classify_command(*s); };
}

}  // namespace mathc::cli
