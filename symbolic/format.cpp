// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/format.cpp: symbolic values through GiNaC's default printer.
// Twin: core/format.cpp.
#include "symbolic/format.hpp"

#include <sstream>

namespace mathc::sym {

std::string format_number(const GiNaC::ex& x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

std::string format_number(const complex& z) { return format_number(z.re + GiNaC::I * z.im); }

std::string format_quat(const quat& q) {
  return "[" + format_number(q[0]) + " " + format_number(q[1]) + " " + format_number(q[2]) + " " +
         format_number(q[3]) + "]";
}

std::string format_quat(const cquat& q) {
  std::string out = "[";
  for (int k = 0; k < 4; ++k) out += (k ? " " : "") + format_number(complex{q.re[k], q.im[k]});
  return out + "]";
}

}  // namespace mathc::sym
