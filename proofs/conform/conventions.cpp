// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/conventions.cpp: the candidate readings, written with core/'s operators.
#include "proofs/conform/conventions.hpp"

#include "core/cb.hpp"
#include "core/det.hpp"
#include "core/hamilton.hpp"
#include "core/inverse.hpp"
#include "core/lang/error.hpp"
#include "core/norm.hpp"

#include <algorithm>
#include <cmath>

namespace mathc::proofs::conform {
namespace {

using num::cquat;
using num::quat;

quat q(const call& c, int argument) { return quat_argument(c, argument); }
cquat cq(const call& c, int argument) { return cquat_argument(c, argument); }

/// A reading whose formula throws a domain error where it is undefined.
template <class F>
reading make(std::string formula, F f) {
  return {std::move(formula), [f](const call& c) {
            try {
              return answer_of(f(c));
            } catch (const error& e) {
              if (e.kind() != error_kind::domain) throw;
              return answer{false, {}, e.message()};
            }
          }};
}

using num::complex;

cquat times_i(const quat& v) { return complex(0, 1) * v.cast<complex>(); }

}  // namespace

std::vector<reading> readings_of(op id, quat_mode mode) {
  switch (id) {
    case op::hamilton:
      return {make("U^V (ij = k)", [](const call& c) { return num::hamilton(q(c, 0), q(c, 1)); }),
              make("V^U (ij = -k)", [](const call& c) { return num::hamilton(q(c, 1), q(c, 0)); })};
    case op::cb:
      return {make("U*V", [](const call& c) { return num::cb(q(c, 0), q(c, 1)); }),
              make("V*U", [](const call& c) { return num::cb(q(c, 1), q(c, 0)); })};
    case op::conj:
      return {make("U° = [a -b -c -d]", [](const call& c) { return num::conj(q(c, 0)); }),
              make("-U° = [-a b c d]", [](const call& c) { return quat(-num::conj(q(c, 0))); })};
    case op::qinv:
      return {make("U°/sumsq(U)", [](const call& c) { return num::qinv(q(c, 0)); }),
              make("U/sumsq(U)", [](const call& c) { return quat(num::qinv(num::conj(q(c, 0)))); })};
    case op::cinv:
      return {make("[a b c -d]/sumsq(U), the page's formula", [](const call& c) { return num::cinv(q(c, 0)); }),
              make("U/sumsq(U), the page's prose", [](const call& c) { return quat(num::qinv(num::conj(q(c, 0)))); })};
    case op::unit_v: return {make("U/sqrt(sumsq(U))", [](const call& c) { return num::unit_v(q(c, 0)); })};
    case op::sumsq:
      return {make("sumsq(U), the squared norm", [](const call& c) { return num::sumsq(q(c, 0)); }),
              make("sqrt(sumsq(U)), the norm", [](const call& c) { return std::sqrt(num::sumsq(q(c, 0))); })};
    case op::dot: return {make("dot(U, V)", [](const call& c) { return num::dot(q(c, 0), q(c, 1)); })};
    case op::chamilton:
      return {make("A^B", [mode](const call& c) { return num::hamilton(cq(c, 0), cq(c, 1), mode); }),
              make("B^A", [mode](const call& c) { return num::hamilton(cq(c, 1), cq(c, 0), mode); })};
    case op::ccb:
      return {make("A*B", [mode](const call& c) { return num::cb(cq(c, 0), cq(c, 1), mode); }),
              make("B*A", [mode](const call& c) { return num::cb(cq(c, 1), cq(c, 0), mode); })};
    case op::det: return {make("Ai°^Ar + Ar°^Ai", [](const call& c) { return num::det(cq(c, 0)); })};
    case op::cqinv:
      if (mode == quat_mode::dual)
        return {make("qinv(Ar) - i*(qinv(Ar)^Ai^qinv(Ar))", [](const call& c) { return num::qinv(cq(c, 0), quat_mode::dual); }),
                make("Ar° - i*(Ar°^Ai^Ar°), the page as printed", [](const call& c) {
                  quat const r = num::real_part(cq(c, 0)), i = num::imag_part(cq(c, 0));
                  quat const rc = num::conj(r);
                  return cquat(rc.cast<complex>() - times_i(num::hamilton(num::hamilton(rc, i), rc)));
                })};
      return {make("qinv(det(A))^(Ai° - i*Ar°)", [](const call& c) { return num::qinv(cq(c, 0), quat_mode::standard); }),
              make("(Ai^Ar + Ar^Ai)°^(Ai° - i*Ar°), the page as printed", [](const call& c) {
                quat const r = num::real_part(cq(c, 0)), i = num::imag_part(cq(c, 0));
                quat const s = num::conj(quat(num::hamilton(i, r) + num::hamilton(r, i)));
                return cquat(num::hamilton(s, num::conj(i)).cast<complex>() - times_i(num::hamilton(s, num::conj(r))));
              })};
  }
  return {};
}

answer in_storage(const reading& r, storage s, const call& c) {
  // The implementation reads the arrays in its order: the reading sees them reordered to scalar first, and
  // its answer is written back in the implementation's order.
  return stored(r.value(read_back(c, s)), c.id, s);
}

null_behaviour classify_null(const answer& a, int width) {
  if (!a.defined) return null_behaviour::undefined;
  if (!finite(a, width)) return null_behaviour::not_finite;
  bool const zero = std::all_of(a.value.begin(), a.value.begin() + width, [](double x) { return x == 0; });
  return zero ? null_behaviour::zero : null_behaviour::value;
}

}  // namespace mathc::proofs::conform
