// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/lang/mode.hpp"

#include "core/lang/error.hpp"

#include <cstdio>
#include <string>

namespace mathc {

quat_mode quaternion_mode(double a) {
  if (a == 0) return quat_mode::standard;
  if (a == 1) return quat_mode::dual;
  char shown[32];
  std::snprintf(shown, sizeof shown, "%g", a);
  throw error(std::string("QuaternionMode: expected 0 (default) or 1 (dual), got ") + shown);
}

std::optional<quat_mode> parse_mode(std::string_view name) {
  if (name == "default") return quat_mode::standard;
  if (name == "dual") return quat_mode::dual;
  return std::nullopt;
}

const char* to_string(quat_mode m) { return m == quat_mode::dual ? "dual" : "default"; }

}  // namespace mathc
