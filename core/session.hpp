// SPDX-License-Identifier: GPL-2.0-or-later
// core/session.hpp: a numeric Math-c session, as at Math-c's prompt: one scope kept across statements,
// each statement printed as Math-c prints it.
#pragma once

#include "core/lang/ast.hpp"
#include "core/lang/evaluate.hpp"
#include "core/format.hpp"
#include "core/numeric_backend.hpp"
#include "core/lang/source.hpp"

#include <string>
#include <utility>
#include <vector>

namespace mathc::num {

class session {
 public:
  /// Runs one statement and returns what it prints, each `name = value` followed by a newline.
  std::string execute(const lang::statement& s);
  /// Runs one statement and returns what it prints as values: each name with its value.
  std::vector<std::pair<std::string, Eigen::MatrixXcd>> results(const lang::statement& s);

  /// Parses all of `file` first (a parse error runs nothing), then runs it statement by statement, passing
  /// each statement's printout to `emit` as soon as it is made. Throws a mathc::error, with a span in `file` when
  /// it has a place.
  template <class Emit>
  void run(const lang::source_file& file, Emit emit);

  const lang::scope<numeric_backend::value>& variables() const { return scope_; }

  /// Forgets every variable (`name` empty) or one; false if there is no such variable. The mode is kept.
  bool clear(const std::string& name = {});

  /// Significant digits of what execute() prints: Math-c's 6 unless set.
  void set_digits(int digits) { digits_ = digits; }
  int digits() const { return digits_; }

 private:
  numeric_backend backend_ = finite_backend();
  static numeric_backend finite_backend() {
    numeric_backend b(1);
    b.set_finite_only(true);
    return b;
  }
  lang::scope<numeric_backend::value> scope_;
  int digits_ = short_digits;
};

}  // namespace mathc::num

#include "core/lang/parser.hpp"

template <class Emit>
void mathc::num::session::run(const lang::source_file& file, Emit emit) {
  lang::program const p = lang::parse_program(file);
  for (const auto& s : p.statements) emit(execute(s));
}
