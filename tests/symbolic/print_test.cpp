// SPDX-License-Identifier: GPL-2.0-or-later
// tests/symbolic/print_test.cpp: expansions as `mathc-verify expand` prints them (symbolic/print.hpp): the CB
// product, x0*V, U*x0 and det(A) against their hand-derived formulas, the common denominator, complex parts and
// the mode, --collect and --factor, and the LaTeX, JSON and C forms.
#include "symbolic/print.hpp"

#include "core/lang/evaluate.hpp"
#include "core/lang/parser.hpp"
#include "symbolic/quat.hpp"
#include "symbolic/residual.hpp"
#include "symbolic/symbolic_backend.hpp"
#include "tests/support/symbolic_evaluate.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace sym = mathc::sym;
namespace lang = mathc::lang;
using GiNaC::ex;
using lang::input_kind;

namespace {

/// `text` evaluated over the symbols of `variables`, in `mode`.
sym::symbolic_backend::value evaluate(const std::string& text, const std::vector<sym::variable>& variables,
                                       mathc::quat_mode mode = mathc::quat_mode::standard) {
  return mathc::test::evaluate_symbolic(text, variables, mode);
}

sym::expansion expand(const std::string& text, const std::vector<sym::variable>& variables,
                      sym::expand_options options = {}, mathc::quat_mode mode = mathc::quat_mode::standard) {
  options.variables = variables;
  return sym::expansion_of(evaluate(text, variables, mode), options);
}

std::vector<sym::variable> const quats{{"U", input_kind::quat}, {"V", input_kind::quat}};
std::vector<sym::variable> const cquats{{"A", input_kind::cquat}, {"B", input_kind::cquat}};

ex s(const char* name) { return sym::symbol(name); }

}  // namespace

TEST_CASE("expand U*V: the CB product's four components as docs/algebra.md writes them", "[symbolic][print][cb]") {
  sym::expansion const e = expand("U*V", quats);
  REQUIRE(e.re.size() == 4);
  REQUIRE_FALSE(e.complex);
  CHECK(e.denominator.is_equal(1));
  ex const u0 = s("U0"), u1 = s("U1"), u2 = s("U2"), u3 = s("U3");
  ex const v0 = s("V0"), v1 = s("V1"), v2 = s("V2"), v3 = s("V3");
  sym::quat const expected{u0 * v0 + u1 * v1 + u2 * v2 + u3 * v3, u1 * v0 - u0 * v1 + u3 * v2 - u2 * v3,
                           u2 * v0 - u0 * v2 + u1 * v3 - u3 * v1, u0 * v3 - u3 * v0 - u2 * v1 + u1 * v2};
  for (std::size_t k = 0; k < 4; ++k) {
    INFO("component " << k);
    CHECK(sym::is_zero(sym::residual(e.re[k], expected[k])));
  }
  SECTION("printed in the fixed order: by degree, then U0 before U1 ... before V0") {
    CHECK(sym::to_text(e) ==
          "[0] = U0*V0+U1*V1+U2*V2+U3*V3\n"
          "[1] = -U0*V1+U1*V0-U2*V3+U3*V2\n"
          "[2] = -U0*V2+U1*V3+U2*V0-U3*V1\n"
          "[3] = U0*V3+U1*V2-U2*V1-U3*V0\n");
  }
}

TEST_CASE("expand x0*V and U*x0: the sign flips", "[symbolic][print][cb]") {
  CHECK(sym::to_text(expand("x0*V", quats)) == "[0] = V0\n[1] = -V1\n[2] = -V2\n[3] = V3\n");
  CHECK(sym::to_text(expand("U*x0", quats)) == "[0] = U0\n[1] = U1\n[2] = U2\n[3] = -U3\n");
}

TEST_CASE("expand det(A): [2*(Ar0*Ai0+Ar1*Ai1+Ar2*Ai2+Ar3*Ai3) 0 0 0]", "[symbolic][print][det]") {
  sym::expansion const e = expand("det(A)", cquats);
  REQUIRE(e.re.size() == 4);
  ex expected = 0;
  for (const char* k : {"0", "1", "2", "3"}) expected += s(("Ar" + std::string(k)).c_str()) * s(("Ai" + std::string(k)).c_str());
  CHECK(sym::is_zero(sym::residual(e.re[0], 2 * expected)));
  for (std::size_t k = 1; k < 4; ++k) CHECK(e.re[k].is_zero());
  std::string const text = sym::to_text(e);
  CHECK(text.find("[0] = 2*Ar0*Ai0+2*Ar1*Ai1+2*Ar2*Ai2+2*Ar3*Ai3\n") != std::string::npos);
  CHECK(text.find("[1] = 0\n") != std::string::npos);
}

