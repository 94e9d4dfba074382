// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_matrix.cpp: `mathc-verify matrix 'EXPR' --wrt V --vars 'U V : quat'`: the matrix M with EXPR = M·V of
// an expression linear in V (symbolic/matrix.hpp).
#include "cli/algebra.hpp"

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cli/input_options.hpp"
#include "cli/option_checks.hpp"

#include "symbolic/matrix.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>

namespace mathc::cli {

namespace {

struct matrix_settings {
  std::string expression;
  std::string wrt;
  std::string vars;
  std::string mode = "default";
  std::string format = "text";
  limit_settings bounds;
};

int matrix_command(const matrix_settings& s, std::ostream& out, std::ostream& err) {
  auto const evaluated = evaluate_symbolically("matrix", s.expression, s.vars, s.mode, err);
  if (!evaluated) return exit_bad_input;
  const auto& vars = evaluated->variables;
  auto const wrt = std::find_if(vars.begin(), vars.end(), [&](const sym::variable& v) { return v.name == s.wrt; });
  if (wrt == vars.end()) {
    err << "mathc-verify matrix: error: --wrt " << s.wrt << ": no input named " << s.wrt
        << " (declare it with --vars)\n";
    return exit_bad_input;
  }
  sym::linear_map const m = sym::matrix_of(evaluated->value, *wrt, s.expression);
  if (s.format == "latex") out << sym::to_latex(m, vars);
  else if (s.format == "json") out << matrix_json(m, vars).dump() << "\n";
  else out << sym::to_text(m, vars);
  return exit_ok;
}

}  // namespace

action add_matrix_command(CLI::App& app) {
  auto s = std::make_shared<matrix_settings>();
  auto* cmd = app.add_subcommand("matrix", "Print the matrix M with EXPR = M·V of an expression linear in V");
  cmd->add_option("expression", s->expression, "A Math-c expression linear in the input --wrt, 'U*V'")->required();
  cmd->add_option("--wrt", s->wrt, "The input V the expression is linear in")->type_name("NAME")->required();
  add_input_options(*cmd, s->vars, s->mode);
  cmd->add_option("--format", s->format, "text (a table), latex (a bmatrix) or json")
      ->check(CLI::IsMember({"text", "latex", "json"}))
      ->capture_default_str();
  add_limit_options(*cmd, s->bounds, "the computation");
  cmd->footer(
      "A row per component of the result, a column per component of V: M(r,c) is the derivative of component r\n"
      "by component c. For a complex result or V the real and imaginary parts are stacked (re[0..3], im[0..3];\n"
      "Vr0..Vr3, Vi0..Vi3), so a complex quaternion map is 8x8. An expression that is not linear in V is an\n"
      "error (exit status 2) that says which component and why.\n"
      "Example: mathc-verify matrix 'U*V' --wrt V --vars 'U V : quat'   (left multiplication by U)\n"
      "         mathc-verify matrix 'x0*V' --wrt V --vars 'V : quat'    (diag(1, -1, -1, 1))");
  return [s] {
    return run_bounded("matrix", s->bounds.limits(), [&](std::ostream& out, std::ostream& err) { return matrix_command(*s, out, err); });
  };
}

}  // namespace mathc::cli
