// SPDX-License-Identifier: GPL-2.0-or-later
// tests/cmake/consumer/main.cpp: a Hamilton product with mathc::core and with mathc::symbolic, and a verdict's name
// from mathc::proofs, so that each library is linked.
#include "core/hamilton.hpp"
#include "proofs/judge/verdict.hpp"
#include "symbolic/hamilton.hpp"

#include <iostream>

int main() {
  // i^j = k, numerically; and the first component of U^V over symbols.
  mathc::num::quat const k = mathc::num::hamilton(mathc::num::quat(0, 1, 0, 0), mathc::num::quat(0, 0, 1, 0));
  std::cout << k.transpose() << "\n";
  GiNaC::symbol a("a"), b("b");
  mathc::sym::quat const u{a, 0, 0, 0}, v{b, 0, 0, 0};
  std::cout << mathc::sym::hamilton(u, v)[0] << "\n";
  std::cout << mathc::proofs::to_string(mathc::proofs::verdict::proved) << "\n";
}
