// SPDX-License-Identifier: GPL-2.0-or-later
// tests/cli/inputs/wrong_arity.m: a call with the wrong number of arguments (tests/cli/variants.cmake).
function W = f(U, V)
  W = U;
end
f(1, 2, 3)
