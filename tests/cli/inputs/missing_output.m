// SPDX-License-Identifier: GPL-2.0-or-later
// tests/cli/inputs/missing_output.m: a function that never sets its output (tests/cli/variants.cmake).
function W = f(U)
  V = U;
end
f(1)
