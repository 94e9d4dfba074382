// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/error.hpp: the exceptions the algebra throws; messages are lowercase phrases naming the operation.
#pragma once

#include <exception>
#include <stdexcept>
#include <string>

namespace mathc {

/// Base of every error mathc reports to a user.
class error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A value outside an operation's domain: the inverse of a null element, unitV of zero, heronf of no triangle.
class domain_error : public error {
 public:
  using error::error;
};

/// An argument of the wrong shape or kind: a 1x3 where a quaternion is required.
class shape_error : public error {
 public:
  using error::error;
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
