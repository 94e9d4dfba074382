// SPDX-License-Identifier: GPL-2.0-or-later
// core/numeric_backend.hpp: the evaluator's numeric backend. An element holds one number per trial (lane) of a
// batch (core/lane_column.hpp: real until some lane is complex), so one walk of the tree evaluates a whole batch; the
// algebra is core/'s, over whole columns of lanes for the products and conjugates, lane by lane for the rest.
// Twin: symbolic/symbolic_backend.hpp.
#pragma once

#include "core/lang/ast.hpp"
#include "core/lang/value.hpp"
#include "core/lang/mode.hpp"
#include "core/lane_column.hpp"
#include "core/quat.hpp"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mathc::num {

class numeric_backend {
 public:
  using element = lane_column;  ///< one entry per lane
  using value = lang::basic_value<element>;
  using quat4 = std::array<element, 4>;

  explicit numeric_backend(Eigen::Index lanes = 1) : lanes_(lanes) {}
  Eigen::Index lanes() const { return lanes_; }

  /// `c` in every lane. The columns are kept and shared (a constant is made at each evaluation of `x0` or a
  /// literal, and a copy is a count), as no column is written once shared (lane_column::set copies first).
  element constant(std::complex<double> c) const;
  /// A literal is its nearest double: Math-c's own semantics, which the exact backends check (docs/verdicts.md).
  element literal(const lang::number& n) const {
    return constant(n.imaginary ? std::complex<double>(0, n.value) : n.value);
  }
  element pi() const { return constant(std::acos(-1.0)); }
  /// The integer every trial holds, when it is the same in all: the numeric semantics, where 1 + 1e-20 is 1, and
  /// a value within 4 ulps of an integer is that integer ((0.1 + 0.2)*10 is 3).
  std::optional<double> as_integer(const element& e) const;

  element add(const element& a, const element& b) const { return a + b; }
  element subtract(const element& a, const element& b) const { return a - b; }
  element multiply(const element& a, const element& b) const { return a * b; }
  element divide(const element& a, const element& b) const;
  element power(const element& a, const element& b, bool complex) const;
  element negate(const element& a) const { return -a; }
  quat4 hamilton(const quat4& a, const quat4& b, bool complex, quat_mode mode) const;
  quat4 cb(const quat4& a, const quat4& b, bool complex, quat_mode mode) const;
  quat4 conj(const quat4& a, bool complex) const;

  // The built-ins (core/lang/builtins.inc), lane by lane, with the arguments lang::computes gives them.
  element cconj(const element& a, bool) const { return conjugate(a); }
  element real(const element& a, bool) const { return element(a.re()); }
  element imag(const element& a, bool) const { return element(a.im_or_zero()); }
  element abs(const element& a, bool) const;
  /// Real kind: a negative lane is a domain error.
  element sqrt(const element& a, bool complex) const;
  element cos(const element& a, bool) const;
  element sin(const element& a, bool) const;
  element unit_v(const element& x, bool complex) const;
  element heronf(const element& a, const element& b, const element& c, bool) const;

  quat4 qinv(const quat4& a, bool complex, quat_mode mode) const;
  quat4 cinv(const quat4& a, bool, quat_mode) const;
  quat4 det(const quat4& a, bool complex, quat_mode) const;
  quat4 unit_v(const quat4& a, bool complex, quat_mode) const;

  element sumsq(const value& v) const;
  element dot(const value& a, const value& b) const;
  /// Each lane by Eigen's FullPivLU: a singular lane is a domain error.
  std::vector<element> inv(const value& square) const;
  element det(const value& square) const;

  /// With finite_only(true) a value with an infinite or NaN element is an error, "overflow": a session's inputs
  /// are finite literals, so such a value is never an answer. Trials leave it off, as a side that is not finite
  /// is an input to skip there.
  void set_finite_only(bool on) { finite_only_ = on; }
  void check_result(const value& v) const;

  /// With mark_undefined(true), a lane where an operation is undefined (what is otherwise a domain error: a
  /// quaternion that is not invertible, a negative radicand) is NaN from there on and marked, and the other lanes
  /// go on: one undefined trial does not make its whole batch be evaluated trial by trial. undefined(t) is the
  /// reason at the first such operation of lane t, or null.
  void mark_undefined(bool on) {
    marking_ = on;
    undefined_.clear();
  }
  const std::string* undefined(Eigen::Index t) const {
    auto const lane = static_cast<std::size_t>(t);
    if (lane >= undefined_.size() || undefined_[lane].empty()) return nullptr;
    return &undefined_[lane];
  }

  /// Lane `t` of a value as a matrix, for printing and for the verdict engine.
  Eigen::MatrixXcd lane(const value& v, Eigen::Index t) const;
  /// A value whose every lane is `m`.
  value broadcast(const Eigen::MatrixXcd& m, bool complex) const;

 private:
  /// Where lanes are marked (mark_undefined), the reasons, one per lane; else null.
  std::vector<std::string>* marks() const { return marking_ ? &undefined_ : nullptr; }

  Eigen::Index lanes_;
  bool finite_only_ = false;
  bool marking_ = false;
  mutable std::vector<std::string> undefined_;  ///< up to the last lane marked
  mutable std::vector<std::pair<std::complex<double>, element>> constants_;  ///< made by constant(), in order
};

}  // namespace mathc::num
