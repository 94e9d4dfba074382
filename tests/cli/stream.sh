#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/stream.sh BIN SOURCE: `run` with its output not a terminal streams a line per identity to standard
# error as each is decided, and writes the report, in the suites' order, to standard output at the end.
set -uo pipefail
bin=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
unset MATHC_PROGRESS
"$bin" run "$source/proofs/suites/cb.mcv" --filter 'cb.x0*' --trials 50 --jobs 2 >"$work/out" 2>"$work/err"
[ $? = 0 ] || fail "run: $(cat "$work/err")"
# Each identity once on standard error, counted 1 to 5, in the order decided (not necessarily the suite's).
[ "$(grep -c '^\[[1-5]/5\] cb\.x0_[a-z_]*  \(proved\|refuted\|conditional\)$' "$work/err")" = 5 ] ||
  fail "standard error does not stream the 5 results: $(cat "$work/err")"
[ "$(sed 's/^\[\([0-9]*\)\/5\].*/\1/' "$work/err" | tr '\n' ' ')" = "1 2 3 4 5 " ] ||
  fail "the stream is not counted in order: $(cat "$work/err")"
# The report: no stream lines, the suite's order.
grep -q '^\[' "$work/out" && fail "the report has stream lines: $(cat "$work/out")"
[ "$(grep -v "^ " "$work/out" | cut -d' ' -f1 | head -5 | tr '\n' ' ')" = \
  "cb.x0_left cb.x0_right cb.x0_left_identity cb.x0_right_identity cb.x0_right_planar " ] ||
  fail "the report is not in the suite's order: $(cat "$work/out")"
# MATHC_PROGRESS=none turns it off.
MATHC_PROGRESS=none "$bin" run "$source/proofs/suites/cb.mcv" --filter 'cb.x0*' --trials 50 2>"$work/err2" >/dev/null
[ -s "$work/err2" ] && fail "MATHC_PROGRESS=none still streams: $(cat "$work/err2")"
echo "stream: results on standard error as decided, the report in order on standard output"
