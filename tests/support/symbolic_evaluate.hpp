// SPDX-License-Identifier: GPL-2.0-or-later
// tests/support/symbolic_evaluate.hpp: a Math-c expression evaluated over the symbols of declared inputs, the
// starting point of the expansion and matrix tests.
#pragma once

#include "core/lang/evaluate.hpp"
#include "core/lang/parser.hpp"
#include "symbolic/print.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <string>
#include <vector>

namespace mathc::test {

/// `text` evaluated over the symbols of `variables` (docs/suites.md, "Symbols"), in `mode`.
inline sym::symbolic_backend::value evaluate_symbolic(const std::string& text,
                                                       const std::vector<sym::variable>& variables,
                                                       quat_mode mode = quat_mode::standard) {
  lang::source_file const file{"<test>", text};
  lang::expr_ptr const e = lang::parse_expression(file);
  sym::symbolic_backend backend;
  lang::scope<sym::symbolic_backend::value> env;
  env.mode = mode;
  for (const auto& v : variables) env.variables[v.name] = sym::symbolic_input(v.name, v.kind);
  lang::evaluator<sym::symbolic_backend> ev(backend, env);
  return ev.evaluate(*e);
}

}  // namespace mathc::test
