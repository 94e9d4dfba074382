// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/print.hpp"

#include "core/format.hpp"

namespace mathc::num {

std::string format_value(const Eigen::MatrixXcd& value, int digits) {
  if (value.size() == 1) return num::format_number(value(0, 0), digits);
  std::string out = "[";
  for (Eigen::Index r = 0; r < value.rows(); ++r) {
    if (r) out += " ;\n";
    for (Eigen::Index c = 0; c < value.cols(); ++c) {
      if (c) out += ' ';
      out += num::format_number(value(r, c), digits);
    }
  }
  return out + "]";
}

std::string format_assignment(const std::string& name, const Eigen::MatrixXcd& value, int digits) {
  return name + " = " + format_value(value, digits);
}

}  // namespace mathc::num
