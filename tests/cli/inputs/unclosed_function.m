// SPDX-License-Identifier: GPL-2.0-or-later
// tests/cli/inputs/unclosed_function.m: a function without its end (tests/cli/variants.cmake).
function y = f(x)
  y = x;
