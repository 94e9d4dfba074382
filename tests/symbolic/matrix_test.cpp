// SPDX-License-Identifier: GPL-2.0-or-later
// tests/symbolic/matrix_test.cpp: the matrices of linear maps (symbolic/matrix.hpp) against their written-out
// forms: left multiplication by U for * and ^, the sign flips x0*V and U*x0, a complex quaternion's 8x8 block
// form; and the refusal of what is not linear.
#include "symbolic/matrix.hpp"

#include "core/lang/evaluate.hpp"
#include "core/lang/parser.hpp"
#include "symbolic/quat.hpp"
#include "symbolic/residual.hpp"
#include "tests/support/error_matchers.hpp"
#include "tests/support/symbolic_evaluate.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace sym = mathc::sym;
namespace lang = mathc::lang;
using GiNaC::ex;
using lang::input_kind;
using mathc::error_kind;
using mathc::test::is_error;

namespace {

std::vector<sym::variable> const quats{{"U", input_kind::quat}, {"V", input_kind::quat}};
std::vector<sym::variable> const cquats{{"A", input_kind::cquat}, {"B", input_kind::cquat}};

sym::linear_map matrix(const std::string& text, const std::vector<sym::variable>& variables, std::size_t wrt,
                       mathc::quat_mode mode = mathc::quat_mode::standard) {
  return sym::matrix_of(mathc::test::evaluate_symbolic(text, variables, mode), variables[wrt], text);
}

using grid = std::vector<std::vector<ex>>;

/// Every entry of `m` equals the one of `expected`, normal()ised.
void check_matrix(const sym::linear_map& m, const grid& expected) {
  REQUIRE(m.entries.size() == expected.size());
  for (std::size_t r = 0; r < expected.size(); ++r) {
    REQUIRE(m.entries[r].size() == expected[r].size());
    for (std::size_t c = 0; c < expected[r].size(); ++c) {
      INFO("M(" << r << "," << c << ") = " << m.entries[r][c] << ", expected " << expected[r][c]);
      CHECK(sym::is_zero(sym::residual(m.entries[r][c], expected[r][c])));
    }
  }
}

ex s(const std::string& name) { return sym::symbol(name); }

}  // namespace

TEST_CASE("matrix of U*V by V: left multiplication by U in the CB product", "[symbolic][matrix][cb]") {
  ex const u0 = s("U0"), u1 = s("U1"), u2 = s("U2"), u3 = s("U3");
  // From (U*V)(0) = u0 v0 + u1 v1 + u2 v2 + u3 v3, ... (docs/algebra.md).
  grid const expected{{u0, u1, u2, u3}, {u1, -u0, u3, -u2}, {u2, -u3, -u0, u1}, {-u3, -u2, u1, u0}};
  sym::linear_map const m = matrix("U*V", quats, 1);
  check_matrix(m, expected);
  CHECK(m.column_labels == std::vector<std::string>{"V0", "V1", "V2", "V3"});
  CHECK(m.row_labels == std::vector<std::string>{"[0]", "[1]", "[2]", "[3]"});
  CHECK(sym::to_text(m, quats) ==
        "      V0   V1   V2   V3\n"
        "[0]   U0   U1   U2   U3\n"
        "[1]   U1  -U0   U3  -U2\n"
        "[2]   U2  -U3  -U0   U1\n"
        "[3]  -U3  -U2   U1   U0\n");
}

TEST_CASE("matrix of U^V by V: left multiplication by U in the Hamilton product", "[symbolic][matrix][hamilton]") {
  ex const u0 = s("U0"), u1 = s("U1"), u2 = s("U2"), u3 = s("U3");
  grid const expected{{u0, -u1, -u2, -u3}, {u1, u0, -u3, u2}, {u2, u3, u0, -u1}, {u3, -u2, u1, u0}};
  check_matrix(matrix("U^V", quats, 1), expected);
  SECTION("and by U, right multiplication by V") {
    ex const v0 = s("V0"), v1 = s("V1"), v2 = s("V2"), v3 = s("V3");
    grid const right{{v0, -v1, -v2, -v3}, {v1, v0, v3, -v2}, {v2, -v3, v0, v1}, {v3, v2, -v1, v0}};
    check_matrix(matrix("U^V", quats, 0), right);
  }
}