TEST_CASE("expand qinv(U): one common denominator, shown once", "[symbolic][print][inverse]") {
  sym::expansion const e = expand("qinv(U)", quats);
  CHECK(sym::to_text(e) ==
        "d = U0^2+U1^2+U2^2+U3^2\n"
        "[0] = U0/d\n"
        "[1] = -U1/d\n"
        "[2] = -U2/d\n"
        "[3] = -U3/d\n");
  SECTION("components with different denominators are put over their least common multiple, in lowest terms") {
    std::string const text = sym::to_text(expand("[1/(U(0)*U(1)) 1/U(1) U(2)/(U(0)*U(1)) 0]", quats));
    CHECK(text == "d = U0*U1\n[0] = 1/d\n[1] = 1/U1\n[2] = U2/d\n[3] = 0\n");
    // None over the common one: no `d =` line.
    CHECK(sym::to_text(expand("[1/U(0) 1/U(1) 0 0]", quats)) == "[0] = 1/U0\n[1] = 1/U1\n[2] = 0\n[3] = 0\n");
  }
  SECTION("a numeric denominator stays in the coefficients") {
    CHECK(sym::to_text(expand("U/2", quats)) == "[0] = U0/2\n[1] = U1/2\n[2] = U2/2\n[3] = U3/2\n");
  }
}

TEST_CASE("expand of a complex result: real and imaginary parts, in the mode", "[symbolic][print][cquat]") {
  sym::expansion const standard = expand("A^A", cquats);
  sym::expansion const dual = expand("A^A", cquats, {}, mathc::quat_mode::dual);
  REQUIRE(standard.complex);
  std::string const t = sym::to_text(standard), d = sym::to_text(dual);
  CHECK(t.find("re[0] = Ar0^2-Ar1^2-Ar2^2-Ar3^2-Ai0^2+Ai1^2+Ai2^2+Ai3^2\n") != std::string::npos);
  CHECK(d.find("re[0] = Ar0^2-Ar1^2-Ar2^2-Ar3^2\n") != std::string::npos);
  CHECK(t.find("im[0] = 2*Ar0*Ai0-2*Ar1*Ai1-2*Ar2*Ai2-2*Ar3*Ai3\n") != std::string::npos);
  CHECK(d.find("im[0] = 2*Ar0*Ai0-2*Ar1*Ai1-2*Ar2*Ai2-2*Ar3*Ai3\n") != std::string::npos);
  // re lines first, then im lines: eight in all.
  CHECK(std::count(t.begin(), t.end(), '\n') == 8);
  CHECK(t.rfind("re[3]", t.find("im[0]")) != std::string::npos);
}

TEST_CASE("expand --collect groups by one input's components", "[symbolic][print][collect]") {
  sym::expand_options options;
  options.collect = "U";
  CHECK(sym::to_text(expand("(U(0)+V(0))*(U(0)+V(1))", quats, options)) == "[0] = U0^2+(V0+V1)*U0+V0*V1\n");
  CHECK(sym::to_text(expand("U*V", quats, options)).find("[1] = -V1*U0+V0*U1-V3*U2+V2*U3\n") != std::string::npos);
  SECTION("an input that is not declared is an error") {
    options.collect = "W";
    CHECK_THROWS_WITH(expand("U*V", quats, options), "--collect W: no input named W");
  }
}

TEST_CASE("expand --factor factors each component", "[symbolic][print][factor]") {
  sym::expand_options options;
  options.factor = true;
  CHECK(sym::to_text(expand("sumsq(U)*sumsq(V)", quats, options)) ==
        "[0] = (U0^2+U1^2+U2^2+U3^2)*(V0^2+V1^2+V2^2+V3^2)\n");
}

TEST_CASE("expand --format latex: an align environment, a row per component", "[symbolic][print][latex]") {
  std::string const latex = sym::to_latex(expand("U*V", quats));
  CHECK(latex.rfind("\\begin{align}\n", 0) == 0);
  CHECK(latex.size() > 12);
  CHECK(latex.substr(latex.size() - 12) == "\\end{align}\n");
  CHECK(latex.find("  {[0]} &= U_{0} V_{0}+U_{1} V_{1}+U_{2} V_{2}+U_{3} V_{3} \\\\\n") != std::string::npos);
  CHECK(latex.find("  {[3]} &= U_{0} V_{3}+U_{1} V_{2}-U_{2} V_{1}-U_{3} V_{0}\n") != std::string::npos);
  std::size_t rows = 0;
  for (std::size_t at = latex.find("&="); at != std::string::npos; at = latex.find("&=", at + 1)) ++rows;
  CHECK(rows == 4);

  SECTION("a common denominator is its own row, the components fractions over it") {
    std::string const q = sym::to_latex(expand("qinv(U)", quats));
    CHECK(q.find("  d &= U_{0}^{2}+U_{1}^{2}+U_{2}^{2}+U_{3}^{2} \\\\\n") != std::string::npos);
    CHECK(q.find("{[1]} &= -\\frac{U_{1}}{d}") != std::string::npos);
  }
  SECTION("a cquat's parts are subscripts too, its rows labelled re and im") {
    std::string const a = sym::to_latex(expand("A", cquats));
    CHECK(a.find("{\\operatorname{re}[0]} &= A_{r0}") != std::string::npos);
    CHECK(a.find("{\\operatorname{im}[3]} &= A_{i3}\n") != std::string::npos);
  }
#ifdef MATHC_PDFLATEX
  SECTION("pdflatex compiles it") {
    {
      std::ofstream doc("print_test_fragment.tex");
      doc << "\\documentclass{article}\n\\usepackage{amsmath}\n\\begin{document}\n"
          << latex << sym::to_latex(expand("qinv(U)", quats)) << sym::to_latex(expand("A^B", cquats))
          << "\\end{document}\n";
    }
    std::string const command = std::string(MATHC_PDFLATEX) +
                                " -interaction=nonstopmode -halt-on-error print_test_fragment.tex > /dev/null";
    CHECK(std::system(command.c_str()) == 0);
  }
#endif
}

