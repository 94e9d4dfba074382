// SPDX-License-Identifier: GPL-2.0-or-later
// tests/core/lang/builtins_test.cpp: every built-in of the table (core/lang/builtins.inc) is found by its Math-c
// name and reaches its member in both backends: each overload is called, by name, with a small argument of the
// shapes it takes (real, and complex where the built-in allows it), and the numeric result is held to the
// symbolic one's value. The table is read, not copied, so a built-in added to the list is tested here at once.
#include "core/lang/builtins.hpp"

#include "core/approx.hpp"
#include "core/lang/evaluate.hpp"
#include "core/lang/parser.hpp"
#include "core/numeric_backend.hpp"
#include "core/print.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace mathc::lang;
using mathc::num::numeric_backend;
using mathc::sym::symbolic_backend;

namespace {

/// `arity` arguments, in Math-c, of shapes that mapping `m` takes and no overload before it in the table does
/// (det's square matrix is not a quaternion, unitV's quaternion not a scalar); complex ones when `complex`.
std::vector<std::string> arguments_for(mapping m, int arity, bool complex) {
  auto repeat = [&](const std::vector<std::string>& choices) {
    return std::vector<std::string>(choices.begin(), choices.begin() + arity);
  };
  switch (m) {
    case mapping::each: return {complex ? "[0.25+0.5i 2]" : "[0.25 2]"};
    case mapping::scalars: return repeat(complex ? std::vector<std::string>{"0.5+2i", "4", "5"}
                                                 : std::vector<std::string>{"3", "4", "5"});  // a triangle's sides
    case mapping::quaternion: return {complex ? "[1+1i 2 3-0.5i 4]" : "[1 2 3 4]"};
    case mapping::square_to_scalar:
    case mapping::square_to_square: return {complex ? "[2 1i; 1 3]" : "[2 1; 1 3]"};
    case mapping::elements_to_scalar: return {complex ? "[1 2i 3]" : "[1 2 3]"};
    case mapping::vectors_to_scalar: return repeat({complex ? "[1 2i 3]" : "[1 2 3]", "[4 5 6]"});
    case mapping::statement: break;
  }
  return {};
}

std::string call_of(const builtin_info& f, const std::vector<std::string>& args) {
  std::string text = std::string(f.name) + "(";
  for (std::size_t k = 0; k < args.size(); ++k) text += (k ? ", " : "") + args[k];
  return text + ")";
}

}  // namespace

TEST_CASE("every built-in is found by its name", "[lang][builtins]") {
  for (const builtin_info& f : all_builtins()) {
    CAPTURE(f.name);
    auto const found = find_builtin(f.name);
    REQUIRE(found);
    CHECK(found->id == f.id);
    CHECK(&info_of(f.id) == &f);
  }
}

TEST_CASE("every built-in dispatches in both backends, to the same value", "[lang][builtins][symbolic]") {
  for (const builtin_info& f : all_builtins()) {
    for (const overload& o : f.overloads) {
      if (o.mapping == mapping::statement) continue;  // QuaternionMode(a): the evaluator's, no backend member
      for (bool const complex : {false, true}) {
        if (complex && f.real_arguments) continue;
        std::string const text = call_of(f, arguments_for(o.mapping, f.arity, complex));
        CAPTURE(text);
        source_file const file{"<test>", text};
        expr_ptr const e = parse_expression(file);

        numeric_backend nb;
        scope<numeric_backend::value> nscope;
        numeric_backend::value const nv = evaluator<numeric_backend>(nb, nscope).evaluate(*e);
        symbolic_backend sb;
        scope<symbolic_backend::value> sscope;
        symbolic_backend::value const sv = evaluator<symbolic_backend>(sb, sscope).evaluate(*e);

        REQUIRE(nv.rows == sv.rows);
        REQUIRE(nv.cols == sv.cols);
        CHECK(nv.complex == sv.complex);
        Eigen::MatrixXcd const numeric = nb.lane(nv, 0), exact = mathc::sym::to_numeric(sv);
        INFO("numeric " << mathc::num::format_assignment("ans", numeric) << "symbolic "
                        << mathc::num::format_assignment("ans", exact));
        CHECK(mathc::num::is_approx(numeric, exact, 1e-12, 1e-14));
      }
    }
  }
}
