// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/format.hpp"

#include <cmath>
#include <cstdio>

namespace mathc::num {

std::string format_number(double x, int digits) {
  if (x == 0) x = 0;  // -0 prints as 0, as Octave does
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

std::string format_number(complex z, int digits) {
  if (z.imag() == 0) return format_number(z.real(), digits);
  std::string const imag = format_number(z.imag(), digits) + "i";
  if (z.real() == 0) return imag;
  bool const explicit_sign = imag[0] != '-';  // nan and inf carry no sign either
  return format_number(z.real(), digits) + (explicit_sign ? "+" : "") + imag;
}

namespace {

template <class Quat>
std::string format_elements(const Quat& q) {
  std::string out = "[";
  for (int k = 0; k < 4; ++k) {
    if (k) out += ' ';
    out += format_number(q[k]);
  }
  return out + "]";
}

}  // namespace

std::string format_quat(const quat& q) { return format_elements(q); }
std::string format_quat(const cquat& q) { return format_elements(q); }

}  // namespace mathc::num
