// SPDX-License-Identifier: GPL-2.0-or-later
// tests/cli/inputs/redefined.m: a function defined twice in one file (tests/cli/variants.cmake).
function y = f(x)
  y = x;
end

function y = f(x)
  y = 2*x;
end
