// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/error.hpp: the one exception mathc throws for what a user is told: its kind, its message, its place
// in a source and the calls it came out of. core/lang/diagnostic.hpp renders it. Messages are lowercase phrases
// naming the operation.
#pragma once

#include "core/lang/source.hpp"

#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mathc {

/// What went wrong, as far as some handler treats it differently. Everything no handler tells apart is `other`;
/// its message says the rest.
enum class error_kind {
  other,  ///< a shape mismatch, an undefined name, an index out of range, an expression not linear in `--wrt`,
          ///< a bad `--shard` or `--seed`, a baseline that is not one, a time limit, ...
  syntax,  ///< text that does not follow its grammar: Math-c, a suite, `--vars`, a definitions file, and the
           ///< definitions that clash across files as they would within one (`redefining 'f'`)
  domain,  ///< a value outside an operation's domain: the inverse of a null element, unitV of zero, heronf of no
           ///< triangle, division by zero. It depends on the inputs, where the others do not: a trial skips it
  file,  ///< a file or stream that cannot be read or written whole: missing, not a regular file, too large
};

/// A user call (a function or a rebinding) that an error came out of, and the place inside it that failed.
struct call_frame {
  std::string callee;  ///< as messages name it: `'f'`, `the rebinding of '+'`
  std::shared_ptr<const lang::source_file> file;  ///< the file defining it; null when unknown or not placed
  std::optional<lang::source_span> span;  ///< the place in `file`; none for an error that had no place
};

/// Every error mathc reports to a user. `what()` is the message a report shows, without the place: the bare
/// message, then the innermost call it came out of (`... (in 'f' at lib.m:3:7)`, lang::render_trace()).
///
/// The place is filled in by whoever knows it: the parser and the evaluator give a span (at()), the caller that
/// holds the text its file (in()), a reader the path it could not read (named()). A file implies a span.
class error : public std::exception {
 public:
  explicit error(std::string message, error_kind kind = error_kind::other);
  error(std::string message, lang::source_span span, error_kind kind = error_kind::other);

  error_kind kind() const { return kind_; }
  /// The bare message: no place, no call.
  const std::string& message() const { return message_; }
  const char* what() const noexcept override { return text_.c_str(); }

  /// The source the span points into; null until in() names it.
  const std::shared_ptr<const lang::source_file>& file() const { return file_; }
  /// The offending bytes; none for an error that has not been placed.
  const std::optional<lang::source_span>& span() const { return span_; }
  /// Without a span, what the error is about: a path that could not be read. Usually empty.
  const std::string& name() const { return name_; }
  /// The calls it came out of, innermost first; the error is placed at the outermost call.
  const std::vector<call_frame>& trace() const { return trace_; }
  /// The errors found after this one in the same text, where its reader went on (a suite's parser does, at the
  /// next line), in order; empty for most.
  const std::vector<error>& also() const { return also_; }

  /// Placed at `span`, unless it has a span already (an inner node placed it first).
  error& at(lang::source_span span);
  /// A span without a file is in `file` (the caller that parsed or evaluated the text knows which).
  error& in(std::shared_ptr<const lang::source_file> file);
  /// About `name` (a path), which render() writes before the message.
  error& named(std::string name);
  /// Out of a call of `callee`, defined in `file`: the place inside becomes a frame of the trace, and the error
  /// is placed at `call`, the outer place that called it.
  error& called_from(std::string callee, std::shared_ptr<const lang::source_file> file, lang::source_span call);
  /// With `more` found after it (also()).
  error& followed_by(std::vector<error> more);

 private:
  error_kind kind_;
  std::string message_;
  std::string text_;  ///< what(): message_ and the innermost call
  std::shared_ptr<const lang::source_file> file_;
  std::optional<lang::source_span> span_;
  std::string name_;
  std::vector<call_frame> trace_;
  std::vector<error> also_;
};

/// An exception of a library (GiNaC's `power::eval(): division by zero`) in our words: "division by zero",
/// "0^0 is undefined", else "the symbolic computation failed: " and its message without the library's function.
inline std::string foreign_message(const std::exception& e) {
  std::string const message = e.what();
  if (message.find("division by zero") != std::string::npos) return "division by zero";
  if (message.find("pow(0,0)") != std::string::npos) return "0^0 is undefined";
  std::size_t const call = message.find("(): ");  // `power::eval(): ...`, `tan_eval(): ...`
  std::string const rest = call == std::string::npos ? message : message.substr(call + 4);
  return "the symbolic computation failed: " + (rest.empty() ? std::string("no reason given") : rest);
}

/// The message of any exception for a user: ours as it is, a library's as foreign_message() words it.
inline std::string message_of(const std::exception& e) {
  return dynamic_cast<const error*>(&e) ? std::string(e.what()) : foreign_message(e);
}

}  // namespace mathc
