// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/inputs.cpp: edge cases and random calls.
#include "proofs/conform/inputs.hpp"

#include <cmath>
#include <limits>
#include <random>

namespace mathc::proofs::conform {
namespace {

using values = std::vector<double>;

/// The edge values of one real quaternion.
std::vector<values> quaternion_edges() {
  double const tiny = std::numeric_limits<double>::denorm_min();
  return {
      {0, 0, 0, 0},          {-0.0, -0.0, -0.0, -0.0}, {1, 0, 0, 0},        {-1, 0, 0, 0},
      {0, 1, 0, 0},          {0, 0, 1, 0},             {0, 0, 0, 1},        {0, -1, 0, 0},
      {0, 1, 2, 3},          {0, -2, 0.5, 1},          {1, 2, 3, 4},        {-1, 0, 2, -3},
      {0.5, 0.5, 0.5, 0.5},  {1e150, -2e150, 3e150, 4e150}, {1e-150, 2e-150, -3e-150, 4e-150},
      {1e300, 0, 0, 0},      {tiny, 0, 0, 0},          {1e100, 1, 1e-100, 0}, {1, 2, 3, 1e8},
      {3, -1, 2, 1e15},
  };
}

/// The edge values of one complex quaternion, real parts then imaginary parts.
std::vector<values> complex_edges() {
  return {
      {0, 0, 0, 0, 0, 0, 0, 0},       {1, 0, 0, 0, 0, 0, 0, 0},        {0, 0, 0, 0, 1, 0, 0, 0},
      {1, 0, 0, 0, 0, 1, 0, 0},       // det(A) = 0: null in the default mode
      {1, 2, 0, 0, -2, 1, 0, 0},      // det(A) = 0 too
      {0, 0, 0, 0, 1, 2, 3, 4},       // Ar = 0: null in the dual mode
      {1, 2, 3, 4, 1, 2, 3, 4},       {1, 2, 3, 4, 2, 0, 1, 1},        {0.5, 0.5, 0.5, 0.5, 2, 0, 1, 1},
      {1e100, 0, 1e100, 0, 0, 1e100, 0, 1e100}, {1e-100, 2e-100, 0, 0, 0, 0, 3e-100, 1e-100},
      {-0.0, -0.0, -0.0, -0.0, -0.0, -0.0, -0.0, -0.0}, {3, 0, 0, 1e12, 0, 1, 0, 0},
  };
}

call make_call(op id, quat_mode mode, const values& a, const values* b) {
  call c{id, {}, mode};
  std::copy(a.begin(), a.end(), c.x.begin());
  if (b) std::copy(b->begin(), b->end(), c.x.begin() + static_cast<long>(a.size()));
  return c;
}

class drawer {
 public:
  explicit drawer(std::uint64_t seed) : rng_(seed) {}

  values draw(int width) {
    values x(width);
    double const shape = uniform(0, 1);
    for (double& v : x) {
      if (shape < 0.25) v = std::uniform_int_distribution<int>(-9, 9)(rng_);
      else if (shape < 0.5) v = uniform(-1, 1);
      else v = (uniform(0, 1) < 0.5 ? -1 : 1) * std::pow(10.0, uniform(-30, 30));
    }
    double const extra = uniform(0, 1);
    auto const index = std::uniform_int_distribution<int>(0, width - 1)(rng_);
    if (extra < 0.15) x[index] = 0;  // a pure quaternion, an axis
    else if (extra < 0.3) x[index] *= std::pow(10.0, uniform(3, 12));  // one component far larger than the rest
    return x;
  }

 private:
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  std::mt19937_64 rng_;
};

}  // namespace

std::vector<call> inputs_for(op id, quat_mode mode, std::size_t random, std::uint64_t seed) {
  const operator_info& o = info(id);
  std::vector<values> const edges = o.width == 8 ? complex_edges() : quaternion_edges();
  std::vector<call> out;
  for (const values& a : edges) {
    if (o.arguments == 1) out.push_back(make_call(id, mode, a, nullptr));
    else
      for (const values& b : edges) out.push_back(make_call(id, mode, a, &b));
  }
  // One stream per operator and mode: adding an operator to a plugin does not change another's calls.
  drawer d(seed ^ (0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(id) * 2 + (mode == quat_mode::dual) + 1)));
  for (std::size_t t = 0; t < random; ++t) {
    values const a = d.draw(o.width);
    if (o.arguments == 1) {
      out.push_back(make_call(id, mode, a, nullptr));
    } else {
      values const b = d.draw(o.width);
      out.push_back(make_call(id, mode, a, &b));
    }
  }
  return out;
}

std::vector<call> null_calls(op id, quat_mode mode) {
  values const zero(8, 0.0);
  switch (id) {
    case op::qinv:
    case op::cinv:
    case op::unit_v: return {make_call(id, mode, values(4, 0.0), nullptr)};
    case op::cqinv:
      if (mode == quat_mode::dual) return {make_call(id, mode, {0, 0, 0, 0, 1, 2, 3, 4}, nullptr)};
      return {make_call(id, mode, {1, 0, 0, 0, 0, 1, 0, 0}, nullptr)};
    default: return {};
  }
}

}  // namespace mathc::proofs::conform
