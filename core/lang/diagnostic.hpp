// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/diagnostic.hpp: errors located in a Math-c source, and their rendering as
//   file:line:col: error: message
//   <the source line>
//       ^~~
#pragma once

#include "core/error.hpp"
#include "core/lang/source.hpp"

#include <string>

namespace mathc::lang {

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
inline std::string render(const source_file& file, const located_error& e) { return render(file, e.span(), e.what()); }

}  // namespace mathc::lang
