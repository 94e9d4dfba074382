// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/degree_test.cpp: the degree backend (proofs/prove/degree.hpp) against the degree of the numerator that
// GiNaC computes, for every rational identity of proofs/suites/: a bound below it would make the Schwartz-Zippel error
// probability of an exact-random-point verdict a lie.
#include "proofs/prove/degree.hpp"
#include "proofs/identity/select.hpp"
#include "proofs/identity/sides.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace mathc::test {
namespace {

using namespace mathc::proofs;
namespace fs = std::filesystem;

/// The total degree of the polynomial `p` in all its symbols: each symbol s as t*s, the degree in t.
int total_degree(const GiNaC::ex& p) {
  GiNaC::symbol const t("t");
  GiNaC::exmap scaled;
  for (GiNaC::const_preorder_iterator it = p.preorder_begin(); it != p.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) scaled[*it] = t * *it;
  return GiNaC::expand(p.subs(scaled)).degree(t);
}

/// The highest degree of the numerator of a component of LHS - RHS, real and imaginary parts.
int actual_degree(const identity& id) {
  sym::symbolic_backend backend;
  auto const s = evaluate_sides(backend, id, [](const binding& b, std::size_t) {
    return sym::symbolic_input(b.name, b.kind);
  });
  int d = 0;
  for (std::size_t k = 0; k < s.lhs.size(); ++k) {
    auto const r = backend.subtract(s.lhs.elements[k], s.rhs.elements[k]);
    for (const GiNaC::ex& part : {r.re, r.im}) d = std::max(d, total_degree(GiNaC::normal(part).numer()));
  }
  return d;
}

std::vector<std::string> suite_files() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(MATHC_SUITES_DIR))
    if (e.path().extension() == ".mcv") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("the degree bound is at least the true degree of every rational identity of proofs/suites/", "[proofs][degree]") {
  loaded_suites const loaded = load_suites(suite_files());
  REQUIRE(loaded.errors.empty());
  int bounded = 0;
  for (const identity* id : identities_of(loaded.suites)) {
    auto const bound = numerator_degree_bound(*id);
    if (!bound || id->given_lhs) continue;
    INFO(qualified_name(*id) << ": " << id->statement() << ", bound " << *bound);
    int const d = actual_degree(*id);
    CHECK(static_cast<int>(*bound) >= d);
    ++bounded;
  }
  CHECK(bounded > 30);  // the suites' rational identities are most of them: the test reads them all
}

TEST_CASE("degree bounds for the Schwartz-Zippel lemma", "[proofs][degree]") {
  auto bound = [](const std::string& body) {
    suite const s = parse_suite(std::make_shared<lang::source_file>(
        lang::source_file{"t.mcv", "suite t\nvars U V : quat\nvars k : real\n" + body}));
    return numerator_degree_bound(s.identities[0]);
  };
  CHECK(bound("holds a: U*V == V*U\n") == 2u);
  CHECK(bound("holds a: U^V^U == k*U\n") == 3u);
  CHECK(bound("holds a: k^3 == k\n") == 3u);
  // Upper bounds: a reciprocal is bounded as a complex one, q*conj(p)/|p|^2, whatever the kind.
  CHECK(bound("holds a: U/k == U\n") == 3u);  // U - k*U over k, bounded as (U*k - U*k^2)/k^2
  CHECK(bound("holds a: qinv(U)^U == x0\n") == 2u);  // (U°^U - sumsq(U)*x0)/sumsq(U): one denominator
  CHECK_FALSE(bound("holds a: unitV(U) == U\n"));      // not rational
  CHECK_FALSE(bound("holds a: sqrt(k) == k\n"));
  CHECK(bound("holds a: k^-2 == k\n") == 5u);  // 1/k^2 - k = (1 - k^3)/k^2, bounded as k^2/k^4 - k
  CHECK(bound("holds a: det(U) == U\n") == 2u);  // a quaternion's det is bilinear in it
  CHECK_FALSE(bound("holds a: det([U(0) U(1); U(2) U(3)]) == k\n"));  // a matrix's has the degree of its size
  CHECK(bound("holds a: U(1)^2 == k\n") == 2u);  // an element is a scalar: ^ is a power
  CHECK_FALSE(bound("holds a: k^U(1) == k\n"));  // a symbolic exponent: not rational
  CHECK_FALSE(bound("holds a: k^0.5 == k\n"));
}

TEST_CASE("degree bounds read through what the evaluator reads", "[proofs][degree]") {
  // Through files, so that a suite may load a function.
  fs::path const dir = fs::temp_directory_path() / ("mathc-degree-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "sq.m") << "function r = sq(x)\n  r = x*x;\nend\n";
  auto bound = [&](const std::string& body) {
    std::ofstream(dir / "t.mcv") << "suite t\nload sq.m\nvars U V : quat\nvars k : real\n" + body;
    loaded_suites const loaded = load_suites({(dir / "t.mcv").string()});
    REQUIRE(loaded.errors.empty());
    return numerator_degree_bound(loaded.suites.at(0).identities.at(0));
  };
  // A shared denominator costs nothing: each side is degree 2 over the one |k|^2, as U*conj(k)/|k|^2.
  CHECK(bound("holds a: U/k + V/k == (U + V)/k\n") == 2u);
  CHECK(bound("holds a: U/k + V/(k+1) == U\n") == 5u);  // two denominators: (U*k*|k+1|^2 + ...)/(|k|^2*|k+1|^2)
  // Constants fold, so an exponent or an index may be computed.
  CHECK(bound("holds a: k^(1+1) == k*k\n") == 2u);
  CHECK(bound("holds a: U(3-1) == U(2)\n") == 1u);
  // A user function is evaluated, not given up on.
  CHECK(bound("holds a: sq(k) == k^2\n") == 2u);
  CHECK(bound("let S = sq(U(0))\nholds a: S/k == U(0)\n") == 3u);
  CHECK_FALSE(bound("holds a: cos(k) == k\n"));
  CHECK(bound("holds a: cos(pi) == -1\n") == 0u);  // a constant: degree 0
  fs::remove_all(dir);
}

}  // namespace mathc::test