TEST_CASE("matrix of x0*V is diag(1,-1,-1,1), of U*x0 diag(1,1,1,-1)", "[symbolic][matrix][cb]") {
  check_matrix(matrix("x0*V", quats, 1), {{1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, -1, 0}, {0, 0, 0, 1}});
  check_matrix(matrix("U*x0", quats, 0), {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, -1}});
}

TEST_CASE("matrix of A^B by B for complex quaternions: 8x8, [L(Ar) -L(Ai); L(Ai) L(Ar)]", "[symbolic][matrix][cquat]") {
  // L(X) is the Hamilton left-multiplication matrix of X; default mode multiplies as complex numbers do.
  auto left = [](const std::string& x) {
    ex const a = s(x + "0"), b = s(x + "1"), c = s(x + "2"), d = s(x + "3");
    return grid{{a, -b, -c, -d}, {b, a, -d, c}, {c, d, a, -b}, {d, -c, b, a}};
  };
  auto block = [](const grid& tl, const grid& tr, const grid& bl, const grid& br) {
    grid out(8, std::vector<ex>(8));
    for (std::size_t r = 0; r < 4; ++r)
      for (std::size_t c = 0; c < 4; ++c) {
        out[r][c] = tl[r][c];
        out[r][c + 4] = tr[r][c];
        out[r + 4][c] = bl[r][c];
        out[r + 4][c + 4] = br[r][c];
      }
    return out;
  };
  grid const lr = left("Ar"), li = left("Ai");
  grid minus_li = li;
  for (auto& row : minus_li)
    for (auto& x : row) x = -x;
  grid const zero(4, std::vector<ex>(4, 0));
  sym::linear_map const m = matrix("A^B", cquats, 1);
  check_matrix(m, block(lr, minus_li, li, lr));
  CHECK(m.column_labels.front() == "Br0");
  CHECK(m.column_labels.back() == "Bi3");
  CHECK(m.row_labels[4] == "im[0]");
  SECTION("in dual mode the imaginary part does not feed back into the real part") {
    check_matrix(matrix("A^B", cquats, 1, mathc::quat_mode::dual), block(lr, zero, li, lr));
  }
}

TEST_CASE("matrix refuses an expression that is not linear in V", "[symbolic][matrix][errors]") {
  CHECK_THROWS_MATCHES(matrix("U*V*V", quats, 1), mathc::error, is_error(error_kind::other));
  CHECK_THROWS_WITH(matrix("U(0)*V(0)*V(1) + V", quats, 1),
                    "U(0)*V(0)*V(1) + V is not linear in V: the derivative of [0] by V0 and V1 is U0, not 0");
  CHECK_THROWS_WITH(matrix("U*V + x0", quats, 1), "U*V + x0 is not linear in V: [0] is 1 where V = 0, not 0");
  CHECK_THROWS_WITH(matrix("V/sumsq(V)", quats, 1), Catch::Contains("is not linear in V"));
}

