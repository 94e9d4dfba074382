// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/mode.hpp"

#include "core/error.hpp"
#include "core/format.hpp"

#include <string>

namespace mathc {

quat_mode quaternion_mode(double a) {
  if (a == 0) return quat_mode::standard;
  if (a == 1) return quat_mode::dual;
  throw error("QuaternionMode: expected 0 (default) or 1 (dual), got " + num::format_number(a));
}

const char* to_string(quat_mode m) { return m == quat_mode::dual ? "dual" : "default"; }

}  // namespace mathc
