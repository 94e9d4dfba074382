// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/source.hpp: a named source text and spans into it. Spans store byte offsets only; line and column
// are computed from the offset when a message is rendered (core/lang/diagnostic.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace mathc::lang {

/// A Math-c text and the name it is reported under: a file path, `<eval>`, `<stdin>`.
struct source_file {
  std::string name;
  std::string text;
};

/// Bytes [offset, offset + length) of a source_file's text.
struct source_span {
  std::size_t offset = 0;
  std::size_t length = 0;

  std::size_t end() const { return offset + length; }
  /// The smallest span covering both.
  friend source_span merge(source_span a, source_span b);
};

/// A 1-based line and column; the column counts UTF-8 code points, so `θ` is one column.
struct location {
  std::size_t line = 1;
  std::size_t column = 1;
};

/// Where `offset` falls in `text`.
location locate(std::string_view text, std::size_t offset);

}  // namespace mathc::lang
