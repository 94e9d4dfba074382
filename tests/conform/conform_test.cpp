// SPDX-License-Identifier: GPL-2.0-or-later
// tests/conform/conform_test.cpp: conform against plugins whose bugs are known (reference_plugin.c) and a program
// of the line protocol (hamilton_program.py): each bug found, confirmed exactly and shrunk to the input a person
// would write; a correct implementation passes; a broken program is an error, not a verdict.
#include "proofs/conform/conform.hpp"
#include "proofs/conform/inputs.hpp"
#include "proofs/conform/shrink.hpp"

#include "core/lang/error.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace cf = mathc::proofs::conform;

namespace {

std::string plugin(const std::string& name) { return std::string(MATHC_TEST_PLUGINS) + "/conform-" + name + ".so"; }

cf::conform_report run(cf::implementation& impl, std::vector<cf::op> only = {}) {
  cf::conform_options o;
  o.only = std::move(only);
  o.random = 300;
  return cf::conform(impl, o);
}

const cf::operator_result& result_of(const cf::conform_report& r, cf::op id) {
  for (const auto& x : r.results)
    if (x.id == id) return x;
  FAIL("no result for " << cf::info(id).name);
  throw;
}

bool small_integers(const cf::call& c, double bound) {
  int const n = cf::info(c.id).arguments * cf::info(c.id).width;
  for (int k = 0; k < n; ++k)
    if (c.x[k] != std::round(c.x[k]) || std::abs(c.x[k]) > bound) return false;
  return true;
}

}  // namespace

TEST_CASE("a correct plugin of every operator conforms, in both modes", "[conform]") {
  auto impl = cf::load_plugin(plugin("good"));
  cf::conform_report const r = run(*impl);
  CHECK(r.missing.empty());
  CHECK(r.results.size() == 15);  // 12 operators, chamilton, ccb and cqinv in two modes
  for (const auto& x : r.results) {
    INFO(cf::info(x.id).name);
    CHECK(x.failures.empty());
    CHECK(x.agreed + x.skipped == x.calls);
  }
  const auto& h = result_of(r, cf::op::hamilton);
  REQUIRE(h.conventions.size() == 1);
  CHECK(h.conventions[0].formula == "U^V (ij = k)");
  CHECK(h.conventions[0].storages == std::vector<cf::storage>{cf::storage::scalar_first});
  CHECK(result_of(r, cf::op::qinv).at_null == cf::null_behaviour::undefined);
  // The page's cinv, not its prose.
  REQUIRE_FALSE(result_of(r, cf::op::cinv).conventions.empty());
  CHECK(result_of(r, cf::op::cinv).conventions[0].formula == "[a b c -d]/sumsq(U), the page's formula");
}

TEST_CASE("a sign error in one component is caught and shrunk to units", "[conform]") {
  auto impl = cf::load_plugin(plugin("sign"));
  cf::conform_report const r = run(*impl, {cf::op::hamilton});
  const auto& h = result_of(r, cf::op::hamilton);
  REQUIRE(h.failures.size() == 1);
  CHECK_FALSE(r.passed());
  CHECK(h.failures[0].how.what == cf::mismatch::value);
  CHECK(h.failures[0].how.component == 2);
  // The wrong term is u3*v1: the shrunk call is k ^ i, whose j component is 1 where the plugin gives -1.
  const cf::call& c = h.failures[0].shrunk;
  CHECK(small_integers(c, 1));
  CHECK(c.x[3] != 0);
  CHECK(c.x[5] != 0);
  CHECK(h.failures[0].got.value[2] == -h.failures[0].how.reference.value[2]);
  CHECK(h.conventions.empty());  // no candidate reading explains it
}

TEST_CASE("a bug only for large k components is shrunk to the smallest such component", "[conform]") {
  auto impl = cf::load_plugin(plugin("large_k"));
  cf::conform_report const r = run(*impl, {cf::op::hamilton});
  const auto& h = result_of(r, cf::op::hamilton);
  REQUIRE(h.failures.size() == 1);
  const cf::call& c = h.failures[0].shrunk;
  // The bug needs |b[3]| > 1e6 and drops u3*v3 from the scalar: 2e6, the first 1, 2 or 5 times a power of ten
  // above the threshold, and a 1 in u3.
  CHECK(c.x[4 + 3] == 2e6);
  CHECK(std::abs(c.x[3]) == 1);
  for (int k : {0, 1, 2, 4, 5, 6}) CHECK(c.x[k] == 0);
  CHECK(h.failures[0].how.component == 0);
  CHECK(h.failures[0].count < h.calls / 2);
}

