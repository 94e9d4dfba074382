// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_expand.cpp: `mathc-verify expand 'EXPR' --vars 'U V : quat'`: each component of an expression over
// symbolic inputs, expanded, as text, LaTeX, JSON or C (symbolic/print.hpp). Also the worker that bounds
// `expand` and `matrix` (run_bounded).
#include "cli/algebra.hpp"

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cli/input_options.hpp"
#include "cli/option_checks.hpp"

#include "core/lang/diagnostic.hpp"
#include "symbolic/print.hpp"

#include <CLI/CLI.hpp>

#include <cctype>

#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace mathc::cli {

int run_bounded(const std::string& command, const proofs::limits& bounds,
                const std::function<int(std::ostream& out, std::ostream& err)>& body) {
  std::string text;
  try {
    text = proofs::run_limited(
        [&] {
          std::ostringstream out;
          int const status = body(out, std::cerr);
          std::cerr << std::flush;
          return std::to_string(status) + " " + out.str();
        },
        bounds);
  } catch (const error& e) {
    std::cerr << "mathc-verify " << command << ": error: " << e.what() << "\n";
    return exit_bad_input;
  }
  std::size_t const space = text.find(' ');
  std::cout << text.substr(space + 1) << std::flush;
  return std::stoi(text.substr(0, space));
}

namespace {

struct expand_settings {
  std::string expression;
  std::string vars;
  std::string mode = "default";
  std::string format = "text";
  std::string collect;
  std::string name;  ///< --name: a C function or a named LaTeX matrix
  bool factor = false;
  limit_settings bounds;
};

int expand_command(const expand_settings& s, std::ostream& out, std::ostream& err) {
  auto const evaluated = evaluate_symbolically("expand", s.expression, s.vars, s.mode, err);
  if (!evaluated) return exit_bad_input;
  sym::expand_options options;
  options.variables = evaluated->variables;
  if (!s.collect.empty()) options.collect = s.collect;
  options.factor = s.factor;
  std::optional<sym::expansion> expanded;
  try {
    expanded = sym::expansion_of(evaluated->value, options);
  } catch (const error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& failure) {
    // Expanding can meet what evaluating did not, `0^(W1 - 1)` splitting into 0^W1 * 0^-1: placed at the whole
    // expression, worded as ours.
    err << lang::render(lang::source_file{"<expand>", s.expression}, {0, s.expression.size()}, foreign_message(failure));
    return exit_bad_input;
  }
  sym::expansion const& e = *expanded;
  bool identifier = !s.name.empty() && (std::isalpha(static_cast<unsigned char>(s.name[0])) || s.name[0] == '_');
  for (char c : s.name) identifier = identifier && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (s.format == "c" && !s.name.empty() && !identifier) {
    err << "mathc-verify expand: error: --name '" << s.name
        << "' is not a C name (letters, digits and '_', not starting with a digit)\n";
    return exit_bad_input;
  }
  if (!s.name.empty() && s.format != "c" && s.format != "latex") {
    err << "mathc-verify expand: error: --name is for --format c (a function) or latex (a named matrix), not "
        << s.format << "\n";
    return exit_bad_input;
  }
  if (s.format == "latex") out << (s.name.empty() ? sym::to_latex(e) : sym::to_latex_matrix(e, s.name));
  else if (s.format == "json") out << expansion_json(e).dump() << "\n";
  else if (s.format == "c") out << (s.name.empty() ? sym::to_c(e) : sym::to_c_function(e, s.name));
  else out << sym::to_text(e);
  return exit_ok;
}

}  // namespace

action add_expand_command(CLI::App& app) {
  auto s = std::make_shared<expand_settings>();
  auto* cmd = app.add_subcommand("expand", "Print each component of an expression over symbolic inputs, expanded");
  cmd->add_option("expression,--expression", s->expression, "A Math-c expression, 'U*V'")->required();
  add_input_options(*cmd, s->vars, s->mode);
  cmd->add_option("--format", s->format, "text, latex (an align environment), json or c (C statements)")
      ->check(CLI::IsMember({"text", "latex", "json", "c"}))
      ->capture_default_str();
  auto* collect = cmd->add_option("--collect", s->collect, "Group the terms by the components of this input")
                      ->type_name("NAME");
  cmd->add_flag("--factor", s->factor, "Factor each component (and the common denominator)")->excludes(collect);
  cmd->add_option("--name", s->name,
                  "With --format c, a whole C function of this name; with latex, the value as one named matrix")
      ->type_name("NAME");
  add_limit_options(*cmd, s->bounds, "the expansion");
  cmd->footer(
      "An input U : quat is [U0 U1 U2 U3], A : cquat is [Ar0+i*Ai0 ...], z : complex is zr+i*zi, k : real is k.\n"
      "Terms are in a fixed order (by degree, then by the inputs' components in declaration order), so two runs\n"
      "print the same lines. A rational result is shown over a common denominator d; a complex one as its real\n"
      "(re) and imaginary (im) parts.\n"
      "Example: mathc-verify expand 'U*V' --vars 'U V : quat'\n"
      "         mathc-verify expand 'qinv(U)' --vars 'U : quat' --format latex\n"
      "         mathc-verify expand 'U*V' --vars 'U V : quat' --format c --name cb_product");
  return [s] {
    return run_bounded("expand", s->bounds.limits(), [&](std::ostream& out, std::ostream& err) { return expand_command(*s, out, err); });
  };
}

}  // namespace mathc::cli
