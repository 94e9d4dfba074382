// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/source.cpp: spans and the line and column of an offset.
#include "core/lang/source.hpp"

#include <algorithm>

namespace mathc::lang {

source_span merge(source_span a, source_span b) {
  std::size_t const begin = std::min(a.offset, b.offset);
  std::size_t const end = std::max(a.end(), b.end());
  return {begin, end - begin};
}

location locate(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  location where;
  for (std::size_t i = 0; i < offset; ++i) {
    char const c = text[i];
    if (c == '\n') {
      ++where.line;
      where.column = 1;
    } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
      // Continuation bytes (10xxxxxx) belong to the code point before them.
      ++where.column;
    }
  }
  return where;
}

}  // namespace mathc::lang
