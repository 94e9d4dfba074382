// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/operators.cpp: the operator table, and the reference's answer to a call in doubles and exactly.
#include "proofs/conform/operators.hpp"

#include "core/cb.hpp"
#include "core/det.hpp"
#include "core/hamilton.hpp"
#include "core/inverse.hpp"
#include "core/lang/error.hpp"
#include "core/norm.hpp"
#include "symbolic/cb.hpp"
#include "symbolic/det.hpp"
#include "symbolic/hamilton.hpp"
#include "symbolic/inverse.hpp"
#include "symbolic/norm.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace mathc::proofs::conform {

const std::vector<operator_info>& operators() {
  static const std::vector<operator_info> table = {
      {op::hamilton, "hamilton", "U^V", 2, 4, 4, false},
      {op::cb, "cb", "U*V", 2, 4, 4, false},
      {op::conj, "conj", "U°", 1, 4, 4, false},
      {op::qinv, "qinv", "qinv(U)", 1, 4, 4, false},
      {op::cinv, "cinv", "cinv(U)", 1, 4, 4, false},
      {op::unit_v, "unitV", "unitV(U)", 1, 4, 4, false},
      {op::sumsq, "sumsq", "sumsq(U)", 1, 4, 1, false},
      {op::dot, "dot", "dot(U, V)", 2, 4, 1, false},
      {op::chamilton, "chamilton", "A^B", 2, 8, 8, true},
      {op::ccb, "ccb", "A*B", 2, 8, 8, true},
      {op::cqinv, "cqinv", "qinv(A)", 1, 8, 8, true},
      {op::det, "det", "det(A)", 1, 8, 4, false},
  };
  return table;
}

const operator_info& info(op id) { return operators()[static_cast<std::size_t>(id)]; }

std::optional<op> operator_named(std::string_view name) {
  for (const auto& o : operators())
    if (name == o.name) return o.id;
  return std::nullopt;
}

num::quat quat_argument(const call& c, int argument) {
  const double* x = c.x.data() + argument * info(c.id).width;
  return num::quat(x[0], x[1], x[2], x[3]);
}

num::cquat cquat_argument(const call& c, int argument) {
  const double* x = c.x.data() + argument * 8;
  return num::make_cquat(num::quat(x[0], x[1], x[2], x[3]), num::quat(x[4], x[5], x[6], x[7]));
}

answer answer_of(const num::quat& q) {
  answer a{true, {}, {}};
  for (int k = 0; k < 4; ++k) a.value[k] = q[k];
  return a;
}

answer answer_of(const num::cquat& q) {
  answer a{true, {}, {}};
  for (int k = 0; k < 4; ++k) {
    a.value[k] = q[k].real();
    a.value[k + 4] = q[k].imag();
  }
  return a;
}

answer answer_of(double x) { return {true, {x}, {}}; }

bool finite(const answer& a, int width) {
  for (int k = 0; k < width; ++k)
    if (!std::isfinite(a.value[k])) return false;
  return true;
}

namespace {

sym::quat exact_quat_at(const call& c, int argument) { return sym::from_numeric(quat_argument(c, argument)); }
sym::cquat exact_cquat_at(const call& c, int argument) { return sym::from_numeric(cquat_argument(c, argument)); }

std::vector<GiNaC::ex> exact_of(const sym::quat& q) { return {q.begin(), q.end()}; }

std::vector<GiNaC::ex> exact_of(const sym::cquat& q) {
  std::vector<GiNaC::ex> out(q.re.begin(), q.re.end());
  out.insert(out.end(), q.im.begin(), q.im.end());
  return out;
}

/// The Euclidean norm of n doubles, scaled first so that 1e200 neither overflows nor 1e-200 underflows.
double norm(const double* x, int n) {
  double m = 0;
  for (int k = 0; k < n; ++k) m = std::max(m, std::abs(x[k]));
  if (m == 0 || !std::isfinite(m)) return m;
  double s = 0;
  for (int k = 0; k < n; ++k) s += (x[k] / m) * (x[k] / m);
  return m * std::sqrt(s);
}

}  // namespace

