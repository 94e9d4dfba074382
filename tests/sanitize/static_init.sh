#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/sanitize/static_init.sh LEAKY_PROGRAM MATHC_VERIFY: in the sanitizer build, LeakSanitizer ignores what
# shared libraries allocate in their static initialisers (static_init.cpp), and nothing else: a leak after main
# has started, in the program's own initialisers or in a library's code called from main is reported. And the
# program itself, with GiNaC and CLN, leaks nothing without any suppression.
set -u
leaky=$1
program=$2
export ASAN_OPTIONS=detect_leaks=1
export LSAN_OPTIONS=print_suppressions=0
unset LEAKY_PROGRAM_INITIALISER
failures=0
fail() {
  echo "FAILED: $1"
  printf '%s\n' "$2" | head -30
  failures=$((failures + 1))
}
# expect MODE SIZE|none: LEAKY_PROGRAM MODE reports a leak of SIZE bytes and no other, or none at all.
expect() {
  local mode=$1 size=$2 output status
  output=$("$leaky" "$mode" 2>&1)
  status=$?
  local sizes
  sizes=$(printf '%s\n' "$output" | sed -n 's/^Direct leak of \([0-9]*\) byte.*/\1/p' | sort -u | tr '\n' ' ')
  if [ "$size" = none ]; then
    [ "$status" = 0 ] && [ -z "$sizes" ]
  else
    [ "$status" != 0 ] && [ "$sizes" = "$size " ]
  fi || fail "leaky_program $mode: status $status, leaks: $sizes" "$output"
}
expect none none
expect main 1234
expect library 555
LEAKY_PROGRAM_INITIALISER=1 expect initialiser 4321

# Commands that use GiNaC and CLN heavily (the matrix one is refused, with status 2). 23 is LeakSanitizer's status.
run() {
  local output status
  output=$("$program" "$@" 2>&1 >/dev/null)
  status=$?
  if [ "$status" = 23 ] || printf '%s' "$output" | grep -q LeakSanitizer; then
    fail "mathc-verify $*: status $status" "$output"
  fi
}
run eval 'q = cos(pi/6) <-> sin(pi/6)*[0.729 0.5607 0.3925]; q^[0 1.2 3.4 4.2]^q°; qinv([1+2i 3 4 5])'
run expand 'qinv(U)*V' --vars 'U V : quat' --factor
run matrix 'V/sumsq(V)' --wrt V --vars 'V : quat'
run prove 'U^qinv(U) == x0' --vars 'U : quat' --trials 50
run prove 'A^qinv(A) == x0' --vars 'A : cquat' --mode dual --trials 50
exit $((failures > 0))
