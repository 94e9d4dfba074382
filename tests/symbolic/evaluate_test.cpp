// SPDX-License-Identifier: GPL-2.0-or-later
// tests/symbolic/evaluate_test.cpp: the Math-c evaluator over the symbolic backend. Hand-derived expansions of
// parsed expressions, exact values, located errors; then the comparative test: random expressions evaluated by
// both backends, the numeric one over a batch of random inputs in one walk, the symbolic one once over symbols,
// and the symbolic result, at each lane's exact inputs, held to the numeric lane.
#include "core/lang/error.hpp"
#include "core/format.hpp"
#include "core/lang/diagnostic.hpp"
#include "core/lang/evaluate.hpp"
#include "core/lang/input.hpp"
#include "core/numeric_backend.hpp"
#include "core/numeric_input.hpp"
#include "core/lang/parser.hpp"
#include "symbolic/format.hpp"
#include "symbolic/quat.hpp"
#include "symbolic/symbolic_backend.hpp"
#include "tests/support/random.hpp"
#include "tests/support/symbolic_matchers.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>

namespace sym = mathc::sym;
namespace num = mathc::num;
using GiNaC::ex;
using mathc::quat_mode;
using mathc::lang::evaluator;
using mathc::lang::input_kind;
using mathc::num::numeric_backend;
using mathc::lang::scope;
using mathc::sym::symbolic_backend;
using mathc::test::is_identically;
using mathc::test::random_source;
using svalue = symbolic_backend::value;
using nvalue = numeric_backend::value;

namespace {

/// The variables every symbolic case sees: quats U V, cquats A B, a real k, a complex z.
scope<svalue> symbolic_scope(quat_mode mode = quat_mode::standard) {
  scope<svalue> env;
  env.mode = mode;
  env.variables["U"] = mathc::sym::symbolic_input("U", input_kind::quat);
  env.variables["V"] = mathc::sym::symbolic_input("V", input_kind::quat);
  env.variables["A"] = mathc::sym::symbolic_input("A", input_kind::cquat);
  env.variables["B"] = mathc::sym::symbolic_input("B", input_kind::cquat);
  env.variables["k"] = mathc::sym::symbolic_input("k", input_kind::real);
  env.variables["z"] = mathc::sym::symbolic_input("z", input_kind::complex);
  return env;
}

svalue evaluate(const std::string& text, scope<svalue>& env) {
  symbolic_backend backend;
  evaluator<symbolic_backend> e(backend, env);
  mathc::lang::source_file const file{"<test>", text};
  return e.evaluate(*mathc::lang::parse_expression(file));
}

svalue evaluate(const std::string& text, quat_mode mode = quat_mode::standard) {
  scope<svalue> env = symbolic_scope(mode);
  return evaluate(text, env);
}

sym::quat real_quat(const svalue& v) {
  REQUIRE(v.size() == 4);
  for (const auto& e : v.elements) REQUIRE(sym::is_zero(e.im));
  return {v.elements[0].re, v.elements[1].re, v.elements[2].re, v.elements[3].re};
}

sym::cquat complex_quat(const svalue& v) {
  REQUIRE(v.size() == 4);
  return {{v.elements[0].re, v.elements[1].re, v.elements[2].re, v.elements[3].re},
          {v.elements[0].im, v.elements[1].im, v.elements[2].im, v.elements[3].im}};
}

/// True when `x` is exactly the rational `r`, with no normal() needed: the evaluation itself was exact.
bool is_exactly(const ex& x, const GiNaC::numeric& r) {
  return GiNaC::is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x) == r;
}

// ---- docs/algebra.md's written-out products, over any coefficients, to derive expectations independently of sym::

using components = std::array<ex, 4>;

components hamilton_formula(const components& u, const components& v) {
  return {u[0] * v[0] - u[1] * v[1] - u[2] * v[2] - u[3] * v[3], u[0] * v[1] + u[1] * v[0] + u[2] * v[3] - u[3] * v[2],
          u[0] * v[2] - u[1] * v[3] + u[2] * v[0] + u[3] * v[1], u[0] * v[3] + u[1] * v[2] - u[2] * v[1] + u[3] * v[0]};
}

