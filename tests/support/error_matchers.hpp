// SPDX-License-Identifier: GPL-2.0-or-later
// tests/support/error_matchers.hpp: is_error(kind[, message]) for CHECK_THROWS_MATCHES(expr, mathc::error, ...):
// mathc throws one exception type, so a test checks its kind, and its exact message where the message is the point.
#pragma once

#include "core/lang/error.hpp"

#include <catch2/catch.hpp>

#include <optional>
#include <string>

namespace mathc::test {

inline const char* kind_name(error_kind kind) {
  switch (kind) {
    case error_kind::other:
      return "other";
    case error_kind::syntax:
      return "syntax";
    case error_kind::domain:
      return "domain";
    case error_kind::file:
      return "file";
  }
  return "?";
}

class error_matcher : public Catch::MatcherBase<mathc::error> {
 public:
  error_matcher(error_kind kind, std::optional<std::string> message) : kind_(kind), message_(std::move(message)) {}

  bool match(const mathc::error& e) const override { return e.kind() == kind_ && (!message_ || e.what() == *message_); }

  std::string describe() const override {
    return std::string("is an error of kind ") + kind_name(kind_) + (message_ ? ": \"" + *message_ + "\"" : "");
  }

 private:
  error_kind kind_;
  std::optional<std::string> message_;
};

/// An error of `kind`, whatever its message.
inline error_matcher is_error(error_kind kind) { return {kind, std::nullopt}; }
/// An error of `kind` whose what() is `message`.
inline error_matcher is_error(error_kind kind, std::string message) { return {kind, std::move(message)}; }

}  // namespace mathc::test
