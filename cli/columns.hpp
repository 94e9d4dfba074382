// SPDX-License-Identifier: GPL-2.0-or-later
// cli/columns.hpp: text padded to a column, as the text report, the classification table and the REPL's help lay
// it out. Widths are what a terminal shows: UTF-8 code points, so that `°` is one.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>

namespace mathc::cli {

inline std::size_t display_width(std::string_view s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

/// `s` and spaces up to `width`; `s` as it is when it is wider.
inline std::string pad(std::string_view s, std::size_t width) {
  std::string out(s);
  out.append(width - std::min(width, display_width(s)), ' ');
  return out;
}

}  // namespace mathc::cli