components cb_formula(const components& u, const components& v) {
  return {u[0] * v[0] + u[1] * v[1] + u[2] * v[2] + u[3] * v[3], u[1] * v[0] - u[0] * v[1] + u[3] * v[2] - u[2] * v[3],
          u[2] * v[0] - u[0] * v[2] + u[1] * v[3] - u[3] * v[1], u[0] * v[3] - u[3] * v[0] - u[2] * v[1] + u[1] * v[2]};
}

/// A complex quaternion product written out with an explicit unit: default mode i (GiNaC's I, i*i = -1), dual
/// mode a symbol eps whose square is dropped (i*i = 0); the parts are then read off the expanded polynomial.
template <class Formula>
sym::cquat complex_product(Formula formula, quat_mode mode) {
  GiNaC::symbol const eps("eps");
  ex const unit = mode == quat_mode::standard ? ex(GiNaC::I) : ex(eps);
  sym::cquat const a = sym::cquat_symbols("A"), b = sym::cquat_symbols("B");
  components u, v;
  for (int k = 0; k < 4; ++k) {
    u[k] = a.re[k] + unit * a.im[k];
    v[k] = b.re[k] + unit * b.im[k];
  }
  components const c = formula(u, v);
  sym::cquat out;
  for (int k = 0; k < 4; ++k) {
    ex const e = GiNaC::expand(c[k]);
    out.re[k] = mode == quat_mode::standard ? e.real_part() : e.coeff(eps, 0);
    out.im[k] = mode == quat_mode::standard ? e.imag_part() : e.coeff(eps, 1);
  }
  return out;
}

}  // namespace

TEST_CASE("U*V: the CB product of parsed symbolic quats is docs/algebra.md's written-out formula",
          "[symbolic][evaluate][cb]") {
  svalue const w = evaluate("U*V");
  CHECK((w.rows == 1 && w.cols == 4 && !w.complex));
  sym::quat const u = sym::quat_symbols("U"), v = sym::quat_symbols("V");
  sym::quat const expected{u[0] * v[0] + u[1] * v[1] + u[2] * v[2] + u[3] * v[3],
                           u[1] * v[0] - u[0] * v[1] + u[3] * v[2] - u[2] * v[3],
                           u[2] * v[0] - u[0] * v[2] + u[1] * v[3] - u[3] * v[1],
                           u[0] * v[3] - u[3] * v[0] - u[2] * v[1] + u[1] * v[2]};
  CHECK_THAT(real_quat(w), is_identically(expected));

  SECTION("U^V is the Hamilton product") {
    CHECK_THAT(real_quat(evaluate("U^V")),
               is_identically(sym::quat(hamilton_formula({u[0], u[1], u[2], u[3]}, {v[0], v[1], v[2], v[3]}))));
  }
  SECTION("x0*U flips the signs of elements 1 and 2") {
    CHECK_THAT(real_quat(evaluate("x0*U")), is_identically(sym::quat{u[0], -u[1], -u[2], u[3]}));
    CHECK_THAT(real_quat(evaluate("U*x0")), is_identically(sym::quat{u[0], u[1], u[2], -u[3]}));
  }
  SECTION("a column quat keeps its orientation") {
    scope<svalue> env = symbolic_scope();
    for (std::string const n : {"U0", "U1", "U2", "U3", "V0", "V1", "V2", "V3"})
      env.variables[n] = mathc::sym::symbolic_input(n, input_kind::real);
    svalue const c = evaluate("[U0; U1; U2; U3]*[V0; V1; V2; V3]", env);
    CHECK((c.rows == 4 && c.cols == 1));
    CHECK_THAT(real_quat(c), is_identically(expected));
  }
}

