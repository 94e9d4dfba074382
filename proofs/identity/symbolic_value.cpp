// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/identity/symbolic_value.hpp"

#include "core/lang/diagnostic.hpp"
#include "core/lang/evaluate.hpp"
#include "core/lang/parser.hpp"
#include "proofs/identity/suite.hpp"

#include <ostream>

namespace mathc::proofs {

std::optional<symbolic_result> evaluate_symbolically(const lang::source_file& file, const std::string& vars,
                                                     quat_mode mode, const std::string& who, std::ostream& err) {
  lang::expr_ptr expr;
  try {
    expr = lang::parse_expression(file);
  } catch (const error& e) {
    if (!e.span()) throw;
    err << lang::render(file, e);
    return std::nullopt;
  }

  bindings declared;
  try {
    declared = parse_declarations(vars);
  } catch (const error& e) {
    if (e.kind() != error_kind::syntax) throw;
    err << who << "--vars '" << vars << "': " << e.what() << "\n";
    return std::nullopt;
  }

  symbolic_result out;
  sym::symbolic_backend backend;
  lang::scope<sym::symbolic_backend::value> env;
  env.mode = mode;
  lang::evaluator<sym::symbolic_backend> ev(backend, env);
  for (const auto& b : declared) {
    if (b->from == binding::source::input) {
      env.variables[b->name] = sym::symbolic_input(b->name, b->kind);
      out.variables.push_back({b->name, b->kind});
      continue;
    }
    try {
      env.variables[b->name] = ev.evaluate(*b->value);
    } catch (const error& e) {
      err << who << "--vars: " << b->name << ": " << e.what() << "\n";
      return std::nullopt;
    }
  }
  try {
    out.value = ev.evaluate(*expr);
  } catch (const error& e) {
    if (e.span()) err << lang::render(file, *e.span(), with_vars_hint(e.what(), vars));
    else err << who << e.what() << "\n";
    return std::nullopt;
  }
  return out;
}

}  // namespace mathc::proofs
