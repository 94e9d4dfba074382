// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/source.hpp: a named source text and spans into it. Spans store byte offsets only; line and column
// are computed from the offset when a message is rendered (core/lang/diagnostic.hpp).
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mathc::lang {

/// A user's own command-line argument inside a text the tool made of it (`prove`'s identity inside a suite):
/// a message about a place in it names the argument and shows it, not the made-up text.
struct source_argument {
  std::string name;  ///< as messages name it: `<identity>`, `<--vars>`
  std::size_t offset = 0, length = 0;  ///< where a piece of it is in the made-up text
  std::string whole;                   ///< the argument as the user wrote it
  std::size_t start = 0;               ///< where that piece begins in `whole`
};

/// A Math-c text and the name it is reported under: a file path, `<eval>`, `<stdin>`.
struct source_file {
  source_file() = default;
  source_file(std::string name, std::string text, std::vector<source_argument> arguments = {})
      : name(std::move(name)), text(std::move(text)), arguments(std::move(arguments)) {}

  std::string name;
  std::string text;
  std::vector<source_argument> arguments;  ///< usually none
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

/// The length of the well-formed UTF-8 sequence at `at` (1 for ASCII), or 0 when the bytes there are not one:
/// a stray continuation byte, a truncated sequence, an overlong form, a surrogate or a value above U+10FFFF.
std::size_t utf8_length(std::string_view text, std::size_t at);

/// Where `offset` falls in `text`.
location locate(std::string_view text, std::size_t offset);

/// The most bytes one suite, definitions file, Markdown page or standard input may hold (default 16 MiB), so that
/// `run /dev/zero` stops with a message instead of reading until memory runs out. `--max-input` sets it.
std::size_t input_limit();
void set_input_limit(std::size_t bytes);

/// The whole of `path` (at most input_limit() bytes), named by its path; else a mathc::error of kind `file`
/// (core/lang/error.hpp), named by the path, saying why not.
source_file read_source(const std::string& path);

/// The whole of `in` (at most input_limit() bytes), named `name`; an error of kind `file`, named `name`, when it
/// is longer or fails.
source_file read_source(std::istream& in, const std::string& name);

}  // namespace mathc::lang
