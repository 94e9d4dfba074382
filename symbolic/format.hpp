// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/format.hpp: symbolic values printed by GiNaC's printer inside Math-c's brackets,
// `[U0*V0-U1*V1-U2*V2-U3*V3 ...]`, for messages and test failures.
// Twin: core/format.hpp.
#pragma once

#include "symbolic/quat.hpp"

#include <string>

namespace mathc::sym {

/// The expression in GiNaC's own syntax (`^` for powers, `I` for the imaginary unit), as `expand` prints it.
std::string format_number(const GiNaC::ex& x);

/// `re+im*I`, as GiNaC prints the expression re + I*im: `Ar0+I*Ai0`, `I`, `1`.
std::string format_number(const complex& z);

/// `[a b c d]`, elements separated by one space; a complex quaternion's elements as format_number(complex).
std::string format_quat(const quat& q);
std::string format_quat(const cquat& q);

}  // namespace mathc::sym
