// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_diff.cpp: `mathc-verify diff --variant FILE [SUITE.mcv ...]`: decides the suites under the standard
// algebra and under a variant (core/lang/definitions.hpp), with the same inputs, and prints what changed.
#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "cli/evidence_text.hpp"
#include "cli/run_options.hpp"
#include "cli/suggest.hpp"

#include "proofs/compare/baseline.hpp"
#include "cli/report.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <memory>

namespace mathc::cli {
namespace {

struct diff_settings : engine_settings {
  std::string variant;
  bool all = false;
  std::string format = "text";
};

/// One identity decided twice.
struct change {
  const proofs::result* before;
  const proofs::result* after;
  bool changed() const { return before->got != after->got || !proofs::same_condition(before->condition, after->condition); }
  /// It held under the standard algebra (proved, or numeric) and does not under the variant.
  bool broken() const {
    return proofs::meets(before->got, proofs::expectation::holds) &&
           !proofs::meets(after->got, proofs::expectation::holds);
  }
};

/// `proved`, or `conditional when U3 = 0`.
std::string state(const proofs::result& r) {
  std::string out = proofs::to_string(r.got);
  if (r.condition) out += " when " + shown_condition(r);
  return out;
}

nlohmann::ordered_json state_json(const proofs::result& r) {
  nlohmann::ordered_json j;
  j["verdict"] = proofs::to_string(r.got);
  j["condition"] = r.condition ? nlohmann::ordered_json(*r.condition) : nlohmann::ordered_json(nullptr);
  return j;
}

void print_errors(std::ostream& err, const proofs::loaded_suites& loaded) {
  for (const auto& e : loaded.errors) err << proofs::render(e);
}

int diff_command(const diff_settings& s) {
  std::ostream& out = std::cout;
  std::ostream& err = std::cerr;
  proofs::run_options const options = decision_options(s);
  auto const variant = lang::load_definitions(s.variant, lang::definitions_kind::variant);
  proofs::loaded_suites const standard = load_engine_suites(s, engine_definitions(s, nullptr));
  proofs::loaded_suites const varied = load_engine_suites(s, engine_definitions(s, variant));
  if (!standard.errors.empty() || !varied.errors.empty()) {
    print_errors(err, standard.errors.empty() ? varied : standard);
    return exit_bad_input;
  }
  std::vector<const proofs::identity*> const all_before = proofs::identities_of(standard.suites);
  std::vector<const proofs::identity*> const all_after = proofs::identities_of(varied.suites);
  std::vector<std::string> names;
  for (const auto* id : all_before) names.push_back(proofs::qualified_name(*id));
  std::vector<std::size_t> const chosen = proofs::select(names, s.filters);
  if (!s.filters.empty() && chosen.empty()) {
    err << no_match_message("diff", s.filters, names);
    return exit_bad_input;
  }
  std::vector<const proofs::identity*> before_ids, after_ids;
  for (std::size_t k : chosen) {
    before_ids.push_back(all_before[k]);
    after_ids.push_back(all_after[k]);
  }

  auto const style = ::isatty(STDERR_FILENO) == 1 ? progress_style::line : progress_style::none;
  cli::progress_meter meter_before(err, style);
  std::vector<proofs::result> const before = proofs::run(
      before_ids, options, [&](std::size_t d, std::size_t t, const proofs::result& r) { meter_before.update(d, t, r); });
  meter_before.finish();
  cli::progress_meter meter_after(err, style);
  std::vector<proofs::result> const after = proofs::run(
      after_ids, options, [&](std::size_t d, std::size_t t, const proofs::result& r) { meter_after.update(d, t, r); });
  meter_after.finish();

  std::vector<change> changes;
  std::size_t changed = 0, broken = 0;
  for (std::size_t k = 0; k < before.size(); ++k) {
    change const c{&before[k], &after[k]};
    changed += c.changed();
    broken += c.broken();
    if (s.all || c.changed()) changes.push_back(c);
  }

  if (s.format == "json") {
    nlohmann::ordered_json j;
    j["variant"] = variant->variant;
    j["seed"] = options.seed;
    j["results"] = nlohmann::ordered_json::array();
    for (const auto& c : changes) {
      nlohmann::ordered_json r;
      r["suite"] = c.before->suite;
      r["name"] = c.before->name;
      r["before"] = state_json(*c.before);
      r["after"] = state_json(*c.after);
      r["changed"] = c.changed();
      r["broken"] = c.broken();
      j["results"].push_back(std::move(r));
    }
    j["summary"] = {{"total", before.size()}, {"changed", changed}, {"broken", broken}};
    out << j.dump() << "\n";
  } else {
    std::size_t width = 0;
    for (const auto& c : changes) width = std::max(width, c.before->suite.size() + 1 + c.before->name.size());
    for (const auto& c : changes) {
      std::string const name = proofs::qualified_name(*c.before);
      out << name << std::string(width - name.size(), ' ') << "  " << state(*c.before) << " -> "
          << state(*c.after) << (c.broken() ? "  BROKEN (held before)" : "") << "\n";
    }
    out << "variant " << variant->variant << ": " << before.size() << " identities, " << changed << " changed, "
        << broken << " broken; seed " << options.seed << "\n";
  }
  out << std::flush;
  return broken ? exit_unexpected_verdict : exit_ok;
}

}  // namespace

action add_diff_command(CLI::App& app) {
  auto s = std::make_shared<diff_settings>();
  auto* cmd = app.add_subcommand("diff", "Decide the suites under the standard algebra and under a variant, and "
                                         "show the verdicts that change");
  add_engine_options(*cmd, *s);
  cmd->add_option("--variant", s->variant, "The variant file (rebind lines and functions): docs/variants.md")
      ->type_name("FILE")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_flag("--all", s->all, "Show every identity, not only those whose verdict or condition changed");
  cmd->add_option("--format", s->format, "Output format")->check(CLI::IsMember({"text", "json"}))->capture_default_str();
  cmd->footer(
      "Each line: suite.name  before -> after, a verdict and, for a conditional, its condition.\n"
      "Exit status: 0, or 1 when an identity that held under the standard algebra (proved or numeric) does not\n"
      "hold under the variant, 2 on bad usage or a file that does not parse.\n"
      "Example: mathc-verify diff --variant proofs/suites/variants/cinv_prose.variant proofs/suites/inverse.mcv");
  return [s] { return diff_command(*s); };
}

}  // namespace mathc::cli
