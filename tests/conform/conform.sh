#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/conform/conform.sh BINARY PLUGIN_DIR SOURCE_DIR CASE: `mathc-verify conform` through the real binary.
#   usage          bad usage is exit 2 with a message naming what is wrong
#   plugin         a correct plugin exits 0; one with a bug exits 1 with a shrunk call and a replay line
#   only_hamilton  a plugin of mathc_hamilton alone: correct, 0; with a bug for large k, 1 and its replay
#   replay         the replay line printed reproduces the disagreement, and a good call replays as agreeing
#   formats        JSON (parsed) and JUnit (well-formed, a failure per disagreeing operator)
#   program        --exec: a correct program, a wrong one, one that stops answering
#   adapters       --list-adapters names them; eigen and boost run and show their conventions
#   suites         --suites: the suites under a correct plugin behave as with the reference; under a buggy one, the
#                  identities that use its operator fail
#   isolation      a plugin that crashes, or never returns, is an error naming its function, never conform's crash
#                  or hang
#   table          the table of docs/conform.md is what the tool prints (SymPy and Boost present)
set -u
bin=$(realpath "$1") plugins=$2 src=$3 case=$4
failures=0
fail() {
  echo "FAILED: $*"
  failures=$((failures + 1))
}
# expect STATUS PATTERN ARGS...: runs the binary, checks its exit status and that its output matches PATTERN.
expect() {
  local status=$1 pattern=$2
  shift 2
  local out code
  out=$("$bin" "$@" 2>&1)
  code=$?
  [ "$code" = "$status" ] || fail "exit $code, not $status: mathc-verify $*"$'\n'"$out"
  printf '%s\n' "$out" | grep -Eq -- "$pattern" || fail "no /$pattern/ in the output of mathc-verify $*:"$'\n'"$out"
}
program="python3 $src/tests/conform/hamilton_program.py"

case $case in
usage)
  expect 2 "conform: error: name an implementation" conform
  expect 2 "no operator 'hamiltn'; the operators are hamilton cb" conform --plugin "$plugins/conform-good.so" --op hamiltn
  expect 2 "cannot load the plugin /nonexistent.so" conform --plugin /nonexistent.so
  expect 2 "no adapter 'octave'" conform --adapter octave
  expect 2 "--at: argument 2 of hamilton takes 4 numbers" conform --plugin "$plugins/conform-good.so" --op hamilton --at '1 2 3 4; 1 2'
  expect 2 "--at: 'x' in argument 1 is not a finite number" conform --plugin "$plugins/conform-good.so" --op qinv --at '1 x 3 4'
  expect 2 "--at replays one call" conform --plugin "$plugins/conform-good.so" --at '1 2 3 4'
  expect 2 "mode" conform --plugin "$plugins/conform-good.so" --mode triple
  ;;
plugin)
  expect 0 "conform: 0 of 15 operator test\(s\) disagree" conform --plugin "$plugins/conform-good.so" --calls 100
  expect 0 "^  hamilton +agrees +[0-9]+ calls.*U\^V \(ij = k\), w x y z order" conform --plugin "$plugins/conform-good.so" --calls 100
  expect 0 "qinv +agrees .*at 0: undefined" conform --plugin "$plugins/conform-good.so" --calls 100 --op qinv
  expect 0 "cqinv \(dual\) +agrees .*at Ar = 0: undefined" conform --plugin "$plugins/conform-good.so" --calls 100 --op cqinv
  expect 1 "^  hamilton\(\[0 0 0 -?1\], \[0 -?1 0 0\]\)$" conform --plugin "$plugins/conform-sign.so" --op hamilton
  expect 1 "qinv +DISAGREES .*at 0: 0" conform --plugin "$plugins/conform-null.so" --op qinv
  expect 1 "a value where the reference is undefined" conform --plugin "$plugins/conform-null.so" --op qinv
  expect 1 "U\^V \(ij = k\), x y z w order" conform --plugin "$plugins/conform-order.so" --op hamilton
  ;;