TEST_CASE("a value where the reference is undefined is a disagreement", "[conform]") {
  auto impl = cf::load_plugin(plugin("null"));
  cf::conform_report const r = run(*impl, {cf::op::qinv, cf::op::cinv});
  const auto& q = result_of(r, cf::op::qinv);
  REQUIRE(q.failures.size() == 1);
  CHECK(q.failures[0].how.what == cf::mismatch::value_at_null);
  CHECK(small_integers(q.failures[0].shrunk, 0));  // qinv([0 0 0 0])
  CHECK(q.at_null == cf::null_behaviour::zero);
  CHECK(result_of(r, cf::op::cinv).failures.empty());
  CHECK(result_of(r, cf::op::cinv).at_null == cf::null_behaviour::undefined);
}

TEST_CASE("a component-order swap is caught, and the table names the order", "[conform]") {
  auto impl = cf::load_plugin(plugin("order"));
  cf::conform_report const r = run(*impl, {cf::op::hamilton});
  const auto& h = result_of(r, cf::op::hamilton);
  REQUIRE(h.failures.size() == 1);
  CHECK(small_integers(h.failures[0].shrunk, 1));
  REQUIRE(h.conventions.size() == 1);
  CHECK(h.conventions[0].formula == "U^V (ij = k)");
  CHECK(h.conventions[0].storages == std::vector<cf::storage>{cf::storage::scalar_last});
}

TEST_CASE("a plugin that exports only mathc_hamilton is checked on it alone", "[conform]") {
  auto impl = cf::load_plugin(plugin("only_hamilton"));
  cf::conform_report const r = run(*impl);
  REQUIRE(r.results.size() == 1);
  CHECK(r.results[0].id == cf::op::hamilton);
  CHECK(r.missing.size() == 11);
  CHECK(r.passed());
}

TEST_CASE("a library that is not a plugin is an error of kind file", "[conform]") {
  CHECK_THROWS_WITH(cf::load_plugin("/nonexistent/lib.so"), Catch::Contains("cannot load the plugin /nonexistent/lib.so"));
  try {
    cf::load_plugin("/nonexistent/lib.so");
  } catch (const mathc::error& e) {
    CHECK(e.kind() == mathc::error_kind::file);
  }
}

TEST_CASE("a program of the line protocol is held to the same reference", "[conform]") {
  std::string const program = std::string("python3 ") + MATHC_TEST_PROGRAM;
  {
    auto impl = cf::start_program(program, 30);
    CHECK(impl->provides(cf::op::hamilton));
    CHECK_FALSE(impl->provides(cf::op::cb));
    cf::conform_options o;
    o.random = 100;
    CHECK(cf::conform(*impl, o).passed());
  }
  {
    auto impl = cf::start_program(program + " wrong", 30);
    cf::conform_options o;
    o.random = 100;
    o.only = {cf::op::hamilton};
    cf::conform_report const r = cf::conform(*impl, o);
    REQUIRE_FALSE(r.results[0].failures.empty());
    CHECK(r.results[0].failures[0].how.component == 1);
    CHECK(small_integers(r.results[0].failures[0].shrunk, 1));
  }
}

TEST_CASE("a program that breaks the protocol is an error, never a verdict or a hang", "[conform]") {
  std::string const program = std::string("python3 ") + MATHC_TEST_PROGRAM;
  cf::call const c{cf::op::hamilton, {1, 2, 3, 4, 5, 6, 7, 8}, mathc::quat_mode::standard};
  // Started and asked at once, so that a slow start on a loaded machine (the silent program's 1 s covers its
  // start too) is the same error, never a different exception outside the check.
  auto ask = [&](const char* bug, double timeout) {
    auto impl = cf::start_program(program + " " + bug, timeout);
    impl->evaluate({c});
  };
  CHECK_THROWS_WITH(ask("silent", 1), Catch::Contains("did not answer within 1"));
  CHECK_THROWS_WITH(ask("garbage", 30), Catch::Contains("answered a line that is not JSON: hello"));
  CHECK_THROWS_WITH(ask("exit", 30), Catch::Contains("exited before it answered"));
  CHECK_THROWS_WITH(cf::start_program("echo '{\"operators\": [\"nope\"]}'", 5),
                    Catch::Contains("names an operator conform does not know"));
  CHECK_THROWS_WITH(cf::start_program("true", 5), Catch::Contains("exited before it answered"));
  // A program that closes its input, answers and exits: what it wrote is its answer, whether the request was
  // written before it closed its input or found it closed (EPIPE).
  auto const closed = cf::start_program("exec 0<&-; echo '{\"operators\": [\"hamilton\"]}'", 5);
  CHECK(closed->provides(cf::op::hamilton));
  CHECK_THROWS_WITH(closed->evaluate({c}), Catch::Contains("exited before it answered"));
}

