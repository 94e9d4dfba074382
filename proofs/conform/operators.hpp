// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/operators.hpp: the operators an implementation can provide to `conform`, their shapes, and the
// reference's value of each: in doubles (core/) to compare against, exactly (symbolic/) to decide a disagreement.
// The C names and layouts: proofs/conform/mathc_conform.h; the tolerance: docs/conform.md, "Tolerance".
#pragma once

#include "core/lang/mode.hpp"
#include "core/quat.hpp"

#include <ginac/ginac.h>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mathc::proofs::conform {

enum class op { hamilton, cb, conj, qinv, cinv, unit_v, sumsq, dot, chamilton, ccb, cqinv, det };

/// What an operator takes and gives, in doubles: `arguments` of `width` each (4 for a quaternion, 8 for a complex
/// one, real parts first), a result of `result_width`, and a mode when the mode changes its meaning.
struct operator_info {
  op id;
  const char* name;    ///< the C suffix, mathc_<name>, and the protocol's "op"
  const char* math;    ///< the reference in Math-c, for reports: "U^V"
  int arguments;
  int width;
  int result_width;
  bool moded;
};

/// Every operator, in the order reports list them.
const std::vector<operator_info>& operators();
const operator_info& info(op id);
/// The operator whose C suffix is `name`; nullopt for none.
std::optional<op> operator_named(std::string_view name);

/// One call: the arguments end to end (arguments * width doubles) and the mode.
struct call {
  op id = op::hamilton;
  std::array<double, 16> x{};
  quat_mode mode = quat_mode::standard;
};

/// What an implementation, or the reference, answers to a call: a value (result_width doubles) or "undefined
/// here", with the reason when one is given.
struct answer {
  bool defined = false;
  std::array<double, 8> value{};
  std::string reason;
};

/// Argument `argument` of `c` as the quaternion (or, for a complex operator, the complex quaternion) it is.
num::quat quat_argument(const call& c, int argument);
num::cquat cquat_argument(const call& c, int argument);

/// A value as an answer: four doubles, eight (real parts, then imaginary parts), or one.
answer answer_of(const num::quat& q);
answer answer_of(const num::cquat& q);
answer answer_of(double x);

/// Whether the first `width` doubles of `a`'s value are finite.
bool finite(const answer& a, int width);

/// The reference's answer in doubles (core/): undefined where core/ throws a domain error.
answer reference(const call& c);

/// The reference's answer exactly, at the rationals the doubles are (symbolic/): nullopt for undefined.
std::optional<std::vector<GiNaC::ex>> exact_reference(const call& c);

/// The magnitude the tolerance is relative to: the size of the terms an operation sums, so that a cancellation
/// does not demand digits the inputs do not have (docs/conform.md, "Tolerance").
double scale(const call& c);

/// The call's arguments as Math-c writes them: "[1 0 0 0], [0 1 0 0]"; a complex quaternion as "[1 2 3 4] +
/// 1i*[0 0 0 1]". Every double in shortest round-trip form, so that the text is the same input.
std::string format_arguments(const call& c);
/// `n` doubles in shortest round-trip form, space-separated: what --at takes back.
std::string format_values(const double* x, int n);

}  // namespace mathc::proofs::conform