TEST_CASE("qinv(U)^U == x0 and U*cinv(U) == x0, through the evaluator", "[symbolic][evaluate][inverse]") {
  CHECK_THAT(real_quat(evaluate("qinv(U)^U")), is_identically(sym::x0()));
  CHECK_THAT(real_quat(evaluate("U^qinv(U)")), is_identically(sym::x0()));
  CHECK_THAT(real_quat(evaluate("U*(U/sumsq(U))")), is_identically(sym::x0()));

  SECTION("cinv, as the page's formula [a b c -d]/sumsq(U) gives it, is not a CB inverse (reading 5)") {
    sym::quat const u = sym::quat_symbols("U");
    ex const s = u[0] * u[0] + u[1] * u[1] + u[2] * u[2] + u[3] * u[3];
    // (U*cinv(U))(0) = (u0^2 + u1^2 + u2^2 - u3^2) / sumsq(U): x0 only where u3 = 0.
    CHECK_THAT(real_quat(evaluate("U*cinv(U)"))[0], is_identically((s - 2 * u[3] * u[3]) / s));
  }
  CHECK_THAT(real_quat(evaluate("U°/sumsq(U)")), is_identically(real_quat(evaluate("qinv(U)"))));
}

TEST_CASE("det(A) reduces to [2*dot(Ar,Ai) 0 0 0]", "[symbolic][evaluate][det]") {
  svalue const d = evaluate("det(A)");
  CHECK(!d.complex);
  sym::cquat const a = sym::cquat_symbols("A");
  ex const dot2 = 2 * (a.re[0] * a.im[0] + a.re[1] * a.im[1] + a.re[2] * a.im[2] + a.re[3] * a.im[3]);
  CHECK_THAT(real_quat(d), is_identically(sym::quat{dot2, 0, 0, 0}));
}

TEST_CASE("A^B and A*B of cquats in default and dual mode", "[symbolic][evaluate][mode]") {
  SECTION("default mode: i*i = -1") {
    svalue const h = evaluate("A^B");
    CHECK(h.complex);
    CHECK_THAT(complex_quat(h), is_identically(complex_product(hamilton_formula, quat_mode::standard)));
    CHECK_THAT(complex_quat(evaluate("A*B")), is_identically(complex_product(cb_formula, quat_mode::standard)));
  }
  SECTION("dual mode: i*i = 0 in products of 4-vectors") {
    CHECK_THAT(complex_quat(evaluate("A^B", quat_mode::dual)),
               is_identically(complex_product(hamilton_formula, quat_mode::dual)));
    CHECK_THAT(complex_quat(evaluate("A*B", quat_mode::dual)),
               is_identically(complex_product(cb_formula, quat_mode::dual)));
  }
  SECTION("the scope's mode, and a scalar times a cquat is ordinary complex arithmetic in either mode") {
    scope<svalue> env = symbolic_scope(quat_mode::dual);
    sym::cquat const a = sym::cquat_symbols("A");
    sym::cquat const times_i{sym::scale(-1, a.im), a.re};  // i*(Ar + i*Ai) = -Ai + i*Ar
    CHECK_THAT(complex_quat(evaluate("1i*A", env)), is_identically(times_i));
    CHECK_THAT(complex_quat(evaluate("qinv(A)^A", env)), is_identically(sym::make_cquat(sym::x0())));
    CHECK_THAT(complex_quat(evaluate("A^qinv(A)", env)), is_identically(sym::make_cquat(sym::x0())));
  }
  SECTION("cj conjugates i, ° the quaternion units") {
    sym::cquat const a = sym::cquat_symbols("A");
    CHECK_THAT(complex_quat(evaluate("cj(A)")), is_identically(sym::cquat{a.re, sym::scale(-1, a.im)}));
    CHECK_THAT(complex_quat(evaluate("A°")),
               is_identically(sym::cquat{{a.re[0], -a.re[1], -a.re[2], -a.re[3]},
                                         {a.im[0], -a.im[1], -a.im[2], -a.im[3]}}));
  }
}

