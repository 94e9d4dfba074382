// SPDX-License-Identifier: GPL-2.0-or-later
// tests/symbolic/function_test.cpp: user functions and rebindings evaluated by the symbolic backend: the one
// evaluator runs them over GiNaC expressions as it runs them over numeric batches (tests/core/lang/function_test.cpp).
#include "core/lang/definitions.hpp"
#include "core/lang/evaluate.hpp"
#include "core/lang/parser.hpp"
#include "symbolic/cb.hpp"
#include "symbolic/hamilton.hpp"
#include "symbolic/quat.hpp"
#include "symbolic/symbolic_backend.hpp"
#include "tests/support/symbolic_matchers.hpp"

#include <catch2/catch.hpp>

#include <memory>
#include <string>

namespace sym = mathc::sym;
using namespace mathc::lang;
using mathc::sym::symbolic_backend;
using mathc::sym::symbolic_input;
using mathc::test::is_identically;
using svalue = symbolic_backend::value;

namespace {

/// Runs `program` (definitions, then statements) over the symbolic quats U and V and returns the value of `ans`.
sym::quat run(const std::string& program, std::shared_ptr<const definitions> variant = nullptr) {
  symbolic_backend backend;
  scope<svalue> env;
  env.functions = std::move(variant);
  env.variables["U"] = symbolic_input("U", input_kind::quat);
  env.variables["V"] = symbolic_input("V", input_kind::quat);
  evaluator<symbolic_backend> eval(backend, env);
  source_file const file{"<test>", program};
  for (const auto& s : parse_program(file).statements) eval.execute(s);
  const svalue& v = env.variables.at("ans");
  REQUIRE(v.size() == 4);
  return {v.elements[0].re, v.elements[1].re, v.elements[2].re, v.elements[3].re};
}

}  // namespace

TEST_CASE("a user function evaluates symbolically: the CB product written out", "[symbolic][function]") {
  auto const u = sym::quat_symbols("U"), v = sym::quat_symbols("V");
  sym::quat const got = run(
      "function W = cbv(U, V)\n  W = [V(0) -V(1) -V(2) V(3)] ^ [U(0) U(1) U(2) -U(3)];\nend\n"
      "function [P, Q] = pair(U, V)\n  P = cbv(U, V);\n  Q = 0;\nend\n"
      "[a, b] = pair(U, V);\nans = a;");
  CHECK_THAT(got, is_identically(sym::cb(u, v)));
}

TEST_CASE("a rebinding evaluates symbolically, and inside it the operator is the standard one", "[symbolic][variant]") {
  auto const u = sym::quat_symbols("U"), v = sym::quat_symbols("V");
  auto const file = std::make_shared<const source_file>(
      source_file{"v.variant", "variant swap\nrebind U ^ V = V ^ U\nrebind U * V = U ^ V\n"});
  auto const variant = std::make_shared<const definitions>(parse_definitions(file, definitions_kind::variant));
  // U*V is rebound to U ^ V, whose ^ is rebound to V ^ U, inside which ^ is the standard product.
  CHECK_THAT(run("ans = U * V;", variant), is_identically(sym::hamilton(v, u)));
  CHECK_THAT(run("ans = U ^ V;", variant), is_identically(sym::hamilton(v, u)));
  CHECK_THAT(run("ans = U * V;"), is_identically(sym::cb(u, v)));
}
