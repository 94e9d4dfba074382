// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/diagnostic.hpp: an error's place in a Math-c source, and its rendering, in one place, as
//   file:line:col: error: message
//   <the source line>
//       ^~~
#pragma once

#include "core/lang/error.hpp"
#include "core/lang/source.hpp"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace mathc::lang {

/// A message and what it is about: a span of a source, or only a name (a path that could not be read), or
/// nothing. Every error that reaches a user travels as one, and is rendered (render(diagnostic)) only where it is
/// written out: text, JSON and JUnit reports show the same place.
struct diagnostic {
  std::string message;                      ///< the bare message, lowercase, no place
  std::shared_ptr<const source_file> file;  ///< the source the span points into; null when there is none
  source_span span;
  std::string name;  ///< without a file, what the message is about (`proofs/suites/x.mcv`); may be empty

  /// `file:line:col`, `name`, or empty.
  std::string place() const;
  /// The 1-based line and column of the span; {0, 0} without a file.
  location where() const;
};

/// `file:line:col: error: message`, then the source line and a caret under the span's first byte with `~` under
/// the rest of the span on that line; tabs in the line are copied so the caret aligns. Ends with a newline.
std::string render(const source_file& file, source_span span, const std::string& message);

/// `text` with every byte that is not well-formed UTF-8, every control character but newline and tab (an escape
/// sequence, a carriage return) and the noncharacters U+FFFE and U+FFFF replaced by U+FFFD: what a diagnostic or
/// report may show of a file someone else wrote, on a terminal or in XML.
std::string printable(std::string_view text);

/// With a file, as above; else `name: error: message` or `error: message`, ending with a newline.
std::string render(const diagnostic& d);

/// `e` as a diagnostic: its message (what()) and its place, a span without a file of its own being in `file`.
/// Without a span, its name when it has one, else `name` (the path the caller was reading); may be none.
diagnostic diagnostic_of(const error& e, std::shared_ptr<const source_file> file = nullptr, std::string name = {});

/// `e` rendered where it is (render(diagnostic_of(e))): its file, span and calls, or its name, or no place.
std::string render(const error& e);

/// `e` rendered in `file` when it has a span and no file of its own, as the caller that ran `file`'s text knows.
std::string render(const source_file& file, const error& e);

/// ` (in 'f' at lib.m:3:7)`: the innermost call of `trace` and the place in it that failed, or ` (in 'f')` when
/// that had none; empty without calls. It is the end of error::what(). The outer calls are not named: the error
/// is placed at the outermost, and a message names one place inside.
std::string render_trace(const std::vector<call_frame>& trace);

}  // namespace mathc::lang