TEST_CASE("scalars: sumsq, heronf, complex arithmetic, powers", "[symbolic][evaluate][norm]") {
  sym::quat const u = sym::quat_symbols("U");
  svalue const s = evaluate("sumsq(U)");
  CHECK((s.is_scalar() && !s.complex));
  CHECK_THAT(s.elements[0].re, is_identically(u[0] * u[0] + u[1] * u[1] + u[2] * u[2] + u[3] * u[3]));

  svalue const h = evaluate("heronf(3,4,5)");
  CHECK(is_exactly(h.elements[0].re, 6));
  CHECK(is_exactly(h.elements[0].im, 0));

  SECTION("literals are the decimals written, pi is Pi") {
    CHECK(is_exactly(evaluate("0.1*10").elements[0].re, 1));
    CHECK(is_exactly(evaluate("2.5e-3").elements[0].re, GiNaC::numeric(1, 400)));
    CHECK_THAT(evaluate("cos(pi/6)").elements[0].re, is_identically(GiNaC::sqrt(ex(3)) / 2));
  }
  SECTION("complex division and powers are exact") {
    svalue const q = evaluate("(1+2i)/(3-4i)");  // (1+2i)(3+4i)/25 = (-5+10i)/25
    CHECK(q.complex);
    CHECK(is_exactly(q.elements[0].re, GiNaC::numeric(-1, 5)));
    CHECK(is_exactly(q.elements[0].im, GiNaC::numeric(2, 5)));
    svalue const p = evaluate("(1+1i)^(-4)");  // (1+i)^4 = -4
    CHECK(is_exactly(p.elements[0].re, GiNaC::numeric(-1, 4)));
    CHECK(is_exactly(p.elements[0].im, 0));
    svalue const root = evaluate("sqrt(-4+0i)");
    CHECK(is_exactly(root.elements[0].re, 0));
    CHECK(is_exactly(root.elements[0].im, 2));
    svalue const z2 = evaluate("z^2");
    sym::complex const z = sym::complex_symbol("z");
    CHECK_THAT(z2.elements[0], is_identically(sym::complex{z.re * z.re - z.im * z.im, 2 * z.re * z.im}));
    CHECK_THAT(evaluate("abs(z)").elements[0].re, is_identically(GiNaC::sqrt(z.re * z.re + z.im * z.im)));
  }
  SECTION("a symbolic power keeps its exponent") {
    CHECK_THAT(evaluate("k^3/k").elements[0].re, is_identically(GiNaC::pow(sym::symbol("k"), 2)));
  }
}

TEST_CASE("inv and det of square matrices are exact", "[symbolic][evaluate][matrix]") {
  svalue const m = evaluate("inv([1 2; 3 4])");  // [-2 1; 3/2 -1/2], column-major
  REQUIRE((m.rows == 2 && m.cols == 2 && !m.complex));
  CHECK(is_exactly(m(0, 0).re, -2));
  CHECK(is_exactly(m(0, 1).re, 1));
  CHECK(is_exactly(m(1, 0).re, GiNaC::numeric(3, 2)));
  CHECK(is_exactly(m(1, 1).re, GiNaC::numeric(-1, 2)));
  CHECK(is_exactly(evaluate("det([1 2; 3 4])").elements[0].re, -2));

  SECTION("a complex matrix is split into real and imaginary parts") {
    svalue const c = evaluate("inv([1 1i; 0 2])");  // [1 -i/2; 0 1/2]
    REQUIRE(c.complex);
    CHECK((is_exactly(c(0, 0).re, 1) && is_exactly(c(0, 0).im, 0)));
    CHECK((is_exactly(c(0, 1).re, 0) && is_exactly(c(0, 1).im, GiNaC::numeric(-1, 2))));
    CHECK((is_exactly(c(1, 0).re, 0) && is_exactly(c(1, 0).im, 0)));
    CHECK((is_exactly(c(1, 1).re, GiNaC::numeric(1, 2)) && is_exactly(c(1, 1).im, 0)));
  }
  SECTION("the page's 2D solution: inv(M)*cD1 is exactly [3i; 4+3i]") {
    svalue const b = evaluate("inv([4-6i 4-6i;4-6i -4+6i])*[52;3^2-5^2+4i*heronf(3,5,sqrt(52))]");
    REQUIRE((b.rows == 2 && b.cols == 1));
    // Exact, but not in normal form: sym::heronf leaves its radicand unexpanded, and normal() does not look inside
    // sqrt(-(-8+sqrt(52))*(8+sqrt(52))*(-2+sqrt(52))*(2+sqrt(52))), which is sqrt(576)/4 = 6 after expand().
    Eigen::MatrixXcd const value = mathc::sym::to_numeric(b);
    CHECK(std::abs(value(0) - std::complex<double>(0, 3)) < 1e-14);
    CHECK(std::abs(value(1) - std::complex<double>(4, 3)) < 1e-14);
  }
  SECTION("a symbolic matrix") {
    svalue const s = evaluate("inv([k 1; 0 k])");  // [1/k -1/k^2; 0 1/k]
    ex const k = sym::symbol("k");
    CHECK_THAT(s(0, 0).re, is_identically(1 / k));
    CHECK_THAT(s(0, 1).re, is_identically(-1 / (k * k)));
    CHECK_THAT(s(1, 0).re, is_identically(0));
  }
}

