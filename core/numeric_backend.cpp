// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/numeric_backend.hpp"

#include "core/cb.hpp"
#include "core/complexify.hpp"
#include "core/det.hpp"
#include "core/external.hpp"
#include "core/lang/backend.hpp"
#include "core/lang/error.hpp"
#include "core/format.hpp"
#include "core/hamilton.hpp"
#include "core/inverse.hpp"
#include "core/norm.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

namespace mathc::num {
namespace {

using num::complex;

num::cquat lane_of(const numeric_backend::quat4& q, Eigen::Index t) { return num::cquat(q[0](t), q[1](t), q[2](t), q[3](t)); }
num::quat real_lane_of(const numeric_backend::quat4& q, Eigen::Index t) { return lane_of(q, t).real(); }

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// Notes in `marks` that lane `t` is undefined for `why`, unless an earlier operation did.
void mark(std::vector<std::string>& marks, Eigen::Index t, const std::string& why) {
  auto const lane = static_cast<std::size_t>(t);
  if (marks.size() <= lane) marks.resize(lane + 1);  // grown at a mark: most batches have none
  std::string& m = marks[lane];
  if (m.empty()) m = why;
}

/// `f(t)`; with `marks`, a domain error there is NaN (`undefined`), and the lane marked.
template <class T, class F>
T guarded(std::vector<std::string>* marks, Eigen::Index t, const T& undefined, F& f) {
  if (!marks) return f(t);
  try {
    return f(t);
  } catch (const error& e) {
    if (e.kind() != error_kind::domain) throw;
    mark(*marks, t, e.what());
    return undefined;
  }
}

/// What an undefined lane holds: NaN, and a NaN imaginary part only in the complex kind, so that undefined lanes
/// leave real ones real.
complex undefined_value(bool complex_kind) { return {nan, complex_kind ? nan : 0.0}; }

/// Applies `f(t) -> cquat` to every lane.
template <class F>
numeric_backend::quat4 per_lane(Eigen::Index lanes, std::vector<std::string>* marks, bool complex_kind, F f) {
  numeric_backend::quat4 out;
  for (auto& e : out) e = lane_column(lanes);
  num::cquat const undefined = num::cquat::Constant(undefined_value(complex_kind));
  for (Eigen::Index t = 0; t < lanes; ++t) {
    num::cquat const r = guarded(marks, t, undefined, f);
    for (int k = 0; k < 4; ++k) out[k].set(t, r[k]);
  }
  return out;
}

/// Applies `f(t) -> complex` to every lane.
template <class F>
numeric_backend::element per_lane_scalar(Eigen::Index lanes, std::vector<std::string>* marks, bool complex_kind,
                                         F f) {
  numeric_backend::element out(lanes);
  for (Eigen::Index t = 0; t < lanes; ++t) out.set(t, guarded(marks, t, undefined_value(complex_kind), f));
  return out;
}

/// `f` of each lane's complex value, for the functions whose complex rounding is the standard library's.
template <class F>
numeric_backend::element each_complex(const numeric_backend::element& a, F f) {
  return lane_column::of(a.to_complex().unaryExpr(f));
}

num::cquat complexified(const num::quat& q) { return q.cast<complex>(); }

/// Four columns of lanes read in place, one per component: what core's component formulas take as a quaternion.
struct columns {
  std::array<const Eigen::ArrayXd*, 4> part;
  const Eigen::ArrayXd& operator[](int k) const { return *part[static_cast<std::size_t>(k)]; }
};
columns real_parts(const numeric_backend::quat4& q) { return {{&q[0].re(), &q[1].re(), &q[2].re(), &q[3].re()}}; }
/// The imaginary parts, `zeros` for a component whose lanes are real.
columns imaginary_parts(const numeric_backend::quat4& q, const Eigen::ArrayXd& zeros) {
  columns c;
  for (std::size_t k = 0; k < 4; ++k) c.part[k] = q[k].is_real() ? &zeros : &q[k].im();
  return c;
}
bool is_real(const numeric_backend::quat4& q) {
  return std::all_of(q.begin(), q.end(), [](const lane_column& e) { return e.is_real(); });
}
using real4 = std::array<Eigen::ArrayXd, 4>;
numeric_backend::quat4 as_quat4(real4 re) {
  return {lane_column(std::move(re[0])), lane_column(std::move(re[1])), lane_column(std::move(re[2])),
          lane_column(std::move(re[3]))};
}
numeric_backend::quat4 as_quat4(real4 re, real4 im) {
  numeric_backend::quat4 out;
  for (std::size_t k = 0; k < 4; ++k) out[k] = lane_column(std::move(re[k]), std::move(im[k]));
  return out;
}

/// A bilinear product of quaternions (`components`: core's hamilton_components or cb_components) over whole
/// columns of lanes: of the real parts in the real kind, by the mode's rule (core/complexify.hpp) in the complex
/// kind. Real lanes stay real.
template <class Components>
numeric_backend::quat4 bilinear(Components components, const numeric_backend::quat4& a,
                                const numeric_backend::quat4& b, bool complex_kind, quat_mode mode) {
  if (!complex_kind || (is_real(a) && is_real(b))) return as_quat4(components(real_parts(a), real_parts(b)));
  // Zeros stand in for the imaginary parts of real components; none are made where every component is complex.
  bool const mixed = std::any_of(a.begin(), a.end(), [](const lane_column& e) { return e.is_real(); }) ||
                     std::any_of(b.begin(), b.end(), [](const lane_column& e) { return e.is_real(); });
  Eigen::ArrayXd const zeros = mixed ? Eigen::ArrayXd::Zero(a[0].size()) : Eigen::ArrayXd();
  auto [re, im] = complexify_parts(components, real_parts(a), imaginary_parts(a, zeros), real_parts(b),
                                   imaginary_parts(b, zeros), mode);
  return as_quat4(std::move(re), std::move(im));
}

/// The lanes of four elements as the external operators take them: 4 real parts a lane, or 8 (the real parts,
/// then the imaginary parts).
std::vector<double> packed(const std::array<numeric_backend::element, 4>& q, Eigen::Index lanes, int width) {
  std::vector<double> x(static_cast<std::size_t>(lanes * width));
  for (Eigen::Index t = 0; t < lanes; ++t)
    for (int k = 0; k < 4; ++k) {
      x[t * width + k] = q[k].re()(t);
      if (width == 8) x[t * width + 4 + k] = q[k](t).imag();
    }
  return x;
}

/// The external operator `name` on the lanes of `a` (and `b`), its results `result_width` doubles a lane;
/// nullopt where none of that name is set. A lane it says is undefined is a domain error, as core/'s are.
std::optional<std::vector<double>> external_call(const char* name, quat_mode mode, Eigen::Index lanes,
                                                 std::vector<std::string>* marks, int width, int result_width,
                                                 const numeric_backend::quat4& a,
                                                 const numeric_backend::quat4* b = nullptr) {
  const external_operators* ops = external();
  if (!ops || !ops->provides(name)) return std::nullopt;
  std::vector<double> const x = packed(a, lanes, width), y = b ? packed(*b, lanes, width) : std::vector<double>{};
  std::vector<double> r(static_cast<std::size_t>(lanes * result_width));
  std::vector<int> status(static_cast<std::size_t>(lanes), 0);
  ops->evaluate(name, mode, static_cast<std::size_t>(lanes), x.data(), b ? y.data() : nullptr, r.data(), status.data());
  std::string const why = std::string(name) + ": undefined here, says the implementation";
  for (Eigen::Index t = 0; t < lanes; ++t) {
    if (status[static_cast<std::size_t>(t)] == 0) continue;
    if (!marks) throw error(why, error_kind::domain);
    mark(*marks, t, why);
    std::fill_n(r.begin() + t * result_width, result_width, nan);
  }
  return r;
}

/// Results of width 4 or 8 as four elements.
numeric_backend::quat4 unpacked(const std::vector<double>& r, Eigen::Index lanes, int width) {
  numeric_backend::quat4 out;
  for (auto& e : out) e = lane_column(lanes);
  for (Eigen::Index t = 0; t < lanes; ++t)
    for (int k = 0; k < 4; ++k) out[k].set(t, complex(r[t * width + k], width == 8 ? r[t * width + 4 + k] : 0.0));
  return out;
}

/// A quaternion operator of one argument or two (`b`) by the external operators: `real_name` for real
/// quaternions, `complex_name` for complex ones (null: none).
std::optional<numeric_backend::quat4> external_product(const char* real_name, const char* complex_name,
                                                       bool complex_kind, quat_mode mode, Eigen::Index lanes,
                                                       std::vector<std::string>* marks,
                                                       const numeric_backend::quat4& a,
                                                       const numeric_backend::quat4* b) {
  const char* name = complex_kind ? complex_name : real_name;
  if (!name) return std::nullopt;
  int const width = complex_kind ? 8 : 4;
  auto const r = external_call(name, mode, lanes, marks, width, width, a, b);
  if (!r) return std::nullopt;
  return unpacked(*r, lanes, width);
}

}  // namespace

numeric_backend::element numeric_backend::constant(std::complex<double> c) const {
  // The same bits, not the same value: -0.0 is kept apart from 0.0 (1/x tells them apart), and NaN is found.
  auto const same = [&](const std::complex<double>& k) { return std::memcmp(&k, &c, sizeof c) == 0; };
  for (const auto& [k, column] : constants_)
    if (same(k)) return column;
  if (constants_.size() >= 16) constants_.clear();  // a few are used again and again (x0's 1 and 0); not every broadcast
  constants_.emplace_back(c, element::constant(lanes_, c));
  return constants_.back().second;
}

std::optional<double> numeric_backend::as_integer(const element& e) const {
  if (e.size() == 0 || !(e.re() == e.re()(0)).all() || (!e.is_real() && !(e.im() == e.im()(0)).all()))
    return std::nullopt;
  complex const k = e(0);
  // Within 4 units in the last place of an integer, the value is taken for it: the rounding of a constant that is
  // one exactly, (0.1 + 0.2)*10 or sqrt(3)^2. The exact evaluation, which verdicts rest on, decides for itself.
  double const nearest = std::nearbyint(k.real());
  if (k.imag() != 0 || std::abs(k.real() - nearest) > 4 * std::numeric_limits<double>::epsilon() * std::abs(nearest))
    throw error(num::format_number(k) + " is not an integer");
  return nearest;
}

numeric_backend::element numeric_backend::divide(const element& a, const element& b) const {
  Eigen::Array<bool, Eigen::Dynamic, 1> const zero =
      b.is_real() ? (b.re() == 0).eval() : (b.re() == 0 && b.im() == 0).eval();
  if (zero.any() && !marks()) throw error("division by zero", error_kind::domain);
  element out = a.is_real() && b.is_real() ? element(a.re() / b.re()) : element::of(a.to_complex() / b.to_complex());
  for (Eigen::Index t = 0; t < lanes_; ++t)
    if (zero(t)) mark(*marks(), t, "division by zero"), out.set(t, undefined_value(!out.is_real()));
  return out;
}

numeric_backend::element numeric_backend::power(const element& a, const element& b, bool complex_kind) const {
  return per_lane_scalar(lanes_, marks(), complex_kind, [&](Eigen::Index t) -> complex {
    complex const x = a(t), y = b(t);
    if (complex_kind) return std::pow(x, y);
    double const base = x.real(), exponent = y.real();
    if (base < 0 && std::floor(exponent) != exponent)
      throw error("^: " + num::format_number(base) + "^" + num::format_number(exponent) +
                      " has no real value (a complex operand gives the complex one)",
                  error_kind::domain);
    if (base == 0 && exponent < 0) throw error("division by zero", error_kind::domain);
    return std::pow(base, exponent);
  });
}

numeric_backend::element numeric_backend::sqrt(const element& a, bool complex_kind) const {
  if (complex_kind) return each_complex(a, [](complex z) { return std::sqrt(z); });
  return per_lane_scalar(lanes_, marks(), false, [&](Eigen::Index t) -> complex {
    double const x = a.re()(t);
    if (x < 0)
      throw error("sqrt: " + num::format_number(x) + " is negative (a complex argument gives the complex root)",
                  error_kind::domain);
    return std::sqrt(x);
  });
}

numeric_backend::quat4 numeric_backend::hamilton(const quat4& a, const quat4& b, bool complex_kind,
                                                 quat_mode mode) const {
  if (auto r = external_product("hamilton", "chamilton", complex_kind, mode, lanes_, marks(), a, &b)) return *r;
  return bilinear([](const columns& u, const columns& v) { return hamilton_components<Eigen::ArrayXd>(u, v); }, a,
                  b, complex_kind, mode);
}

numeric_backend::quat4 numeric_backend::cb(const quat4& a, const quat4& b, bool complex_kind, quat_mode mode) const {
  if (auto r = external_product("cb", "ccb", complex_kind, mode, lanes_, marks(), a, &b)) return *r;
  return bilinear([](const columns& u, const columns& v) { return cb_components<Eigen::ArrayXd>(u, v); }, a, b,
                  complex_kind, mode);
}

numeric_backend::quat4 numeric_backend::conj(const quat4& a, bool complex_kind) const {
  if (auto r = external_product("conj", nullptr, complex_kind, quat_mode::standard, lanes_, marks(), a, nullptr)) return *r;
  // Linear, so core's formula applies to whole columns: the scalar part is shared, the others negated. The real
  // kind takes the real parts.
  if (complex_kind || is_real(a)) return conj_components<lane_column>(a);
  return conj_components<lane_column>(numeric_backend::quat4{lane_column(a[0].re()), lane_column(a[1].re()),
                                                             lane_column(a[2].re()), lane_column(a[3].re())});
}

numeric_backend::quat4 numeric_backend::qinv(const quat4& a, bool complex_kind, quat_mode mode) const {
  if (auto r = external_product("qinv", "cqinv", complex_kind, mode, lanes_, marks(), a, nullptr)) return *r;
  return per_lane(lanes_, marks(), complex_kind, [&](Eigen::Index t) {
    if (complex_kind) return num::qinv(lane_of(a, t), mode);
    return complexified(num::qinv(real_lane_of(a, t)));
  });
}

numeric_backend::quat4 numeric_backend::cinv(const quat4& a, bool, quat_mode) const {
  if (auto r = external_product("cinv", nullptr, false, quat_mode::standard, lanes_, marks(), a, nullptr)) return *r;
  return per_lane(lanes_, marks(), false,
                  [&](Eigen::Index t) { return complexified(num::cinv(real_lane_of(a, t))); });
}

numeric_backend::quat4 numeric_backend::det(const quat4& a, bool complex_kind, quat_mode) const {
  if (complex_kind)
    if (auto r = external_call("det", quat_mode::standard, lanes_, marks(), 8, 4, a)) return unpacked(*r, lanes_, 4);
  return per_lane(lanes_, marks(), false, [&](Eigen::Index t) {
    num::cquat q = lane_of(a, t);
    if (!complex_kind) q = q.real().cast<complex>();
    return complexified(num::det(q));
  });
}

numeric_backend::quat4 numeric_backend::unit_v(const quat4& a, bool complex_kind, quat_mode) const {
  if (auto r = external_product("unitV", nullptr, complex_kind, quat_mode::standard, lanes_, marks(), a, nullptr)) return *r;
  return per_lane(lanes_, marks(), complex_kind, [&](Eigen::Index t) {
    if (complex_kind) return num::unit_v(lane_of(a, t));
    return complexified(num::unit_v(real_lane_of(a, t)));
  });
}

numeric_backend::element numeric_backend::sumsq(const value& v) const {
  if (v.is_quat() && !v.complex)
    if (auto r = external_call("sumsq", quat_mode::standard, lanes_, marks(), 4, 1, {v.elements[0], v.elements[1], v.elements[2], v.elements[3]}))
      return element(Eigen::Map<const Eigen::ArrayXd>(r->data(), lanes_));
  Eigen::ArrayXd sum = Eigen::ArrayXd::Zero(lanes_);
  for (const auto& e : v.elements) sum += abs2(e);
  return element(std::move(sum));
}

numeric_backend::element numeric_backend::dot(const value& a, const value& b) const {
  if (a.is_quat() && b.is_quat() && !a.complex && !b.complex) {
    quat4 const u{a.elements[0], a.elements[1], a.elements[2], a.elements[3]};
    quat4 const v{b.elements[0], b.elements[1], b.elements[2], b.elements[3]};
    if (auto r = external_call("dot", quat_mode::standard, lanes_, marks(), 4, 1, u, &v))
      return element(Eigen::Map<const Eigen::ArrayXd>(r->data(), lanes_));
  }
  element sum = constant(0);
  for (std::size_t k = 0; k < a.size(); ++k)
    sum = sum + conjugate(a.elements[k]) * b.elements[k];  // Octave conjugates the left side
  return sum;
}

numeric_backend::element numeric_backend::abs(const element& a, bool) const {
  if (a.is_real()) return element(a.re().abs());
  return element(Eigen::ArrayXd(a.to_complex().abs()));
}

// std::cos and std::sin lane by lane, as the complex lanes had them, not Eigen's vectorized approximations.
numeric_backend::element numeric_backend::cos(const element& a, bool) const {
  if (a.is_real()) return element(a.re().unaryExpr([](double x) { return std::cos(x); }));
  return each_complex(a, [](complex z) { return std::cos(z); });
}

numeric_backend::element numeric_backend::sin(const element& a, bool) const {
  if (a.is_real()) return element(a.re().unaryExpr([](double x) { return std::sin(x); }));
  return each_complex(a, [](complex z) { return std::sin(z); });
}

numeric_backend::element numeric_backend::unit_v(const element& x, bool complex_kind) const {
  return per_lane_scalar(lanes_, marks(), complex_kind, [&](Eigen::Index t) -> complex {
    return complex_kind ? num::unit_v(x(t)) : complex(num::unit_v(x.re()(t)));
  });
}

numeric_backend::element numeric_backend::heronf(const element& a, const element& b, const element& c,
                                                 bool) const {
  return per_lane_scalar(lanes_, marks(), false, [&](Eigen::Index t) -> complex {
    return num::heronf(a.re()(t), b.re()(t), c.re()(t));
  });
}

std::vector<numeric_backend::element> numeric_backend::inv(const value& square) const {
  std::vector<element> out(square.size(), element(lanes_));
  for (Eigen::Index t = 0; t < lanes_; ++t) {
    Eigen::FullPivLU<Eigen::MatrixXcd> const lu(lane(square, t));
    if (!lu.isInvertible()) {
      std::string const why = "inv: the " + lang::shape_of(square) + " matrix is singular";
      if (!marks()) throw error(why, error_kind::domain);
      mark(*marks(), t, why);
      for (auto& e : out) e.set(t, undefined_value(!square.elements[0].is_real()));
      continue;
    }
    Eigen::MatrixXcd const m = lu.inverse();
    for (Eigen::Index k = 0; k < m.size(); ++k) out[k].set(t, m.data()[k]);
  }
  return out;
}

void numeric_backend::check_result(const value& v) const {
  if (!finite_only_) return;
  for (const auto& e : v.elements)
    if (!e.re().isFinite().all() || (!e.is_real() && !e.im().isFinite().all()))
      throw error("overflow: a value beyond the range of double (about 1.8e308)");
}

numeric_backend::element numeric_backend::det(const value& square) const {
  return per_lane_scalar(lanes_, marks(), true, [&](Eigen::Index t) { return lane(square, t).determinant(); });
}

Eigen::MatrixXcd numeric_backend::lane(const value& v, Eigen::Index t) const {
  Eigen::MatrixXcd m(v.rows, v.cols);
  for (std::size_t k = 0; k < v.size(); ++k) m.data()[k] = v.elements[k](t);
  return m;
}

numeric_backend::value numeric_backend::broadcast(const Eigen::MatrixXcd& m, bool complex_kind) const {
  value v;
  v.rows = m.rows();
  v.cols = m.cols();
  v.complex = complex_kind;
  for (Eigen::Index k = 0; k < m.size(); ++k) v.elements.push_back(constant(m.data()[k]));
  return v;
}

}  // namespace mathc::num

static_assert(mathc::lang::backend<mathc::num::numeric_backend>);
