// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/compare.cpp: the screen in doubles, then the exact confirmation.
#include "proofs/conform/compare.hpp"

#include "symbolic/certified.hpp"
#include "symbolic/quat.hpp"

#include <cmath>
#include <limits>

namespace mathc::proofs::conform {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

/// The exact verdict on a finite answer: the first component whose error is certified above `tol`.
comparison exact_check(const call& c, const answer& got, const std::vector<GiNaC::ex>& exact, double tol,
                       comparison out) {
  GiNaC::ex const bound = sym::from_numeric(tol);
  for (std::size_t k = 0; k < exact.size(); ++k) {
    GiNaC::ex const d = sym::from_numeric(got.value[k]) - exact[k];
    std::optional<int> const above = sym::sign_of(d - bound), below = sym::sign_of(-d - bound);
    if (!above || !below) {
      out.what = mismatch::undecided;
      out.component = static_cast<int>(k);
      return out;
    }
    if (*above > 0 || *below > 0) {
      out.what = mismatch::value;
      out.component = static_cast<int>(k);
      std::optional<double> const size = sym::to_double(GiNaC::abs(d));
      double const unit = eps * scale(c);
      out.error = size && unit > 0 ? *size / unit : std::numeric_limits<double>::infinity();
      return out;
    }
  }
  out.what = mismatch::none;
  return out;
}

}  // namespace

double tolerance(const call& c, double ulps) { return ulps * eps * scale(c); }

comparison compare(const call& c, const answer& got, double ulps) {
  const operator_info& o = info(c.id);
  comparison out;
  out.reference = reference(c);
  const answer& ref = out.reference;
  if (ref.defined && !finite(ref, o.result_width)) {
    out.what = mismatch::skipped;
    return out;
  }
  // An infinity or a NaN is how IEEE arithmetic says "undefined": it agrees with an undefined reference.
  bool const got_value = got.defined && finite(got, o.result_width);
  double const tol = tolerance(c, ulps);
  if (ref.defined && got_value) {
    bool within = true;
    for (int k = 0; k < o.result_width; ++k) within = within && std::abs(got.value[k] - ref.value[k]) <= tol;
    if (within) return out;
  }
  if (!ref.defined && !got_value) return out;
  // The doubles disagree: the exact reference decides.
  std::optional<std::vector<GiNaC::ex>> const exact = exact_reference(c);
  if (!exact) {
    out.what = got_value ? mismatch::value_at_null : mismatch::none;
    return out;
  }
  if (!got.defined) {
    out.what = mismatch::undefined;
    return out;
  }
  if (!got_value) {
    out.what = mismatch::not_finite;
    return out;
  }
  return exact_check(c, got, *exact, tol, out);
}

}  // namespace mathc::proofs::conform
