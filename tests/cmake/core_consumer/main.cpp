// SPDX-License-Identifier: GPL-2.0-or-later
// tests/cmake/core_consumer/main.cpp: i^j = k, and x0*x0 = [1 0 0 0], with the numeric algebra alone.
#include "core/cb.hpp"
#include "core/hamilton.hpp"

#include <iostream>

int main() {
  // i^j = k; and x0*x0 = [sumsq(x0) 0 0 0] = [1 0 0 0], as U*U is [sumsq(U) 0 0 0].
  mathc::num::quat const i(0, 1, 0, 0), j(0, 0, 1, 0), x0(1, 0, 0, 0);
  std::cout << mathc::num::hamilton(i, j).transpose() << "\n" << mathc::num::cb(x0, x0).transpose() << "\n";
}
