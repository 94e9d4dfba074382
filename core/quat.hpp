// SPDX-License-Identifier: GPL-2.0-or-later
// core/quat.hpp: the numeric quaternion types and the constant x0.
// Twin: symbolic/quat.hpp. Definition: docs/algebra.md.
#pragma once

#include <Eigen/Core>

#include <complex>
#include <string_view>

namespace mathc::num {

using complex = std::complex<double>;

/// A real quaternion `[a b c d]` = a + b i + c j + d k, **scalar first**, as Math-c writes it.
/// Unlike `Eigen::Quaterniond`, whose storage is (x, y, z, w), element 0 is the scalar part.
using quat = Eigen::Vector4d;

/// A complex quaternion `A = Ar + i*Ai`: four complex entries, scalar first.
using cquat = Eigen::Vector4cd;

/// The constant `x0 = [1 0 0 0]`, the identity of `^`.
inline quat x0() { return quat(1, 0, 0, 0); }

/// `Ar` and `Ai` of a complex quaternion, and the complex quaternion `re + i*im`.
inline quat real_part(const cquat& a) { return a.real(); }
inline quat imag_part(const cquat& a) { return a.imag(); }
inline cquat make_cquat(const quat& re, const quat& im) { return re.cast<complex>() + complex(0, 1) * im.cast<complex>(); }

/// A 1x4 or 4x1 matrix as a quaternion; anything else is an error naming `op` and the shape.
quat to_quat(const Eigen::MatrixXd& m, std::string_view op);
cquat to_cquat(const Eigen::MatrixXcd& m, std::string_view op);

}  // namespace mathc::num
