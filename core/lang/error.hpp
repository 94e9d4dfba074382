// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/error.hpp: the exceptions the algebra throws; messages are lowercase phrases naming the operation.
#pragma once

#include <stdexcept>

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

}  // namespace mathc