answer reference(const call& c) {
  try {
    switch (c.id) {
      case op::hamilton: return answer_of(num::hamilton(quat_argument(c, 0), quat_argument(c, 1)));
      case op::cb: return answer_of(num::cb(quat_argument(c, 0), quat_argument(c, 1)));
      case op::conj: return answer_of(num::conj(quat_argument(c, 0)));
      case op::qinv: return answer_of(num::qinv(quat_argument(c, 0)));
      case op::cinv: return answer_of(num::cinv(quat_argument(c, 0)));
      case op::unit_v: return answer_of(num::unit_v(quat_argument(c, 0)));
      case op::sumsq: return answer_of(num::sumsq(quat_argument(c, 0)));
      case op::dot: return answer_of(num::dot(quat_argument(c, 0), quat_argument(c, 1)));
      case op::chamilton: return answer_of(num::hamilton(cquat_argument(c, 0), cquat_argument(c, 1), c.mode));
      case op::ccb: return answer_of(num::cb(cquat_argument(c, 0), cquat_argument(c, 1), c.mode));
      case op::cqinv: return answer_of(num::qinv(cquat_argument(c, 0), c.mode));
      case op::det: return answer_of(num::det(cquat_argument(c, 0)));
    }
  } catch (const error& e) {
    if (e.kind() != error_kind::domain) throw;
    return {false, {}, e.message()};
  }
  return {};
}

std::optional<std::vector<GiNaC::ex>> exact_reference(const call& c) {
  try {
    switch (c.id) {
      case op::hamilton: return exact_of(sym::hamilton(exact_quat_at(c, 0), exact_quat_at(c, 1)));
      case op::cb: return exact_of(sym::cb(exact_quat_at(c, 0), exact_quat_at(c, 1)));
      case op::conj: return exact_of(sym::conj(exact_quat_at(c, 0)));
      case op::qinv: return exact_of(sym::qinv(exact_quat_at(c, 0)));
      case op::cinv: return exact_of(sym::cinv(exact_quat_at(c, 0)));
      case op::unit_v: return exact_of(sym::unit_v(exact_quat_at(c, 0)));
      case op::sumsq: return std::vector<GiNaC::ex>{sym::sumsq(exact_quat_at(c, 0))};
      case op::dot: return std::vector<GiNaC::ex>{sym::dot(exact_quat_at(c, 0), exact_quat_at(c, 1))};
      case op::chamilton: return exact_of(sym::hamilton(exact_cquat_at(c, 0), exact_cquat_at(c, 1), c.mode));
      case op::ccb: return exact_of(sym::cb(exact_cquat_at(c, 0), exact_cquat_at(c, 1), c.mode));
      case op::cqinv: return exact_of(sym::qinv(exact_cquat_at(c, 0), c.mode));
      case op::det: return exact_of(sym::det(exact_cquat_at(c, 0)));
    }
  } catch (const error& e) {
    if (e.kind() != error_kind::domain) throw;
  }
  return std::nullopt;
}

double scale(const call& c) {
  const operator_info& o = info(c.id);
  double const a = norm(c.x.data(), o.width);
  switch (c.id) {
    case op::hamilton:
    case op::cb:
    case op::dot:
    case op::chamilton:
    case op::ccb: return a * norm(c.x.data() + o.width, o.width);
    case op::conj: return a;
    case op::qinv:
    case op::cinv: return 1 / a;
    case op::unit_v: return 1;
    case op::sumsq:
    case op::det: return a * a;
    case op::cqinv: {
      // ||A|| ||qinv(A)||^2, as for a matrix inverse: a nearly null A makes a large inverse and a loose one.
      answer const r = reference(c);
      double const inverse = r.defined ? norm(r.value.data(), 8) : 0;
      return a * inverse * inverse;
    }
  }
  return a;
}

std::string format_values(const double* x, int n) {
  std::string out;
  for (int k = 0; k < n; ++k) {
    char buffer[32];
    auto const end = std::to_chars(buffer, buffer + sizeof buffer, x[k]).ptr;
    if (k) out += ' ';
    out.append(buffer, end);
  }
  return out;
}

std::string format_arguments(const call& c) {
  const operator_info& o = info(c.id);
  std::string out;
  for (int a = 0; a < o.arguments; ++a) {
    const double* x = c.x.data() + a * o.width;
    if (a) out += ", ";
    out += "[" + format_values(x, 4) + "]";
    if (o.width == 8) out += " + 1i*[" + format_values(x + 4, 4) + "]";
  }
  return out;
}

}  // namespace mathc::proofs::conform