TEST_CASE("an exact point: inputs substituted or given as constants evaluate exactly", "[symbolic][evaluate]") {
  GiNaC::exmap m;
  sym::bind(m, "U", num::quat(1, 2, 3, 4));
  sym::bind(m, "V", num::quat(0.5, -1, 0, 2));
  svalue const w = mathc::sym::substitute(evaluate("U*V"), m);
  // (U*V)(0) = u0 v0 + u1 v1 + u2 v2 + u3 v3 = 0.5 - 2 + 0 + 8
  CHECK(is_exactly(w.elements[0].re, GiNaC::numeric(13, 2)));
  CHECK(mathc::sym::to_numeric(w)(0, 0) == std::complex<double>(6.5, 0));

  SECTION("qinv(U)^U at constants is exactly x0, without normal()") {
    scope<svalue> env;
    env.variables["U"] = svalue{1, 4, false, {}};
    for (double x : {1.0, 2.0, 3.0, 4.0}) env.variables["U"].elements.push_back({sym::from_numeric(x), 0});
    svalue const one = evaluate("qinv(U)^U", env);
    for (int k = 0; k < 4; ++k) CHECK(is_exactly(one.elements[k].re, k == 0 ? 1 : 0));
  }
  SECTION("numeric_input lays a batch out by component") {
    numeric_backend const b(3);
    Eigen::MatrixXcd lanes(4, 3);
    lanes << 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, std::complex<double>(12, 1);
    nvalue const u = mathc::num::numeric_input(b, input_kind::quat, lanes);
    CHECK((u.rows == 1 && u.cols == 4 && !u.complex));
    CHECK(b.lane(u, 2) == Eigen::RowVector4cd(3, 6, 9, 12));  // real kind: the imaginary part is dropped
    nvalue const a = mathc::num::numeric_input(b, input_kind::cquat, lanes);
    CHECK(a.complex);
    CHECK(b.lane(a, 2)(0, 3) == std::complex<double>(12, 1));
    CHECK_THROWS_AS(mathc::num::numeric_input(b, input_kind::real, lanes), mathc::error);
  }
  SECTION("kinds are spelled as suites spell them") {
    for (auto k : {input_kind::real, input_kind::complex, input_kind::quat, input_kind::cquat})
      CHECK(mathc::lang::parse_input_kind(mathc::lang::to_string(k)) == k);
    CHECK(!mathc::lang::parse_input_kind("quaternion"));
  }
}

TEST_CASE("errors are located at the node that fails", "[symbolic][evaluate][error]") {
  // `domain`: a value outside the operation's domain (error_kind::domain), not a limit of the backend.
  auto const throws = [](const std::string& text, const std::string& message, std::size_t offset,
                         std::size_t length, bool domain) {
    CAPTURE(text);
    try {
      evaluate(text);
      FAIL("no error");
    } catch (const mathc::error& e) {
      CHECK(std::string(e.what()) == message);
      REQUIRE(e.span());
      CHECK(e.span()->offset == offset);
      CHECK(e.span()->length == length);
      CHECK((e.kind() == mathc::error_kind::domain) == domain);
    }
  };
  throws("U + qinv([0 0 0 0])", "qinv: [0 0 0 0] is not invertible (sumsq is 0)", 4, 15, true);
  throws("1/0", "division by zero", 0, 3, true);
  throws("k/(k-k)", "division by zero", 0, 7, true);
  throws("inv([1 2; 2 4])", "inv: the 2x2 matrix is singular", 0, 15, true);
  throws("sqrt(-4)", "sqrt: -4 is negative (a complex argument gives the complex root)", 0, 8, true);
  throws("(-8)^0.5", "^: -8^0.5 has no real value (a complex operand gives the complex one)", 0, 8, true);
  throws("unitV(U-U)", "unitV: [0 0 0 0] has magnitude 0, so it has no direction", 0, 10, true);
  throws("z^0.5", "^: non-integer power of a complex value is not supported symbolically", 0, 5, false);
  throws("sqrt(z)", "sqrt: the complex root of a symbolic value is not supported symbolically", 0, 7, false);
}

