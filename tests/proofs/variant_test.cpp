// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/variant_test.cpp: identities over user functions (`load` in a suite) and under a variant's
// rebindings, decided by the engine: trials, the exact check and the symbolic proof all see them.
#include "core/lang/definitions.hpp"
#include "core/lang/diagnostic.hpp"
#include "proofs/run/runner.hpp"
#include "proofs/identity/select.hpp"

#include "tests/support/error_matchers.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <memory>

using namespace mathc;
using namespace mathc::proofs;

namespace {

namespace fs = std::filesystem;

/// A fresh directory for the files of one test.
fs::path scratch(const std::string& name) {
  fs::path const dir = fs::temp_directory_path() / ("mathc_variant_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

suite make_suite(const std::string& path, const std::string& text) {
  return parse_suite(std::make_shared<lang::source_file>(lang::source_file{path, text}));
}

std::shared_ptr<const lang::definitions> variant(const std::string& text) {
  auto const file = std::make_shared<const lang::source_file>(lang::source_file{"v.variant", text});
  return std::make_shared<const lang::definitions>(lang::parse_definitions(file, lang::definitions_kind::variant));
}

result decide_named(const suite& s, const std::string& name) {
  run_options options;
  options.trials = 200;
  for (const auto& id : s.identities)
    if (id.name == name) return decide(id, options);
  FAIL("no identity " << name);
  return {};
}

const char* const cbflip =
    "// the CB product with its last sign flipped, written out\n"
    "function W = cbflip(U, V)\n"
    "  W = [V(0) -V(1) -V(2) -V(3)] ^ [U(0) U(1) U(2) U(3)];\n"
    "end\n"
    "function [P, Q] = both(U, V)\n"
    "  P = U*V;\n"
    "  Q = cbflip(U, V);\n"
    "end\n";

}  // namespace

TEST_CASE("a suite loads functions, and its identities over them are decided", "[proofs][variant][load]") {
  fs::path const dir = scratch("load");
  write(dir / "lib.m", cbflip);
  std::string const path = write(dir / "s.mcv",
                                 "suite s\nload lib.m\nvars U V : quat\n"
                                 "holds flip_written_out: cbflip(U, V) == [V(0) -V(1) -V(2) -V(3)] ^ U\n"
                                 "fails flip_is_cb: cbflip(U, V) == U*V\n"
                                 "holds flip_reversed: cbflip(x0, V) == [V(0) -V(1) -V(2) -V(3)]\n");
  loaded_suites const loaded = load_suites({path});
  REQUIRE(loaded.errors.empty());
  const suite& s = loaded.suites.at(0);
  result const written = decide_named(s, "flip_written_out");
  CHECK(written.got == verdict::proved);
  CHECK(written.trials.run == 200);
  result const cb = decide_named(s, "flip_is_cb");
  // cbflip and * differ in the signs of U3 and V3, so they differ wherever both are not 0: refuted.
  CHECK(cb.got == verdict::refuted);
  REQUIRE(cb.counter);
  CHECK(cb.counter->exact);
  CHECK(decide_named(s, "flip_reversed").got == verdict::proved);

  SECTION("the runner's forked proofs see them too") {
    std::vector<const identity*> ids;
    for (const auto& id : s.identities) ids.push_back(&id);
    run_options options;
    options.trials = 100;
    options.jobs = 2;
    std::vector<result> const rs = run(ids, options);
    CHECK(rs[0].got == verdict::proved);
    CHECK(rs[1].got == verdict::refuted);
    CHECK(rs[2].got == verdict::proved);
  }
}

TEST_CASE("a bad load names the file, line and column", "[proofs][variant][load]") {
  fs::path const dir = scratch("bad_load");
  write(dir / "bad.m", "function y = f(x)\n  y = x +;\nend\n");
  std::string const missing = write(dir / "missing.mcv", "suite m\nload nowhere.m\n");
  std::string const bad = write(dir / "bad.mcv", "suite b\nload bad.m\n");
  std::string const clash = write(dir / "clash.mcv", "suite c\nload bad2.m\nload bad3.m\n");
  write(dir / "bad2.m", "function y = f(x)\n  y = x;\nend\n");
  write(dir / "bad3.m", "// again\nfunction y = f(x)\n  y = x;\nend\n");
  loaded_suites const loaded = load_suites({missing, bad, clash});
  REQUIRE(loaded.errors.size() == 3);
  CHECK(lang::render(loaded.errors[0].diagnostic).rfind(missing + ":2:6: error: cannot read '" + (dir / "nowhere.m").string() + "'", 0) == 0);
  CHECK(lang::render(loaded.errors[1].diagnostic).rfind((dir / "bad.m").string() + ":2:10: error: expected an expression, got ';'", 0) == 0);
  CHECK(lang::render(loaded.errors[2].diagnostic).rfind((dir / "bad3.m").string() + ":2:14: error: redefining 'f' (first defined at " +
                                            (dir / "bad2.m").string() + ":1:1)",
                                        0) == 0);
}

TEST_CASE("a variant's rebindings are in force for trials, exact checks and proofs", "[proofs][variant]") {
  auto const text =
      "suite inverse\nvars U : quat\n"
      "fails cinv_right: U*cinv(U) == x0\n"
      "holds cinv_right_planar: U*cinv(U) == x0  given U(3) == 0\n"
      "fails prose_is_formula: cinv(U) == U/sumsq(U)\n"
      "fails x0_conjugates: x0*U == U°\n";
  suite standard = make_suite("inverse.mcv", text);
  suite prose = make_suite("inverse.mcv", text);
  add_definitions(prose, variant("variant cinv_prose\nrebind cinv(U) = U / sumsq(U)\n"));

  CHECK(decide_named(standard, "cinv_right").got == verdict::conditional);
  CHECK(decide_named(prose, "cinv_right").got == verdict::proved);
  CHECK(decide_named(prose, "cinv_right_planar").got == verdict::proved);
  CHECK(decide_named(standard, "prose_is_formula").got == verdict::conditional);
  CHECK(decide_named(prose, "prose_is_formula").got == verdict::proved);

  SECTION("an operator rebinding reaches every use, x0*V included") {
    suite flipped = make_suite("inverse.mcv", text);
    add_definitions(flipped, variant("variant flip\nrebind U * V = [V(0) -V(1) -V(2) -V(3)] ^ [U(0) U(1) U(2) U(3)]\n"));
    // Under the flipped product x0*V is V°: [v0 -v1 -v2 -v3] ^ x0. The standard x0*V keeps the sign of v3.
    CHECK(decide_named(flipped, "x0_conjugates").got == verdict::proved);
    CHECK(decide_named(standard, "x0_conjugates").got == verdict::conditional);
  }
  SECTION("a dual-mode rebinding leaves the default mode alone") {
    auto const dual = "suite cq\nvars A : cquat\nmode default\nholds qinv_formula: qinv(A) == qinv(det(A))^(imag(A)° - 1i*real(A)°)\n"
                      "mode dual\nholds dual_qinv_left: qinv(A)^A == x0\n";
    suite s = make_suite("cq.mcv", dual);
    add_definitions(s, variant("variant dq\nrebind dual qinv(A : cquat) = real(A)° - 1i*(real(A)°^imag(A)^real(A)°)\n"));
    CHECK(decide_named(s, "qinv_formula").got == verdict::proved);
    // An inverse only on the unit sphere of Ar: the condition is that sphere (a constant term, not definite).
    result const r = decide_named(s, "dual_qinv_left");
    CHECK(r.got == verdict::conditional);
    CHECK(r.condition == std::optional<std::string>("Ar0^2+Ar1^2+Ar2^2+Ar3^2-1"));
  }
  SECTION("a function of a variant clashing with a suite's is an error") {
    suite s = make_suite("s.mcv", "suite s\nvars U : quat\nholds t: U == U\n");
    add_definitions(s, variant("variant a\nfunction y = f(x)\ny = x;\nend\n"));
    CHECK_THROWS_MATCHES(add_definitions(s, variant("variant a\n\nfunction y = f(x)\ny = 2*x;\nend\n")), mathc::error,
                         mathc::test::is_error(mathc::error_kind::syntax));
  }
}
