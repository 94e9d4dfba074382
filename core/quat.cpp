// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/quat.hpp"

#include "core/lang/error.hpp"

#include <string>

namespace mathc::num {
namespace {

template <class Matrix>
void require_4_vector(const Matrix& m, std::string_view op) {
  bool const is_quat = (m.rows() == 1 && m.cols() == 4) || (m.rows() == 4 && m.cols() == 1);
  if (!is_quat)
    throw error(std::string(op) + ": expected a quaternion (1x4 or 4x1), got " + std::to_string(m.rows()) + "x" +
                std::to_string(m.cols()));
}

}  // namespace

quat to_quat(const Eigen::MatrixXd& m, std::string_view op) {
  require_4_vector(m, op);
  return Eigen::Map<const quat>(m.data());
}

cquat to_cquat(const Eigen::MatrixXcd& m, std::string_view op) {
  require_4_vector(m, op);
  return Eigen::Map<const cquat>(m.data());
}

}  // namespace mathc::num