only_hamilton)
  expect 0 "^  hamilton +agrees" conform --plugin "$plugins/conform-only_hamilton.so"
  expect 0 "^not provided: cb conj qinv cinv unitV sumsq dot chamilton ccb cqinv det$" conform --plugin "$plugins/conform-only_hamilton.so"
  expect 1 "^  hamilton\(\[0 0 0 -?1\], \[0 0 0 2e\+06\]\)$" conform --plugin "$plugins/conform-only_hamilton_large_k.so"
  expect 1 "replay: mathc-verify conform --plugin .*conform-only_hamilton_large_k.so --op hamilton --at '0 0 0 -?1; 0 0 0 2e\+06'" \
    conform --plugin "$plugins/conform-only_hamilton_large_k.so"
  expect 1 "^conform: 1 of 1 operator test\(s\) disagree with the reference$" conform --plugin "$plugins/conform-only_hamilton_large_k.so"
  ;;
replay)
  line=$("$bin" conform --plugin "$plugins/conform-large_k.so" --op hamilton | sed -n 's/^  replay: mathc-verify //p')
  [ -n "$line" ] || fail "no replay line"
  out=$(eval "\"$bin\" $line" 2>&1)
  code=$?
  [ "$code" = 1 ] || fail "the replay exits $code, not 1: $line"$'\n'"$out"
  case $out in *"DISAGREES: a component beyond the tolerance: component 0"*) ;; *) fail "replay: $out" ;; esac
  expect 0 "^  implementation  \[-10 7 0 -1\]$" conform --plugin "$plugins/conform-large_k.so" --op hamilton --at '1 2 3 4; 0 1 0 2'
  expect 0 "^  reference       \[-10 7 0 -1\]$" conform --plugin "$plugins/conform-large_k.so" --op hamilton --at '1 2 3 4; 0 1 0 2'
  expect 1 "DISAGREES: a value where the reference is undefined" conform --plugin "$plugins/conform-null.so" --op qinv --at '0 0 0 0'
  expect 0 "cqinv\(\[1 0 0 0\] \+ 1i\*\[0 0 0 0\]\)" conform --plugin "$plugins/conform-good.so" --op cqinv --mode dual --at '1 0 0 0 0 0 0 0'
  ;;
formats)
  json=$("$bin" conform --plugin "$plugins/conform-sign.so" --op hamilton,conj --format json)
  [ $? = 1 ] || fail "the JSON run does not exit 1"
  checked=$(printf '%s' "$json" | python3 -c '
import json, sys
d = json.load(sys.stdin)
assert d["format"] == "mathc-verify-conform" and d["version"] == 1, d
i = d["implementations"][0]
ops = {o["op"]: o for o in i["operators"]}
h = ops["hamilton"]
assert not i["passed"] and not h["agrees"] and ops["conj"]["agrees"], i
f = h["failures"][0]
assert len(h["failures"]) == 1 and f["mismatch"] == "value" and f["component"] == 2, h["failures"]
assert all(abs(x) <= 1 for a in f["shrunk"]["args"] for x in a), f["shrunk"]
assert f["replay"].startswith("mathc-verify conform --plugin "), f["replay"]
assert ops["conj"]["failures"] == [] and ops["conj"]["conventions"][0]["storage"] == ["wxyz"]
print("ok")' 2>&1)
  [ "$checked" = ok ] || fail "JSON: $checked"
  junit=$("$bin" conform --plugin "$plugins/conform-sign.so" --op hamilton,conj --format junit)
  printf '%s' "$junit" | xmllint --noout - || fail "JUnit is not well-formed XML"
  [ "$(printf '%s' "$junit" | grep -c '<failure ')" = 1 ] || fail "JUnit: not one failure: $junit"
  case $junit in *'<testsuites name="mathc-verify conform" tests="2" failures="1">'*) ;; *) fail "JUnit head: $junit" ;; esac
  ;;
