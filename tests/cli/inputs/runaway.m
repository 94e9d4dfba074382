// SPDX-License-Identifier: GPL-2.0-or-later
// tests/cli/inputs/runaway.m: runaway recursion (tests/cli/variants.cmake).
function y = f(n)
  y = f(n + 1);
end
f(1)
