// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/diagnostic.hpp: errors located in a Math-c source, and their rendering as
//   file:line:col: error: message
//   <the source line>
//       ^~~
#pragma once

#include "core/lang/error.hpp"
#include "core/lang/source.hpp"

#include <memory>
#include <string>
#include <string_view>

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

/// An error that carries its whole diagnostic: where it reaches a command, render(where()) is all that is written.
class diagnosed_error : public error {
 public:
  explicit diagnosed_error(diagnostic d) : error(d.message), where_(std::move(d)) {}
  const diagnostic& where() const { return where_; }
  std::string rendered() const;

 private:
  diagnostic where_;
};

/// A file or stream that cannot be read whole: missing, a directory, unreadable, or larger than the input limit.
class read_error : public diagnosed_error {
 public:
  read_error(std::string name, const std::string& message)
      : diagnosed_error(diagnostic{message, nullptr, {}, std::move(name)}) {}
  const std::string& name() const { return where().name; }
};

/// An error with a place in the source. `what()` is the bare message; render() adds the place.
class located_error : public error {
 public:
  located_error(const std::string& message, source_span span) : error(message), span_(span) {}
  source_span span() const { return span_; }

 private:
  source_span span_;
};

/// The text does not follow the grammar (core/lang/parser.hpp).
class parse_error : public located_error {
 public:
  using located_error::located_error;
};

/// Evaluation failed at a node: a shape mismatch, an undefined name, an index out of range, or a value outside
/// an operation's domain (`domain()`: a mathc::domain_error such as a non-invertible element, which depends on
/// the inputs, where the others do not).
class eval_error : public located_error {
 public:
  eval_error(const std::string& message, source_span span, bool domain = false)
      : located_error(message, span), domain_(domain) {}
  bool domain() const { return domain_; }

 private:
  bool domain_;
};

/// An eval_error raised inside a user function or a rebinding, reported at the outermost call into it; its message
/// ends with the place inside, `(in 'f' at lib.m:3:7)` (core/lang/evaluate.hpp).
class call_error : public eval_error {
 public:
  using eval_error::eval_error;
};

/// `file:line:col: error: message`, then the source line and a caret under the span's first byte with `~` under
/// the rest of the span on that line; tabs in the line are copied so the caret aligns. Ends with a newline.
std::string render(const source_file& file, source_span span, const std::string& message);

/// `text` with every byte that is not well-formed UTF-8, every control character but newline and tab (an escape
/// sequence, a carriage return) and the noncharacters U+FFFE and U+FFFF replaced by U+FFFD: what a diagnostic or
/// report may show of a file someone else wrote, on a terminal or in XML.
std::string printable(std::string_view text);
inline std::string render(const source_file& file, const located_error& e) { return render(file, e.span(), e.what()); }

/// With a file, as above; else `name: error: message` or `error: message`, ending with a newline.
std::string render(const diagnostic& d);

/// `e` in `file` as a diagnostic.
inline diagnostic diagnostic_of(std::shared_ptr<const source_file> file, const located_error& e) {
  return diagnostic{e.what(), std::move(file), e.span(), {}};
}

inline std::string diagnosed_error::rendered() const { return render(where_); }

}  // namespace mathc::lang