// ---- the comparative test

namespace {

int const lanes = 20;

/// Random Math-c expressions, fully parenthesised: over real quats U V and a real k, or over cquats A B (with U,
/// x0, k and complex literals mixed in).
class expression_source {
 public:
  expression_source(std::uint32_t seed, bool complex) : engine_(seed), complex_(complex) {}

  std::string quat(int depth) {
    if (depth == 0 || pick(4) == 0) {
      if (complex_) return pick_of({"A", "A", "A", "B", "B", "B", "U", "x0"});
      return pick_of({"U", "U", "U", "V", "V", "V", "x0"});
    }
    auto q = [&] { return quat(depth - 1); };
    int const n = complex_ ? 11 : 13;
    switch (pick(n)) {
      case 0: return "(" + q() + ")^(" + q() + ")";
      case 1: return "(" + q() + ")*(" + q() + ")";
      case 2: return "(" + q() + ")+(" + q() + ")";
      case 3: return "(" + q() + ")-(" + q() + ")";
      case 4: return scalar(depth - 1) + "*(" + q() + ")";
      case 5: return "(" + q() + ")°";
      case 6: return "qinv(" + q() + ")";
      case 7: return "x0*(" + q() + ")";
      case 8: return "-(" + q() + ")";
      case 9: return complex_ ? "det(" + q() + ")" : "(" + q() + ")*x0";
      case 10: return complex_ ? "cj(" + q() + ")" : "unitV(" + q() + ")";
      case 11: return "cinv(" + q() + ")";
      default: return "(" + scalar(depth - 1) + ")*(" + q() + ")/(" + scalar(depth - 1) + ")";
    }
  }

 private:
  std::string scalar(int depth) {
    int const n = complex_ ? 7 : 5;  // the last two need depth > 0
    switch (pick(depth > 0 ? n : n - 2)) {
      case 0: return "k";
      case 1: return std::to_string(1 + pick(3));
      case 2: return "(-" + std::to_string(1 + pick(3)) + ")";
      case 3: return complex_ ? "1i" : "sumsq(" + quat(depth - 1) + ")";
      case 4: return complex_ ? "(2-1i)" : "(" + scalar(depth - 1) + ")^" + std::to_string(1 + pick(3));
      case 5: return "sumsq(" + quat(depth - 1) + ")";
      default: return "(" + scalar(depth - 1) + ")^" + "(" + std::to_string(pick(3) - 1) + ")";
    }
  }

  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(engine_); }
  std::string pick_of(std::initializer_list<const char*> names) { return *(names.begin() + pick(int(names.size()))); }

  std::mt19937 engine_;
  bool complex_;
};

/// The random inputs of one batch: U V (quat), A B (cquat), k (real), z (complex), one column per lane.
struct batch {
  Eigen::MatrixXcd u{4, lanes}, v{4, lanes}, a{4, lanes}, b{4, lanes}, k{1, lanes}, z{1, lanes};

  explicit batch(random_source& rng) {
    for (int t = 0; t < lanes; ++t) {
      u.col(t) = rng.quat().cast<std::complex<double>>();
      v.col(t) = rng.quat().cast<std::complex<double>>();
      a.col(t) = rng.cquat();
      b.col(t) = rng.cquat();
      k(0, t) = rng.real();
      z(0, t) = rng.complex();
    }
  }

