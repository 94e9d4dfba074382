// SPDX-License-Identifier: GPL-2.0-or-later
// core/print.hpp: values printed as Math-c prints them: `θ = [0.866025 -0.19625 0.28035 0.3645]`, a column
// on several lines (`cB = [3i ;` then `4+3i]`), numbers by core/format.hpp.
#pragma once

#include "core/format.hpp"

#include <Eigen/Core>

#include <string>

namespace mathc::num {

/// A value as Math-c prints it, `[1 2 3 4]` or `2`, without a final newline; rows after the first start a new line.
std::string format_value(const Eigen::MatrixXcd& value, int digits = short_digits);

/// `name = ` and format_value().
std::string format_assignment(const std::string& name, const Eigen::MatrixXcd& value, int digits = short_digits);

}  // namespace mathc::num
