// SPDX-License-Identifier: GPL-2.0-or-later
// core/numeric_input.hpp: the numeric value of a declared input variable over a batch of lanes, the
// inputs of one tree walk of the numeric backend.
// Twin: symbolic_input in symbolic/symbolic_backend.hpp.
#pragma once

#include "core/lang/input.hpp"
#include "core/numeric_backend.hpp"

#include <Eigen/Core>

namespace mathc::num {

/// The value of a variable of kind `kind`, lane t of component k being `lanes_by_component(k, t)`: a 1x1 for
/// real and complex, a 1x4 (scalar first) for quat and cquat, with the kind's complex flag. For the real kinds
/// (real, quat) only the real parts are taken, so the value has no imaginary part.
/// !!! `lanes_by_component` must have lang::components(kind) rows and b.lanes() columns: a mathc::error otherwise.
numeric_backend::value numeric_input(const numeric_backend& b, lang::input_kind kind,
                                     const Eigen::Ref<const Eigen::MatrixXcd>& lanes_by_component);

}  // namespace mathc::num
