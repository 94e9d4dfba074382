#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/evidence.sh BIN: a counterexample as the text and JSON reports show it, each value checked by hand.
set -uo pipefail
bin=$1
failed=0
# check PATTERN ARGS...: `mathc-verify ARGS` exits 1 and prints a line matching the extended regular expression.
check() {
  local pattern=$1 out
  shift
  out=$("$bin" "$@" 2>&1)
  local status=$?
  if [ "$status" != 1 ] || ! grep -Eq -- "$pattern" <<<"$out"; then
    echo "FAILED: mathc-verify $* (exit $status): no line matching: $pattern"
    echo "$out"
    failed=1
  fi
}

# U = k, V = j: U^V = kj = -i and V^U = jk = i.
quats=(prove 'U^V == V^U' --vars 'U V : quat' --replay 'U=0,0,0,1;V=0,0,1,0')
check '^prove.identity  refuted  U=\[0 0 0 1\] V=\[0 0 1 0\] gives lhs - rhs = \[0 -2 0 0\]  UNEXPECTED' "${quats[@]}"
check '^    lhs = \[0 -1 0 0\], rhs = \[0 1 0 0\]$' "${quats[@]}"
check '"difference":\["0","-2","0","0"\],"lhs":\["0","-1","0","0"\],"rhs":\["0","1","0","0"\]' "${quats[@]}" --format json

# z = 1i*k and w = i: z^w = 1i*(ki) = 1i*j and w^z = 1i*(ik) = -1i*j. A scalar part z(0) = 0.5i adds
# 0.5i*w = 0.5i*i to both sides: the element 1i/2, which Math-c would misread written 1/2i.
check 'gives lhs - rhs = \[0 0 2i 0\]' prove 'z^w == w^z' --vars 'z w : cquat' --replay 'z=0|0,0|0,0|0,0|1;w=0|0,1|0,0|0,0|0'
check '^    lhs = \[0 0 1i 0\], rhs = \[0 0 -1i 0\]$' prove 'z^w == w^z' --vars 'z w : cquat' \
  --replay 'z=0|0,0|0,0|0,0|1;w=0|0,1|0,0|0,0|0'
check '^    lhs = \[0 1i/2 1i 0\], rhs = \[0 1i/2 -1i 0\]$' prove 'z^w == w^z' --vars 'z w : cquat' \
  --replay 'z=0|0.5,0|0,0|0,0|1;w=0|0,1|0,0|0,0|0'

# Unshrunk doubles are long rationals. U^V - V^U is 2 (u x v) for the vector parts u = (0.2, 0.3, 0.7) and
# v = (0, 0, 2.1): 2 (0.63, -0.42, 0) = (1.26, -0.84, 0), up to the doubles' rounding.
check 'gives lhs - rhs = \[0 [0-9]+/[0-9]+ -[0-9]+/[0-9]+ 0\] ≈ \[0 1.26 -0.84 0\]' \
  prove 'U^V == V^U' --vars 'U V : quat' --replay 'U=0.1,0.2,0.3,0.7;V=1.3,0,0,2.1'
exit $failed
