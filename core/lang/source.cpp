// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/source.cpp: spans and the line and column of an offset.
#include "core/lang/diagnostic.hpp"
#include "core/lang/source.hpp"
#include "core/lang/files.hpp"

#include <algorithm>
#include <atomic>
#include <istream>

namespace mathc::lang {

source_span merge(source_span a, source_span b) {
  std::size_t const begin = std::min(a.offset, b.offset);
  std::size_t const end = std::max(a.end(), b.end());
  return {begin, end - begin};
}

std::size_t utf8_length(std::string_view text, std::size_t at) {
  auto const is_continuation = [](char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; };
  auto const byte = [&](std::size_t k) { return static_cast<unsigned char>(text[at + k]); };
  unsigned const lead = byte(0);
  if (lead < 0x80) return 1;
  std::size_t const n = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 0;
  if (n == 0 || lead > 0xF4 || lead == 0xC0 || lead == 0xC1 || at + n > text.size()) return 0;
  unsigned code = lead & (0x7F >> n);
  for (std::size_t k = 1; k < n; ++k) {
    if (!is_continuation(text[at + k])) return 0;
    code = (code << 6) | (byte(k) & 0x3F);
  }
  static constexpr unsigned least[] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < least[n] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return n;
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

namespace {

std::atomic<std::size_t> limit{std::size_t{16} << 20};

std::string too_large_message() {
  return "larger than the input limit of " + std::to_string(input_limit()) + " bytes (--max-input sets it)";
}

/// Refuses a text with a NUL byte: it is not Math-c source (`/proc/self/environ`, a binary), and no line of it
/// may be echoed in a diagnostic.
source_file checked_text(source_file file) {
  std::size_t const nul = file.text.find('\0');
  if (nul == std::string::npos) return file;
  location const at = locate(file.text, nul);
  throw error(
      "not Math-c source: a NUL byte at line " + std::to_string(at.line) + ", column " + std::to_string(at.column),
      error_kind::file)
      .named(file.name);
}

}  // namespace

std::size_t input_limit() { return limit.load(); }
void set_input_limit(std::size_t bytes) { limit.store(bytes); }

source_file read_source(const std::string& path) {
  std::string const too_large = too_large_message();
  std::string text;
  try {
    text = read_file(path, input_limit(), too_large);
  } catch (const error& e) {
    if (e.kind() != error_kind::file) throw;
    std::string const why = e.what();
    throw error(why == too_large ? why : "cannot read the file: " + why, error_kind::file).named(path);
  }
  return checked_text({path, std::move(text)});
}

source_file read_source(std::istream& in, const std::string& name) {
  source_file out{name, {}};
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    if (out.text.size() + static_cast<std::size_t>(in.gcount()) > input_limit())
      throw error(too_large_message(), error_kind::file).named(name);
    out.text.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw error("cannot read it", error_kind::file).named(name);
  return checked_text(std::move(out));
}

}  // namespace mathc::lang
