// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/gather/shrink.hpp"

#include "core/lang/error.hpp"
#include "proofs/identity/sides.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace mathc::proofs {
namespace {

using complex = std::complex<double>;

/// Simpler values to try in place of `x`, simplest first: 0, then small integers (simpler than any fraction),
/// then integers of smaller magnitude.
std::vector<double> simpler(double x) {
  std::vector<double> out;
  auto add = [&](double y) {
    if (y != x && std::find(out.begin(), out.end(), y) == out.end()) out.push_back(y);
  };
  if (x == 0) return out;
  bool const integer = std::trunc(x) == x;
  add(0);
  for (double k : {1.0, 2.0, 3.0}) {
    if (integer && k >= std::abs(x)) break;
    add(std::copysign(k, x));
    add(-std::copysign(k, x));
  }
  if (!integer) {
    add(std::round(x));
    add(std::trunc(x));
  } else {
    add(std::trunc(x / 2));
    add(x - std::copysign(1.0, x));
  }
  return out;
}

}  // namespace

point shrink(const identity& id, point p, std::size_t budget) {
  std::size_t spent = 0;
  auto still_fails = [&](const point& q) {
    ++spent;
    return check_at(id, q).outcome == check::fails;
  };
  for (bool changed = true; changed && spent < budget;) {
    changed = false;
    // Whole inputs at 0 first: fewer non-zero components.
    for (auto& input : p) {
      bool const all_zero = std::all_of(input.components.begin(), input.components.end(),
                                        [](complex z) { return z == complex(0); });
      if (all_zero) continue;
      input_value const saved = input;
      for (auto& z : input.components) z = 0;
      if (spent < budget && still_fails(p)) changed = true;
      else input = saved;
    }
    for (auto& input : p)
      for (auto& z : input.components)
        for (bool imaginary : {false, true}) {
          double const x = imaginary ? z.imag() : z.real();
          for (double y : simpler(x)) {
            if (spent >= budget) break;
            complex const saved = z;
            z = imaginary ? complex(z.real(), y) : complex(y, z.imag());
            if (still_fails(p)) {
              changed = true;
              break;
            }
            z = saved;
          }
        }
  }
  return p;
}

std::string replay_token(const identity& id, const point& p) {
  std::vector<std::string> const used = used_inputs(id);
  std::string out;
  auto number = [](double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    double const back = std::strtod(buffer, nullptr);
    for (int digits = 1; digits < 17; ++digits) {  // the shortest form that reads back exactly
      char shorter[32];
      std::snprintf(shorter, sizeof shorter, "%.*g", digits, x);
      if (std::strtod(shorter, nullptr) == back) return std::string(shorter);
    }
    return std::string(buffer);
  };
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (std::find(used.begin(), used.end(), p[k].name) == used.end()) continue;
    if (!out.empty()) out += ';';
    out += p[k].name + "=";
    for (std::size_t c = 0; c < p[k].components.size(); ++c) {
      if (c) out += ',';
      out += number(p[k].components[c].real());
      if (p[k].complex) out += "|" + number(p[k].components[c].imag());
    }
  }
  return out;
}

point parse_replay(const identity& id, const std::string& token) {
  std::map<std::string, std::string> given;
  std::stringstream in(token);
  for (std::string item; std::getline(in, item, ';');) {
    auto const eq = item.find('=');
    if (eq == std::string::npos) throw error("replay token: expected NAME=VALUES, got '" + item + "'");
    given[item.substr(0, eq)] = item.substr(eq + 1);
  }
  std::vector<std::string> const used = used_inputs(id);
  point p;
  for (const auto& b : id.scope) {
    if (b->from != binding::source::input) continue;
    input_value v{b->name, lang::is_complex(b->kind), {}, {}};
    auto const it = given.find(b->name);
    if (it == given.end()) {
      if (std::find(used.begin(), used.end(), b->name) != used.end())
        throw error("replay token: no value for input '" + b->name + "'");
      v.components.assign(lang::components(b->kind), 0.0);  // an input the identity does not use
      p.push_back(std::move(v));
      continue;
    }
    std::stringstream values(it->second);
    for (std::string c; std::getline(values, c, ',');) {
      char* end = nullptr;
      double const re = std::strtod(c.c_str(), &end);
      double im = 0;
      if (*end == '|') im = std::strtod(end + 1, &end);
      if (*end != '\0') throw error("replay token: '" + c + "' is not a number for input '" + b->name + "'");
      v.components.emplace_back(re, im);
    }
    if (v.components.size() != lang::components(b->kind))
      throw error("replay token: input '" + b->name + "' is a " + lang::to_string(b->kind) + " and needs " +
                  std::to_string(lang::components(b->kind)) + " components, got " +
                  std::to_string(v.components.size()));
    p.push_back(std::move(v));
    given.erase(it);
  }
  if (!given.empty()) throw error("replay token: '" + given.begin()->first + "' is not an input of this identity");
  return p;
}

}  // namespace mathc::proofs
