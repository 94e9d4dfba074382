// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/det.cpp: det(A) as defined; GiNaC's automatic evaluation may cancel terms, nothing here does.
// Twin: core/det.cpp.
#include "symbolic/det.hpp"

#include "symbolic/hamilton.hpp"

namespace mathc::sym {

quat det(const cquat& a) { return add(hamilton(conj(a.im), a.re), hamilton(conj(a.re), a.im)); }

}  // namespace mathc::sym