  scope<nvalue> numeric_scope(const numeric_backend& nb, quat_mode mode) const {
    scope<nvalue> env;
    env.mode = mode;
    env.variables["U"] = mathc::num::numeric_input(nb, input_kind::quat, u);
    env.variables["V"] = mathc::num::numeric_input(nb, input_kind::quat, v);
    env.variables["A"] = mathc::num::numeric_input(nb, input_kind::cquat, a);
    env.variables["B"] = mathc::num::numeric_input(nb, input_kind::cquat, b);
    env.variables["k"] = mathc::num::numeric_input(nb, input_kind::real, k);
    env.variables["z"] = mathc::num::numeric_input(nb, input_kind::complex, z);
    return env;
  }

  GiNaC::exmap substitution(int t) const {
    GiNaC::exmap m;
    sym::bind(m, "U", num::quat(u.col(t).real()));
    sym::bind(m, "V", num::quat(v.col(t).real()));
    sym::bind(m, "A", num::cquat(a.col(t)));
    sym::bind(m, "B", num::cquat(b.col(t)));
    sym::bind(m, "k", k(0, t).real());
    sym::bind(m, "z", z(0, t));
    return m;
  }
};

std::string show(const Eigen::MatrixXcd& m) {
  std::string out = "[";
  for (Eigen::Index j = 0; j < m.size(); ++j) out += (j ? " " : "") + num::format_number(m.data()[j]);
  return out + "]";
}

/// What one batch of expressions came to.
struct tally {
  int checked = 0, skipped = 0, mismatched = 0;
  double worst = 0;  ///< the largest difference relative to the result's magnitude
};

/// Catch2 prints a double in fixed notation, so 1e-16 would read 0.0.
std::string scientific(double x) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(2) << x;
  return out.str();
}

/// `text` through both backends over one batch: the numeric evaluator walks the tree once for all lanes, the
/// symbolic one once over symbols, and each lane's exact inputs substituted into the symbolic result must round
/// to the numeric lane within a relative 1e-9 of the result's largest magnitude (plus 1e-12 for values that are
/// 0). An expression that fails in some lane, or whose symbolic value divides by an identical zero, is skipped.
void compare(const std::string& text, const batch& inputs, quat_mode mode, tally& out) {
  double const rel = 1e-9, abs = 1e-12;
  mathc::lang::source_file const file{"<random>", text};
  auto const tree = mathc::lang::parse_expression(file);

  numeric_backend nb(lanes);
  scope<nvalue> nscope = inputs.numeric_scope(nb, mode);
  nvalue nv;
  try {
    nv = evaluator<numeric_backend>(nb, nscope).evaluate(*tree);
  } catch (const mathc::error& e) {
    CHECK(e.kind() == mathc::error_kind::domain);  // the expressions make no shape errors
    ++out.skipped;
    return;
  }
  symbolic_backend sb;
  scope<svalue> sscope = symbolic_scope(mode);
  svalue sv;
  try {
    sv = evaluator<symbolic_backend>(sb, sscope).evaluate(*tree);
  } catch (const mathc::error& e) {
    // Zero after normal(), but not exactly 0.0 in every lane: say qinv(((U+V)-V)-U).
    CHECK(e.kind() == mathc::error_kind::domain);
    ++out.skipped;
    return;
  }
  REQUIRE((sv.rows == nv.rows && sv.cols == nv.cols && sv.complex == nv.complex));
  ++out.checked;
  for (int t = 0; t < lanes; ++t) {
    Eigen::MatrixXcd const want = nb.lane(nv, t);
    Eigen::MatrixXcd const got = mathc::sym::to_numeric(mathc::sym::substitute(sv, inputs.substitution(t)));
    double const scale = std::max(want.cwiseAbs().maxCoeff(), got.cwiseAbs().maxCoeff());
    double const diff = (want - got).cwiseAbs().maxCoeff();
    if (scale > 0) out.worst = std::max(out.worst, diff / scale);
    if (diff > rel * scale + abs) {
      ++out.mismatched;
      FAIL_CHECK("lane " << t << ": numeric " << show(want) << ", symbolic " << show(got) << ", difference " << diff
                         << " > " << rel << " * " << scale << " + " << abs);
      return;
    }
  }
}

