// SPDX-License-Identifier: GPL-2.0-or-later
// core/external.hpp: operators supplied from outside the workbench, a user's implementation under
// `conform --suites`, put in place of core/'s in the numeric backend for this process (docs/conform.md).
#pragma once

#include "core/lang/mode.hpp"

#include <cstddef>
#include <memory>
#include <string_view>

namespace mathc::num {

/// Operators by their names in mathc_conform.h ("hamilton", "chamilton", "qinv", "sumsq", ...), called on arrays
/// laid out as its batched functions take them.
class external_operators {
 public:
  virtual ~external_operators() = default;
  virtual bool provides(std::string_view name) const = 0;
  /// `n` calls: arguments `a` (and `b`), results `r`, `status[t]` 0 for a value, anything else for undefined.
  virtual void evaluate(std::string_view name, quat_mode mode, std::size_t n, const double* a, const double* b,
                        double* r, int* status) const = 0;
};

/// From now on every numeric backend of this process uses `ops` for the operators it provides (null: none).
void use_external_operators(std::shared_ptr<const external_operators> ops);
/// The operators set last; null for none.
const external_operators* external();

}  // namespace mathc::num
