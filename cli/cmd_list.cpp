// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_list.cpp: `mathc-verify list [SUITE.mcv ...]`: the suites' identities, `suite.name  expected  statement`,
// or as one JSON document, with each side's expansion for a second engine to decide them (`--format json --expand`).
#include "cli/algebra.hpp"
#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cli/run_options.hpp"

#include "core/lang/error.hpp"
#include "proofs/identity/select.hpp"
#include "proofs/identity/sides.hpp"
#include "symbolic/print.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <functional>
#include <iostream>
#include <memory>

namespace mathc::cli {
namespace {

struct list_settings {
  std::vector<std::string> files;
  std::vector<std::string> filters;
  std::string format = "text";
  bool expand = false;
  limit_settings bounds;
};

using json = nlohmann::ordered_json;

/// One identity as a JSON object; with `expand`, its sides (and condition's) expanded as `expand --format json`
/// prints a value, or the reason they could not be.
json identity_json(const proofs::identity& id, bool expand) {
  json j{{"suite", id.suite},
         {"name", id.name},
         {"expected", proofs::to_string(id.expected)},
         {"statement", id.statement()},
         {"mode", to_string(id.mode)}};
  std::vector<sym::variable> variables;
  json inputs = json::array();
  for (const auto& b : id.scope)
    if (b->from == proofs::binding::source::input) {
      variables.push_back({b->name, b->kind});
      inputs.push_back({{"name", b->name}, {"kind", lang::to_string(b->kind)}, {"symbols", sym::symbol_names(variables.back())}});
    }
  j["inputs"] = inputs;
  if (!expand) return j;
  try {
    sym::symbolic_backend backend;
    auto const s = proofs::evaluate_sides(backend, id, [](const proofs::binding& b, std::size_t) {
      return sym::symbolic_input(b.name, b.kind);
    });
    sym::expand_options options;
    options.variables = variables;
    auto side = [&](const sym::symbolic_backend::value& v) { return cli::expansion_json(sym::expansion_of(v, options)); };
    j["lhs"] = side(s.lhs);
    j["rhs"] = side(s.rhs);
    j["given"] = s.given_lhs ? json::array({side(*s.given_lhs), side(*s.given_rhs)}) : json(nullptr);
  } catch (const error& e) {
    j["error"] = e.what();
  }
  return j;
}

int list_command(const list_settings& s, std::ostream& out, std::ostream& err) {
  proofs::loaded_suites const loaded = proofs::load_suites(proofs::suite_files(s.files, proofs_dirs()));
  for (const auto& e : loaded.errors) err << proofs::render(e);

  std::vector<const proofs::identity*> const all = proofs::identities_of(loaded.suites);
  std::vector<std::string> names;
  for (const auto* id : all) names.push_back(proofs::qualified_name(*id));
  std::vector<std::size_t> const chosen = proofs::select(names, s.filters);
  if (s.format == "json") {
    // One document, as `run --format json` writes (docs/reports.md), an identity per line.
    json doc{{"format", "mathc-verify list"}, {"version", 1}, {"identities", json::array()}};
    for (std::size_t k : chosen) doc["identities"].push_back(identity_json(*all[k], s.expand));
    cli::write_json_document(out, doc, "identities");
    return loaded.errors.empty() ? exit_ok : exit_bad_input;
  }
  std::size_t width = 0;
  for (std::size_t k : chosen) width = std::max(width, names[k].size());
  for (std::size_t k : chosen) {
    std::string const expected = proofs::to_string(all[k]->expected);
    out << names[k] << std::string(width - names[k].size(), ' ') << "  " << expected
        << std::string(5 - expected.size(), ' ') << "  " << all[k]->statement() << "\n";
  }
  return loaded.errors.empty() ? exit_ok : exit_bad_input;
}

}  // namespace

action add_list_command(CLI::App& app) {
  auto s = std::make_shared<list_settings>();
  auto* cmd = app.add_subcommand("list", "List the suites' identities: suite.name, expected verdict, statement");
  cmd->add_option("suites", s->files, "Suite files (.mcv); every proofs/suites/*.mcv when none is named")
      ->check(CLI::ExistingFile);
  cmd->add_option("--filter", s->filters, "Only the identities whose suite.name matches GLOB (repeatable)")
      ->type_name("GLOB")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--format", s->format, "text, or json: one document, {\"identities\": [...]}, an identity per line with its inputs and mode")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  cmd->add_flag("--expand", s->expand,
                "With --format json: each side and the condition expanded, as `expand --format json` prints them");
  add_limit_options(*cmd, s->bounds, "the listing (with --expand, the expansions)");
  cmd->footer("Exit status: 0, or 2 when a suite file does not parse (its diagnostic is printed) or a limit is met.");
  return [s] {
    return run_bounded("list", s->bounds.limits(), [&](std::ostream& out, std::ostream& err) { return list_command(*s, out, err); });
  };
}

}  // namespace mathc::cli
