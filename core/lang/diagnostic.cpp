// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/diagnostic.cpp: the one place where a span becomes `file:line:col:` and a caret line.
#include "core/lang/diagnostic.hpp"

#include <algorithm>
#include <string_view>

namespace mathc::lang {

namespace {

bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

}  // namespace

std::string render(const source_file& file, source_span span, const std::string& message) {
  std::string_view const text = file.text;
  std::size_t offset = std::min(span.offset, text.size());
  // The end of a text that ends with a newline is shown just past its last character, not on an empty line.
  if (offset == text.size() && offset > 0 && text[offset - 1] == '\n') --offset;
  std::size_t const span_end = std::max(offset, std::min(span.end(), text.size()));

  location const where = locate(text, offset);
  std::size_t line_begin = offset;
  while (line_begin > 0 && text[line_begin - 1] != '\n') --line_begin;
  std::size_t line_end = text.find('\n', line_begin);
  if (line_end == std::string_view::npos) line_end = text.size();
  std::string_view line = text.substr(line_begin, line_end - line_begin);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);

  std::string out = file.name + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) +
                    ": error: " + message + "\n";
  out += line;
  out += '\n';
  // One caret-line character per code point; tabs are kept so that the caret lines up with the source.
  for (std::size_t i = line_begin; i < offset; ++i) {
    if (text[i] == '\t')
      out += '\t';
    else if (!is_continuation(text[i]))
      out += ' ';
  }
  out += '^';
  std::size_t const underline_end = std::min(span_end, line_begin + line.size());
  for (std::size_t i = offset + 1; i < underline_end; ++i)
    if (!is_continuation(text[i])) out += '~';
  out += '\n';
  return out;
}

}  // namespace mathc::lang
