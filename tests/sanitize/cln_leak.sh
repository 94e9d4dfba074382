#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/sanitize/cln_leak.sh BINARY: in the sanitizer build, runs commands that use GiNaC and CLN heavily with
# ASan's complete (slow) unwinder and only the precise suppression of CLN's static-initialiser string, so that
# lsan.supp's suppression of the whole of libcln hides nothing else. Any other leak fails it.
set -u
bin=$1
precise=$(mktemp)
trap 'rm -f "$precise"' EXIT
echo 'leak:cln::cl_prin_globals_init_helper' >"$precise"
export ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0
export LSAN_OPTIONS=suppressions=$precise:print_suppressions=0
failures=0
run() {
  local output
  output=$("$@" 2>&1 >/dev/null)
  local status=$?
  if [ "$status" = 23 ] || printf '%s' "$output" | grep -q 'LeakSanitizer'; then
    echo "FAILED: $* leaks:"
    printf '%s\n' "$output" | head -40
    failures=$((failures + 1))
  fi
}
run "$bin" eval 'q = cos(pi/6) <-> sin(pi/6)*[0.729 0.5607 0.3925]; q^[0 1.2 3.4 4.2]^q°; qinv([1+2i 3 4 5])'
run "$bin" expand 'qinv(U)*V' --vars 'U V : quat' --factor
run "$bin" matrix 'V/sumsq(V)' --wrt V --vars 'V : quat'
run "$bin" prove 'U^qinv(U) == x0' --vars 'U : quat' --trials 50
run "$bin" prove 'A^qinv(A) == x0' --vars 'A : cquat' --mode dual --trials 50
exit $((failures > 0))