TEST_CASE("the shrinker keeps the smallest value that still fails", "[conform]") {
  cf::call c{cf::op::hamilton, {0.37, -12.5, 3e-7, 4.4e13, 1, 2, 3, 4}, mathc::quat_mode::standard};
  cf::call const s = cf::shrink(c, [](const cf::call& t) { return std::abs(t.x[3]) > 1e6 && t.x[5] != 0; });
  CHECK(s.x[3] == 2e6);
  CHECK(s.x[5] == 1);
  for (int k : {0, 1, 2, 4, 6, 7}) CHECK(s.x[k] == 0);
  CHECK(cf::complexity(0) < cf::complexity(1));
  CHECK(cf::complexity(1) < cf::complexity(-1));
  CHECK(cf::complexity(2e6) < cf::complexity(1.5));
}

TEST_CASE("an answer is judged against the exact reference, within the stated tolerance", "[conform]") {
  cf::call const c{cf::op::hamilton, {1, 0, 0, 0, 1, 0, 0, 0}, mathc::quat_mode::standard};
  double const eps = std::numeric_limits<double>::epsilon();
  cf::answer near{true, {1 + 16 * eps, 0, 0, 0}, {}}, far{true, {1 + 32 * eps, 0, 0, 0}, {}};
  CHECK(cf::compare(c, near, 16).what == cf::mismatch::none);
  cf::comparison const f = cf::compare(c, far, 16);
  CHECK(f.what == cf::mismatch::value);
  CHECK(f.error == Approx(32));
  cf::answer const nan{true, {std::nan(""), 0, 0, 0}, {}};
  CHECK(cf::compare(c, nan, 16).what == cf::mismatch::not_finite);
  CHECK(cf::compare(c, cf::answer{}, 16).what == cf::mismatch::undefined);
  // unitV's exact value is irrational: the decision is certified, not a comparison of doubles.
  cf::call const u{cf::op::unit_v, {1, 1, 1, 0}, mathc::quat_mode::standard};
  double const third = 1 / std::sqrt(3.0);
  CHECK(cf::compare(u, cf::answer{true, {third, third, third, 0}, {}}, 1).what == cf::mismatch::none);
  // An infinity or NaN where the reference is undefined is the IEEE way of saying so.
  cf::call const zero{cf::op::qinv, {0, 0, 0, 0}, mathc::quat_mode::standard};
  CHECK(cf::compare(zero, cf::answer{true, {std::nan(""), 0, 0, 0}, {}}, 16).what == cf::mismatch::none);
  CHECK(cf::compare(zero, cf::answer{true, {0, 0, 0, 0}, {}}, 16).what == cf::mismatch::value_at_null);
}

TEST_CASE("the calls are the edge cases, then random ones the seed fixes", "[conform]") {
  auto const a = cf::inputs_for(cf::op::qinv, mathc::quat_mode::standard, 50, 7);
  auto const b = cf::inputs_for(cf::op::qinv, mathc::quat_mode::standard, 50, 7);
  auto const other = cf::inputs_for(cf::op::qinv, mathc::quat_mode::standard, 50, 8);
  REQUIRE(a.size() == b.size());
  CHECK(a.size() == 20 + 50);
  for (std::size_t t = 0; t < a.size(); ++t) CHECK(a[t].x == b[t].x);
  CHECK(a.back().x != other.back().x);
  // Signed zeros, a subnormal, and the null element are among the edges.
  CHECK(std::signbit(a[1].x[0]));
  bool subnormal = false;
  for (const auto& c : a) subnormal = subnormal || c.x[0] == std::numeric_limits<double>::denorm_min();
  CHECK(subnormal);
  CHECK(cf::inputs_for(cf::op::hamilton, mathc::quat_mode::standard, 0, 1).size() == 400);
  CHECK(cf::null_calls(cf::op::cqinv, mathc::quat_mode::dual)[0].x[0] == 0);
}
