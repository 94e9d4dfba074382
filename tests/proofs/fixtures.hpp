// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/fixtures.hpp: results built by hand, one of each verdict, so reports are tested without the engine.
#pragma once

#include "proofs/judge/verdict.hpp"

#include <complex>
#include <string>
#include <vector>

namespace mathc::test {

inline proofs::input_value real_input(std::string name, double x) { return {std::move(name), false, {x}, {}}; }
inline proofs::input_value complex_input(std::string name, std::complex<double> z) { return {std::move(name), true, {z}, {}}; }
inline proofs::input_value quat_input(std::string name, double a, double b, double c, double d) {
  return {std::move(name), false, {a, b, c, d}, {}};
}
inline proofs::input_value cquat_input(std::string name, std::vector<std::complex<double>> c) {
  return {std::move(name), true, std::move(c), {}};
}

inline proofs::result make_result(std::string suite, std::string name, std::string statement, proofs::expectation e,
                                  proofs::verdict v) {
  proofs::result r;
  r.suite = std::move(suite);
  r.name = std::move(name);
  r.statement = std::move(statement);
  r.expected = e;
  r.got = v;
  r.trials.run = 1000;
  r.trials.max_error = 4.4e-16;
  r.seconds = 0.01;
  return r;
}

/// Results named ROW.PROPERTY for a classification table: rows p, q and the suite `other`; q.associative
/// unexpectedly refuted, q.right_identity conditional on U3.
inline std::vector<proofs::result> classify_results() {
  using proofs::expectation;
  using proofs::verdict;
  std::vector<proofs::result> rs;
  rs.push_back(make_result("classify", "p.commutative", "U*V == V*U", expectation::fails, verdict::refuted));
  rs.push_back(make_result("classify", "p.associative", "U*(V*S) == (U*V)*S", expectation::holds, verdict::proved));
  rs.push_back(make_result("classify", "q.associative", "A^(B^C) == (A^B)^C", expectation::holds, verdict::refuted));
  rs.push_back(make_result("classify", "q.my_property", "A == A", expectation::holds, verdict::proved));
  auto cond = make_result("classify", "q.right_identity", "U*x0 == U", expectation::fails, verdict::conditional);
  cond.condition = "U3";
  rs.push_back(cond);
  rs.push_back(make_result("other", "bare", "1 == 1", expectation::holds, verdict::numeric));
  return rs;
}

/// cb.transform proved, cb.associative refuted, cb.bogus refuted but expected to hold, cinv.formula conditional,
/// gs.equal_norms proved given a condition, cquat.qinv numeric, cquat.det error.
inline std::vector<proofs::result> sample_results() {
  using proofs::expectation;
  using proofs::verdict;
  std::vector<proofs::result> out;

  out.push_back(make_result("cb", "transform", "U*V == (x0*V)^(U*x0)", expectation::holds, verdict::proved));

  auto assoc = make_result("cb", "associative", "U*(V*S) == (U*V)*S", expectation::fails, verdict::refuted);
  proofs::counterexample c;
  c.inputs = {quat_input("U", 1, 0, 0, 0), quat_input("V", 0, 1, 0, 0), quat_input("S", 0, 1, 0, 0)};
  c.first_found = {quat_input("U", 0.25, -1.5, 3, 7), quat_input("V", 1e-9, 2, 0, 1), quat_input("S", 0, 1, 0, 0)};
  c.difference = {"2", "0", "0", "0"};
  c.exact = true;
  c.replay = "cb.associative:1:0:0:0:0:1:0:0:0:1:0:0";
  assoc.counter = c;
  assoc.residual = {"2*U0*V1*S1"};
  out.push_back(assoc);

  auto bogus = make_result("cb", "bogus", "A*z == k*A", expectation::holds, verdict::refuted);
  proofs::counterexample b;
  b.inputs = {cquat_input("A", {{1, 2}, {0, 0}, {0, -1}, {3, 0}}), complex_input("z", {0, 1}), real_input("k", 2)};
  b.difference = {"-2+i", "0", "0", "0"};
  b.exact = true;
  bogus.counter = b;
  out.push_back(bogus);

  auto formula = make_result("cinv", "formula", "U*cinv(U) == x0", expectation::fails, verdict::conditional);
  formula.condition = "U3";
  formula.residual = {"2*U3*U1/sumsq(U)", "-2*U3*U2/sumsq(U)"};
  out.push_back(formula);

  auto given = make_result("gs", "equal_norms", "A1^X == A2 given sumsq(A1) == sumsq(A2)", expectation::holds,
                           verdict::proved);
  out.push_back(given);

  auto qinv = make_result("cquat", "qinv", "A^qinv(A) == x0", expectation::holds, verdict::numeric);
  qinv.steps.push_back(proofs::step::stopped{"timed out after 10 s"});
  out.push_back(qinv);

  auto det = make_result("cquat", "det", "det(A)/det(A) == 1", expectation::holds, verdict::error);
  det.failure = proofs::failure{proofs::failure::kind::undefined_everywhere, {}, {}};
  det.trials.run = 0;
  det.trials.skipped = 1000;
  det.trials.skip_reason = "division by zero";
  out.push_back(det);
  return out;
}

}  // namespace mathc::test
