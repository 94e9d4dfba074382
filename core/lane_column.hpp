// SPDX-License-Identifier: GPL-2.0-or-later
// core/lane_column.hpp: a column of numbers, one per trial (lane) of a batch, the numeric backend's element. It
// holds the real parts, and the imaginary parts only once some lane has one: the trials of an identity without complex
// inputs then do real arithmetic, a quarter of the multiplications of complex lanes.
#pragma once

#include <Eigen/Core>

#include <complex>
#include <memory>
#include <utility>

namespace mathc::num {

/// The parts are shared between copies, and a copy is a count: the evaluator copies a value at every use of a name
/// and every operand of a product, which for a batch was an allocation and 2 KB copied each. Only set() writes,
/// and it copies a part first when another column shares it.
class lane_column {
 public:
  using complex = std::complex<double>;

  lane_column() = default;
  /// `n` real zeros.
  explicit lane_column(Eigen::Index n) : re_(share(Eigen::ArrayXd::Zero(n))) {}
  explicit lane_column(Eigen::ArrayXd re) : re_(share(std::move(re))) {}
  /// Complex lanes; an empty `im` means every lane is real.
  lane_column(Eigen::ArrayXd re, Eigen::ArrayXd im)
      : re_(share(std::move(re))), im_(im.size() ? share(std::move(im)) : nullptr) {}

  static lane_column constant(Eigen::Index n, complex c) {
    if (c.imag() == 0) return lane_column(Eigen::ArrayXd::Constant(n, c.real()));
    return {Eigen::ArrayXd::Constant(n, c.real()), Eigen::ArrayXd::Constant(n, c.imag())};
  }
  /// Complex numbers as lanes, real ones when no imaginary part is non-zero.
  static lane_column of(const Eigen::ArrayXcd& z) {
    if ((z.imag() == 0).all()) return lane_column(Eigen::ArrayXd(z.real()));
    return {z.real(), z.imag()};
  }
  /// `re` new, with the imaginary parts of `like` (shared, not copied).
  static lane_column with_imaginary_of(Eigen::ArrayXd re, const lane_column& like) {
    lane_column out(std::move(re));
    out.im_ = like.im_;
    return out;
  }

  Eigen::Index size() const { return re_ ? re_->size() : 0; }
  bool is_real() const { return !im_; }
  const Eigen::ArrayXd& re() const { return re_ ? *re_ : empty(); }
  /// The imaginary parts; only for lanes that are not real.
  const Eigen::ArrayXd& im() const { return im_ ? *im_ : empty(); }
  /// The imaginary parts, zeros where is_real().
  Eigen::ArrayXd im_or_zero() const { return is_real() ? Eigen::ArrayXd::Zero(size()) : *im_; }

  complex operator()(Eigen::Index t) const { return {(*re_)(t), is_real() ? 0.0 : (*im_)(t)}; }
  void set(Eigen::Index t, complex z) {
    own(re_)(t) = z.real();
    if (is_real() && z.imag() == 0) return;
    if (is_real()) im_ = share(Eigen::ArrayXd::Zero(size()));
    own(im_)(t) = z.imag();
  }
  Eigen::ArrayXcd to_complex() const {
    Eigen::ArrayXcd z(size());
    z.real() = re();
    z.imag() = im_or_zero();
    return z;
  }

 private:
  using part = std::shared_ptr<Eigen::ArrayXd>;
  static part share(Eigen::ArrayXd a) { return std::make_shared<Eigen::ArrayXd>(std::move(a)); }
  static const Eigen::ArrayXd& empty() {
    static const Eigen::ArrayXd none;
    return none;
  }
  /// `p`'s array, copied first if another column shares it.
  static Eigen::ArrayXd& own(part& p) {
    if (p.use_count() > 1) p = share(*p);
    return *p;
  }

  part re_;
  part im_;  ///< null: every lane is real
};

inline lane_column operator-(const lane_column& a) {
  return a.is_real() ? lane_column(-a.re()) : lane_column(-a.re(), -a.im());
}

inline lane_column operator+(const lane_column& a, const lane_column& b) {
  if (a.is_real() && b.is_real()) return lane_column(a.re() + b.re());
  if (a.is_real()) return lane_column::with_imaginary_of(a.re() + b.re(), b);
  if (b.is_real()) return lane_column::with_imaginary_of(a.re() + b.re(), a);
  return {a.re() + b.re(), a.im() + b.im()};
}

inline lane_column operator-(const lane_column& a, const lane_column& b) {
  if (a.is_real() && b.is_real()) return lane_column(a.re() - b.re());
  if (a.is_real()) return {a.re() - b.re(), -b.im()};
  if (b.is_real()) return lane_column::with_imaginary_of(a.re() - b.re(), a);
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