program)
  expect 0 "hamilton +agrees" conform --exec "$program" --calls 50
  expect 1 "hamilton +DISAGREES" conform --exec "$program wrong" --calls 50
  expect 1 "replay: mathc-verify conform --exec '.*hamilton_program.py wrong' --op hamilton --at" conform --exec "$program wrong" --calls 50
  expect 2 "did not answer within 1" conform --exec "$program silent" --timeout 1
  expect 2 "answered a line that is not JSON: hello" conform --exec "$program garbage"
  ;;
adapters)
  expect 0 "^eigen +Eigen's Eigen::Quaterniond" conform --list-adapters
  expect 0 "^boost +Boost.Math's boost::math::quaternion<double>" conform --list-adapters
  expect 0 "^sympy +SymPy's Quaternion" conform --list-adapters
  expect 1 "hamilton +DISAGREES .*U\^V \(ij = k\), x y z w order" conform --adapter eigen --calls 100
  expect 1 "qinv +DISAGREES .*at 0: 0" conform --adapter eigen --calls 100
  if "$bin" conform --list-adapters | grep -q '^boost .*not installed'; then
    echo "boost adapter not built: skipped"
  else
    expect 0 "hamilton +agrees .*U\^V \(ij = k\), w x y z order" conform --adapter boost --op hamilton --calls 100
  fi
  ;;
suites)
  expect 0 "^conform --suites: [0-9]+ identities, 200 trials each, under .*conform-good.so: [0-9]+ as with the reference, 0 differ$" \
    conform --plugin "$plugins/conform-good.so" --suites
  # cb.transform is U*V == (x0*V)^(U*x0): the Hamilton product with its sign error makes it fail; the identities of
  # cb.mcv written with * alone are untouched.
  expect 1 "^  cb.transform  FAILS with .*conform-sign.so at U=.*; holds in [0-9]+ trials with the reference$" \
    conform --plugin "$plugins/conform-sign.so" --suites "$src/proofs/suites/cb.mcv"
  expect 1 ": 15 as with the reference, 1 differ$" conform --plugin "$plugins/conform-sign.so" --suites "$src/proofs/suites/cb.mcv"
  expect 2 "runs the suites under one implementation" conform --plugin "$plugins/conform-good.so" --adapter eigen --suites
  # run --impl is the same, by the run command: a plugin, an adapter or a program.
  expect 1 "^  cb.transform  FAILS with .*conform-sign.so" run --impl "$plugins/conform-sign.so" "$src/proofs/suites/cb.mcv"
  expect 0 ": 16 as with the reference, 0 differ$" run --impl "$program" "$src/proofs/suites/cb.mcv" --trials 50
  expect 1 "under eigen: " run --impl eigen "$src/proofs/suites/rotation.mcv"
  ;;
isolation)
  expect 2 "^mathc-verify conform: error: the implementation crashed \(signal 11, Segmentation fault\) in the plugin's mathc_qinv$" \
    conform --plugin "$plugins/conform-crash.so" --op qinv
  expect 2 "^mathc-verify conform: error: the plugin's mathc_cb did not return within 1 s \(--timeout\); it was stopped$" \
    conform --plugin "$plugins/conform-hang.so" --op cb --timeout 1
  expect 2 "^mathc-verify run: error: the implementation crashed .* in the plugin's mathc_qinv$" \
    run --impl "$plugins/conform-crash.so" "$src/proofs/suites/inverse.mcv"
  expect 0 "^  agrees$" conform --plugin "$plugins/conform-crash.so" --op qinv --at '1 2 3 4'
  ;;
table)
  # In the page's folder, as `mathc-verify doctest` runs it.
  MATHC_PROGRESS=none bash "$src/tests/cli/doc_commands.sh" "$bin" "$src/docs" "$src/docs/conform.md" || fail "docs/conform.md"
  ;;
*)
  fail "no case $case"
  ;;
esac
[ "$failures" = 0 ]
