#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/daily.sh BINARY CASE: what a run tells a person at a glance, through the real binary.
#   failure_summary  a report of several identities names each unexpected one again before its last line, a
#                    line each of at most 100 columns; a report of one identity, or of none unexpected, does not
set -u
bin=$(realpath "$1") case=$2
failures=0
fail() {
  echo "FAILED: $*"
  failures=$((failures + 1))
}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
export MATHC_PROGRESS=none

case $case in
failure_summary)
  printf 'suite t\nvars U V : quat\nholds comm: U^V == V^U\nholds fine: U*x0 == U*x0\nholds shape: U*[1 2 3] == U\nfails never: U == U\n' >t.mcv
  out=$("$bin" run t.mcv 2>&1)
  [ $? = 1 ] || fail "exit status: $out"
  summary=$(printf '%s\n' "$out" | sed -n '/^unexpected:$/,$p')
  expected_names=$(printf '%s\n' "$summary" | sed -n 's/^  \([a-z.]*\)  .*/\1/p' | tr '\n' ' ')
  [ "$expected_names" = "t.comm t.shape t.never " ] || fail "the summary names [$expected_names]: $out"
  case $summary in
  *"  t.comm  refuted (expected holds): U=[0 0 0 -1] V=[0 0 1 0] gives lhs - rhs = [0 2 0 0]"*) ;;
  *) fail "the refutation's line: $summary" ;;
  esac
  case $summary in *"  t.never  proved (expected fails)"*) ;; *) fail "the unexpected proof's line: $summary" ;; esac
  [ "$(printf '%s\n' "$summary" | tail -1 | cut -c1-13)" = "4 identities:" ] || fail "the count is not the last line: $summary"
  long=$(printf '%s\n' "$summary" | awk 'length($0) > 100')
  [ -z "$long" ] || fail "summary lines over 100 columns: $long"
  one=$("$bin" prove 'U^V == V^U' --vars 'U V : quat' 2>&1)
  case $one in *"unexpected:"*) fail "a report of one identity repeats it: $one" ;; esac
  printf 'suite ok\nvars U : quat\nholds a: U*x0 == U*x0\nfails b: U^U == x0\n' >ok.mcv
  fine=$("$bin" run ok.mcv 2>&1)
  case $fine in *"unexpected:"*) fail "a report with nothing unexpected has a summary: $fine" ;; esac
  ;;
*)
  fail "no case $case"
  ;;
esac
[ "$failures" = 0 ]
