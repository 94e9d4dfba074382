// SPDX-License-Identifier: GPL-2.0-or-later
// tests/support/printers.hpp: Catch2 prints quaternions as Math-c does, `[1 2 3 4]`, so a failure can be pasted
// into `mathc-verify eval`.
#pragma once

#include "core/format.hpp"
#include "core/quat.hpp"

#include <catch2/catch.hpp>

namespace Catch {

template <>
struct StringMaker<mathc::num::quat> {
  static std::string convert(const mathc::num::quat& q) { return mathc::num::format_quat(q); }
};

template <>
struct StringMaker<mathc::num::cquat> {
  static std::string convert(const mathc::num::cquat& q) { return mathc::num::format_quat(q); }
};

}  // namespace Catch
