// SPDX-License-Identifier: GPL-2.0-or-later
// tests/support/matchers.hpp: approx_equal for numeric quaternions, relative like Eigen's isApprox, with an
// absolute floor for values that should be 0; a failure prints both sides, the error and the tolerance.
#pragma once

#include "core/approx.hpp"
#include "core/format.hpp"
#include "tests/support/printers.hpp"

#include <catch2/catch.hpp>

#include <sstream>

namespace mathc::test {

template <class Vector>
class approx_equal_matcher : public Catch::MatcherBase<Vector> {
 public:
  approx_equal_matcher(Vector expected, double rel, double abs) : expected_(std::move(expected)), rel_(rel), abs_(abs) {}

  bool match(const Vector& got) const override { return num::is_approx(got, expected_, rel_, abs_); }

  std::string describe() const override {
    std::ostringstream out;
    out << "is approximately " << num::format_quat(expected_) << " (relative tolerance " << rel_ << ", absolute "
        << abs_ << ")";
    return out.str();
  }

 private:
  Vector expected_;
  double rel_, abs_;
};

/// Matches a quaternion within `rel` of `expected` relative to the larger norm, plus `abs`.
inline approx_equal_matcher<num::quat> approx_equal(const num::quat& expected, double rel = 1e-12, double abs = 1e-12) {
  return {expected, rel, abs};
}
inline approx_equal_matcher<num::cquat> approx_equal(const num::cquat& expected, double rel = 1e-12,
                                                     double abs = 1e-12) {
  return {expected, rel, abs};
}

}  // namespace mathc::test
