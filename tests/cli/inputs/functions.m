// SPDX-License-Identifier: GPL-2.0-or-later
// tests/cli/inputs/functions.m: a function file for `run --load` (tests/cli/variants.cmake).
function W = cbflip(U, V)
  W = [V(0) -V(1) -V(2) -V(3)] ^ [U(0) U(1) U(2) U(3)];
end
