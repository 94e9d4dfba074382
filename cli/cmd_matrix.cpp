// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_matrix.cpp: `mathc-verify matrix 'EXPR' --wrt V --vars 'U V : quat'`: the matrix M with EXPR = M·V of
// an expression linear in V (symbolic/matrix.hpp).
#include "cli/algebra.hpp"

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cli/input_options.hpp"
#include "cli/option_checks.hpp"

#include "core/lang/diagnostic.hpp"
#include "core/lang/parser.hpp"

#include "symbolic/matrix.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <functional>
#include <iostream>
#include <memory>
#include <new>
#include <optional>
#include <sstream>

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

/// `message` placed at the whole expression, as evaluate_symbolically() places its errors: `<matrix>:1:1: error:
/// MESSAGE`, the expression and a caret under it.
void render_at_expression(const std::string& text, const std::string& message, std::ostream& err) {
  lang::source_file const file{"<matrix>", text};
  try {
    lang::expr_ptr const e = lang::parse_expression(file);
    err << lang::render(file, e->span, message);
  } catch (const error&) {  // it parsed once; in case it does not again
    err << "mathc-verify matrix: error: " << message << "\n";
  }
}

/// True when evaluating `vars` alone, before any expression, makes GiNaC throw: then that is where it failed.
bool declarations_fail(const std::string& vars, const std::string& mode) {
  std::ostringstream discarded;
  try {
    evaluate_symbolically("matrix", "0", vars, mode, discarded);
  } catch (const error&) {
    return false;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception&) {
    return true;
  }
  return false;
}

int matrix_command(const matrix_settings& s, std::ostream& out, std::ostream& err) {
  std::optional<symbolic_result> evaluated;
  try {
    evaluated = evaluate_symbolically("matrix", s.expression, s.vars, s.mode, err);
  } catch (const error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    // GiNaC's own exception (`power::eval(): division by zero`), which the evaluator does not place: it is
    // worded as ours, and placed at --vars or at the whole expression.
    if (declarations_fail(s.vars, s.mode))
      err << "mathc-verify matrix: error: --vars: " << sym::symbolic_failure(e) << "\n";
    else
      render_at_expression(s.expression, sym::symbolic_failure(e), err);
    return exit_bad_input;
  }
  if (!evaluated) return exit_bad_input;
  const auto& vars = evaluated->variables;
  auto const wrt = std::find_if(vars.begin(), vars.end(), [&](const sym::variable& v) { return v.name == s.wrt; });
  if (wrt == vars.end()) {
    err << "mathc-verify matrix: error: --wrt " << s.wrt << ": no input named " << s.wrt
        << " (declare it with --vars)\n";
    return exit_bad_input;
  }
  std::optional<sym::linear_map> m;
  try {
    m = sym::matrix_of(evaluated->value, *wrt, s.expression);
  } catch (const error& e) {
    if (e.kind() != error_kind::domain) throw;  // not linear: the command's error
    render_at_expression(s.expression, e.what(), err);  // a component with no value
    return exit_bad_input;
  }
  if (s.format == "latex") out << sym::to_latex(*m, vars);
  else if (s.format == "json") out << matrix_json(*m, vars).dump() << "\n";
  else out << sym::to_text(*m, vars);
  return exit_ok;
}

}  // namespace

action add_matrix_command(CLI::App& app) {
  auto s = std::make_shared<matrix_settings>();
  auto* cmd = app.add_subcommand("matrix", "Print the matrix M with EXPR = M·V of an expression linear in V");
  cmd->add_option("expression,--expression", s->expression, "A Math-c expression linear in the input --wrt, 'U*V'")->required();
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