TEST_CASE("the texts of an expansion: each component whole, strings GiNaC parses", "[symbolic][print][json]") {
  sym::expansion_texts const real = sym::texts_of(expand("U*V", quats));
  REQUIRE(real.re.size() == 4);
  CHECK(real.re[0] == "U0*V0+U1*V1+U2*V2+U3*V3");
  CHECK(real.im.empty());
  CHECK(real.denominator.empty());

  sym::expansion_texts const cq = sym::texts_of(expand("A^B", cquats));
  CHECK(cq.re.size() == 4);
  CHECK(cq.im.size() == 4);

  SECTION("a rational component is whole, and the denominator is given too") {
    sym::expansion_texts const q = sym::texts_of(expand("qinv(U)", quats));
    CHECK(q.re[1] == "-U1/(U0^2+U1^2+U2^2+U3^2)");
    CHECK(q.denominator == "U0^2+U1^2+U2^2+U3^2");
    // GiNaC reads each string back as the same expression.
    GiNaC::symtab table;
    for (const char* n : {"U0", "U1", "U2", "U3"}) table[n] = sym::symbol(n);
    GiNaC::parser reader(table);
    ex const back = reader(q.re[1]);
    CHECK(sym::is_zero(sym::residual(back, -s("U1") / (s("U0") * s("U0") + s("U1") * s("U1") +
                                                        s("U2") * s("U2") + s("U3") * s("U3")))));
  }
}

TEST_CASE("expand --format c: statements per component, a temporary for what repeats", "[symbolic][print][c]") {
  CHECK(sym::to_c(expand("U*x0", quats)) == "r[0] = U0;\nr[1] = U1;\nr[2] = U2;\nr[3] = -U3;\n");
  CHECK(sym::to_c(expand("qinv(U)", quats)) ==
        "const double d = U0*U0+U1*U1+U2*U2+U3*U3;\n"
        "r[0] = U0/d;\nr[1] = -U1/d;\nr[2] = -U2/d;\nr[3] = -U3/d;\n");
  SECTION("a square root in every component is computed once") {
    CHECK(sym::to_c(expand("unitV(U)", quats)) ==
          "const double t0 = U0*U0+U1*U1+U2*U2+U3*U3;\n"
          "const double t1 = 1.0/sqrt(t0);\n"
          "r[0] = U0*t1;\nr[1] = U1*t1;\nr[2] = U2*t1;\nr[3] = U3*t1;\n");
  }
  SECTION("a complex value has r_re and r_im") {
    std::string const c = sym::to_c(expand("A", cquats));
    CHECK(c.find("r_re[0] = Ar0;\nr_im[0] = Ai0;\n") == 0);
  }
}

TEST_CASE("print orders terms by the symbols, whatever order the expression was built in",
          "[symbolic][print][order]") {
  std::vector<sym::variable> const vars{{"S", input_kind::quat}, {"k", input_kind::real}};
  ex const a = s("S3") * s("k") - 3 * s("S0") * s("S0") + s("k") * s("k") * s("k") + 7;
  ex const b = 7 + s("k") * s("k") * s("k") + s("k") * s("S3") - 3 * s("S0") * s("S0");
  CHECK(sym::print(a, sym::print_style::text, vars) == "k^3-3*S0^2+S3*k+7");
  CHECK(sym::print(b, sym::print_style::text, vars) == sym::print(a, sym::print_style::text, vars));
  CHECK(sym::print(a, sym::print_style::latex, vars) == "k^{3}-3 S_{0}^{2}+S_{3} k+7");
  CHECK(sym::print(a, sym::print_style::c, vars) == "k*k*k-3.0*S0*S0+S3*k+7.0");
}
