// SPDX-License-Identifier: GPL-2.0-or-later
// tests/support/symbolic_matchers.hpp: is_identically(expected) for symbolic quaternions: the residual
// normal(got - expected) of every component is 0; a failure prints the residual, as GiNaC's check_equal does
// ("erroneously returned ... instead of 0"). Catch2 prints symbolic values in Math-c brackets.
#pragma once

#include "symbolic/format.hpp"
#include "symbolic/quat.hpp"
#include "symbolic/residual.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <utility>

namespace Catch {

template <>
struct StringMaker<mathc::sym::quat> {
  static std::string convert(const mathc::sym::quat& q) { return mathc::sym::format_quat(q); }
};

template <>
struct StringMaker<mathc::sym::cquat> {
  static std::string convert(const mathc::sym::cquat& q) { return mathc::sym::format_quat(q); }
};

template <>
struct StringMaker<mathc::sym::complex> {
  static std::string convert(const mathc::sym::complex& z) { return mathc::sym::format_number(z); }
};

template <>
struct StringMaker<GiNaC::ex> {
  static std::string convert(const GiNaC::ex& x) { return mathc::sym::format_number(x); }
};

}  // namespace Catch

namespace mathc::test {

template <class Value>
class is_identically_matcher : public Catch::MatcherBase<Value> {
 public:
  explicit is_identically_matcher(Value expected) : expected_(std::move(expected)) {}

  bool match(const Value& got) const override {
    residual_ = sym::residual(got, expected_);
    return sym::is_zero(residual_);
  }

  // Catch2 calls describe() after match(), so the residual of the value that failed is at hand.
  std::string describe() const override {
    return "is identically " + Catch::Detail::stringify(expected_) + ": got - expected erroneously returned " +
           Catch::Detail::stringify(residual_) + " instead of 0";
  }

 private:
  Value expected_;
  mutable Value residual_{};
};

/// Matches a symbolic value whose difference from `expected` normal()s to 0 in every component.
inline is_identically_matcher<sym::quat> is_identically(const sym::quat& expected) {
  return is_identically_matcher<sym::quat>(expected);
}
inline is_identically_matcher<sym::cquat> is_identically(const sym::cquat& expected) {
  return is_identically_matcher<sym::cquat>(expected);
}
inline is_identically_matcher<sym::complex> is_identically(const sym::complex& expected) {
  return is_identically_matcher<sym::complex>(expected);
}
inline is_identically_matcher<GiNaC::ex> is_identically(const GiNaC::ex& expected) {
  return is_identically_matcher<GiNaC::ex>(expected);
}

}  // namespace mathc::test