TEST_CASE("matrix refuses every component that is not a polynomial of degree 1 in V", "[symbolic][matrix][errors]") {
  // abs(V) is sqrt(V0^2): its derivative V0/sqrt(V0^2) is constant where V0 != 0, and its second derivative does
  // not normal() to 0 either way. Refused for what it is, by structure, not for what a derivative looks like.
  CHECK_THROWS_WITH(matrix("abs(V)", quats, 1),
                    "abs(V) is not linear in V: [0] is not a polynomial in V's components: it has sqrt(V0^2)");
  std::vector<sym::variable> const with_k{{"k", input_kind::real}, {"V", input_kind::quat}};
  for (const char* text : {"abs(V)", "sqrt(V(0)^2)*V", "abs(V(0))*V", "V*abs(V(0))/V(0)", "unitV(V)", "unitV(V(0))*V",
                           "V/sumsq(V)", "V/sqrt(sumsq(V))", "cos(V(0))*V", "sin(V(1))", "V*2^V(0)", "V(0)^V(1)*V",
                           "0^V(1)*V", "0^(V(1)-1)*V", "V/0^V(1)", "V*V(0)^-k", "V*(V(0)^2)^(1/2)", "V*V", "V + x0"}) {
    INFO(text);
    CHECK_THROWS_MATCHES(matrix(text, with_k, 1), mathc::error, is_error(error_kind::other));
  }
  CHECK_THROWS_WITH(matrix("V*2^V(0)", quats, 1),
                    Catch::Contains("[0] is not a polynomial in V's components: it has 2^(V0)"));
  CHECK_THROWS_WITH(matrix("0^(V(1)-1)*V", quats, 1), Catch::Contains("[0] is not a polynomial in V's components"));
  CHECK_THROWS_WITH(matrix("V/sumsq(V)", quats, 1), "V/sumsq(V) is not linear in V: [0] has no value where V = 0");
  SECTION("what is not linear in k but linear in V is accepted: coefficients may be anything free of V") {
    check_matrix(matrix("abs(k)*V", with_k, 1), {{GiNaC::sqrt(pow(s("k"), 2)), 0, 0, 0},
                                                 {0, GiNaC::sqrt(pow(s("k"), 2)), 0, 0},
                                                 {0, 0, GiNaC::sqrt(pow(s("k"), 2)), 0},
                                                 {0, 0, 0, GiNaC::sqrt(pow(s("k"), 2))}});
    check_matrix(matrix("V*(V(0)+1)^2 - V*(V(0)^2 + 2*V(0) + 1) + k*V/(k^2+1)", with_k, 1),
                 {{s("k") / (pow(s("k"), 2) + 1), 0, 0, 0},
                  {0, s("k") / (pow(s("k"), 2) + 1), 0, 0},
                  {0, 0, s("k") / (pow(s("k"), 2) + 1), 0},
                  {0, 0, 0, s("k") / (pow(s("k"), 2) + 1)}});
  }
}

TEST_CASE("matrix: GiNaC's exceptions become our words, never its function names", "[symbolic][matrix][errors]") {
  // Expanding 0^(U1-1) divides by zero inside GiNaC (0^U1 * 0^-1): linear in V, but it has no value.
  CHECK_THROWS_MATCHES(matrix("V*0^(U(1)-1)", quats, 1), mathc::error, is_error(error_kind::domain));
  CHECK_THROWS_WITH(matrix("V*0^(U(1)-1)", quats, 1), "division by zero in component [0]");
  CHECK(sym::symbolic_failure(std::overflow_error("power::eval(): division by zero")) == "division by zero");
  CHECK(sym::symbolic_failure(std::domain_error("power::eval(): pow(0,0) is undefined")) == "0^0 is undefined");
  CHECK(sym::symbolic_failure(GiNaC::pole_error("tan_eval(): simple pole", 1)) == "division by zero");
  CHECK(sym::symbolic_failure(std::runtime_error("matrix::inverse(): singular matrix")) ==
        "the symbolic computation failed: singular matrix");
}

TEST_CASE("matrix as LaTeX and JSON", "[symbolic][matrix][latex][json]") {
  sym::linear_map const m = matrix("x0*V", quats, 1);
  CHECK(sym::to_latex(m, quats) ==
        "\\begin{bmatrix}\n  1 & 0 & 0 & 0 \\\\\n  0 & -1 & 0 & 0 \\\\\n  0 & 0 & -1 & 0 \\\\\n  0 & 0 & 0 & 1\n"
        "\\end{bmatrix}\n");
  sym::linear_map const uv = matrix("U*V", quats, 1);
  std::vector<std::string> row;
  for (const auto& x : uv.entries[1]) row.push_back(sym::print(x, sym::print_style::text, quats));
  CHECK(row == std::vector<std::string>{"U1", "-U0", "U3", "-U2"});
  CHECK(uv.column_labels == std::vector<std::string>{"V0", "V1", "V2", "V3"});
  CHECK(uv.row_labels.size() == 4);
}