/// `count` random expressions, each compared over a fresh batch of random inputs.
tally compare_random(std::uint32_t salt, bool complex, quat_mode mode, int count) {
  random_source rng(salt);
  expression_source expressions(rng.seed(), complex);
  tally out;
  for (int n = 0; n < count; ++n) {
    std::string const text = expressions.quat(1 + n % 4);
    batch const inputs(rng);
    INFO("--rng-seed " << Catch::rngSeed() << " (seed " << rng.seed() << "), expression " << n << ", mode "
                       << mathc::to_string(mode) << ": " << text);
    compare(text, inputs, mode, out);
  }
  return out;
}

}  // namespace

TEST_CASE("random expressions over quats: the numeric and symbolic evaluators agree",
          "[symbolic][evaluate][differential]") {
  auto const start = std::chrono::steady_clock::now();
  tally const t = compare_random(101, false, quat_mode::standard, 200);
  double const seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CAPTURE(t.checked, t.skipped, scientific(t.worst), seconds);
  CHECK(t.mismatched == 0);
  CHECK(t.checked >= 180);
}

TEST_CASE("random expressions over cquats: the numeric and symbolic evaluators agree in both modes",
          "[symbolic][evaluate][differential][mode]") {
  auto const start = std::chrono::steady_clock::now();
  tally const standard = compare_random(202, true, quat_mode::standard, 100);
  tally const dual = compare_random(303, true, quat_mode::dual, 100);
  double const seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CAPTURE(standard.checked, standard.skipped, scientific(standard.worst), dual.checked, dual.skipped,
          scientific(dual.worst), seconds);
  CHECK(standard.mismatched + dual.mismatched == 0);
  CHECK(standard.checked >= 90);
  CHECK(dual.checked >= 90);
}

TEST_CASE("scalar, matrix and complex functions: the numeric and symbolic evaluators agree",
          "[symbolic][evaluate][differential]") {
  // What the random quaternion expressions do not reach: complex scalars, matrices, the Octave functions.
  auto const text = GENERATE(as<std::string>{},
                             "inv([z 1i; k z])", "det([z 1i; k z])", "inv([k 1 0; 0 k 2; 1 0 k])*[1; 2; 3]",
                             "det([k 1 0; z k 2; 1 0 k])", "cos(z) + sin(z)*z", "cos(k)^2 + sin(k)", "z^3 - z^(-2)",
                             "k^3 - k^(-2)", "(k^2)^0.5", "abs(z) + abs(k)", "unitV(z)", "unitV(k)", "z/(k + 1i)",
                             "cj(z)*real(z) - imag(z)", "dot(A, B)", "dot(U, V)", "dot([z k 1i], [1 z k])",
                             "sumsq(A)", "sumsq([U k z])", "sqrt(sumsq(U))", "heronf(2 + k^2, 2 + k^2, 3)",
                             "unitV(A)", "unitV(U)*k", "qinv(A)^B", "[1 2 3]*[z; k; 1]", "[U; V]*[z; 1; k; 1i]",
                             "(z*U) <-> k", "U' - U°", "2.5*U - U/0.4", "cos(pi/3)*U", "sqrt(-1+0i)*A",
                             // In default mode these took 0.1 s in some runs and over a minute in others, in
                             // normal(sumsq(det(...))) deciding invertibility: sym::is_zero now tries a point first.
                             "qinv(qinv(B*A))", "qinv(-qinv(B)^qinv(A+B))", "unitV(cinv((V*U)*(V-U)))");
  auto const mode = GENERATE(quat_mode::standard, quat_mode::dual);
  random_source rng(404);
  batch const inputs(rng);
  INFO("--rng-seed " << Catch::rngSeed() << " (seed " << rng.seed() << "), mode " << mathc::to_string(mode) << ": "
                     << text);
  tally t;
  compare(text, inputs, mode, t);
  CHECK(t.checked == 1);
  CHECK(t.mismatched == 0);
}
