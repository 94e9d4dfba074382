// SPDX-License-Identifier: GPL-2.0-or-later
// core/lane_column.hpp: a column of numbers, one per trial (lane) of a batch, the numeric backend's element. It holds the
// real parts, and the imaginary parts only once some lane has one: the trials of an identity without complex
// inputs then do real arithmetic, a quarter of the multiplications of complex lanes.
#pragma once

#include <Eigen/Core>

#include <complex>
#include <utility>

namespace mathc::num {

class lane_column {
 public:
  using complex = std::complex<double>;

  lane_column() = default;
  /// `n` real zeros.
  explicit lane_column(Eigen::Index n) : re_(Eigen::ArrayXd::Zero(n)) {}
  explicit lane_column(Eigen::ArrayXd re) : re_(std::move(re)) {}
  /// Complex lanes; an empty `im` means every lane is real.
  lane_column(Eigen::ArrayXd re, Eigen::ArrayXd im) : re_(std::move(re)), im_(std::move(im)) {}

  static lane_column constant(Eigen::Index n, complex c) {
    if (c.imag() == 0) return lane_column(Eigen::ArrayXd::Constant(n, c.real()));
    return {Eigen::ArrayXd::Constant(n, c.real()), Eigen::ArrayXd::Constant(n, c.imag())};
  }
  /// Complex numbers as lanes, real ones when no imaginary part is non-zero.
  static lane_column of(const Eigen::ArrayXcd& z) {
    if ((z.imag() == 0).all()) return lane_column(Eigen::ArrayXd(z.real()));
    return {z.real(), z.imag()};
  }

  Eigen::Index size() const { return re_.size(); }
  bool is_real() const { return im_.size() == 0; }
  const Eigen::ArrayXd& re() const { return re_; }
  /// The imaginary parts; only for lanes that are not real.
  const Eigen::ArrayXd& im() const { return im_; }
  /// The imaginary parts, zeros where is_real().
  Eigen::ArrayXd im_or_zero() const { return is_real() ? Eigen::ArrayXd::Zero(size()) : im_; }

  complex operator()(Eigen::Index t) const { return {re_(t), is_real() ? 0.0 : im_(t)}; }
  void set(Eigen::Index t, complex z) {
    re_(t) = z.real();
    if (is_real() && z.imag() == 0) return;
    if (is_real()) im_ = Eigen::ArrayXd::Zero(size());
    im_(t) = z.imag();
  }
  Eigen::ArrayXcd to_complex() const {
    Eigen::ArrayXcd z(size());
    z.real() = re_;
    z.imag() = im_or_zero();
    return z;
  }

 private:
  Eigen::ArrayXd re_;
  Eigen::ArrayXd im_;
};

inline lane_column operator-(const lane_column& a) { return a.is_real() ? lane_column(-a.re()) : lane_column(-a.re(), -a.im()); }

inline lane_column operator+(const lane_column& a, const lane_column& b) {
  if (a.is_real() && b.is_real()) return lane_column(a.re() + b.re());
  if (a.is_real()) return {a.re() + b.re(), b.im()};
  if (b.is_real()) return {a.re() + b.re(), a.im()};
  return {a.re() + b.re(), a.im() + b.im()};
}

inline lane_column operator-(const lane_column& a, const lane_column& b) {
  if (a.is_real() && b.is_real()) return lane_column(a.re() - b.re());
  if (a.is_real()) return {a.re() - b.re(), -b.im()};
  if (b.is_real()) return {a.re() - b.re(), a.im()};
  return {a.re() - b.re(), a.im() - b.im()};
}

/// The product as complex lanes compute it, (ar br - ai bi) + i (ar bi + ai br), with the terms a real factor
/// makes zero left out.
inline lane_column operator*(const lane_column& a, const lane_column& b) {
  if (a.is_real() && b.is_real()) return lane_column(a.re() * b.re());
  if (a.is_real()) return {a.re() * b.re(), a.re() * b.im()};
  if (b.is_real()) return {a.re() * b.re(), a.im() * b.re()};
  return {a.re() * b.re() - a.im() * b.im(), a.re() * b.im() + a.im() * b.re()};
}

/// `|z|^2` of each lane.
inline Eigen::ArrayXd abs2(const lane_column& a) {
  if (a.is_real()) return a.re().square();
  return a.re().square() + a.im().square();
}

inline lane_column conjugate(const lane_column& a) { return a.is_real() ? a : lane_column(a.re(), -a.im()); }

}  // namespace mathc::num
