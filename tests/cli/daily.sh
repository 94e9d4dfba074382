#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/daily.sh BINARY CASE: what a run tells a person at a glance, through the real binary.
#   failure_summary  a report of several identities names each unexpected one again before its last line, a
#                    line each of at most 100 columns; a report of one identity, or of none unexpected, does not
#   selection        -k EXPR, a folder of suites, --durations 0 listing every identity; a selection of nothing
#                    exits 5 (pytest's "no tests ran"), with the nearest names for a --filter typo
#   strict           --strict: a `holds` identity decided `numeric` (no counterexample, no proof) is unexpected, in the
#                    text, the exit status, JUnit and JSON; a proved one is not
#   verbosity        the default report of the shipped suites fits 100 columns and shows no details of an expected
#                    verdict; -v prints every line whole with every detail; -q only the unexpected and the summary;
#                    with 2>&1 into one file every identity is named once; unproved identities are named
#   doctest          doctest runs a page's console transcripts in its folder: a wrong output fails, naming the line,
#                    and --update writes what the command prints; the >>> transcripts still count
#   repl_load        repl --load FILE and the `load FILE` command bring a file's functions into the session; a file
#                    that cannot be read is an error, and the session goes on (exit 2 not at a terminal)
#   shards           4 shards merged (`merge`) give the report of one run, timings aside: JSON, JUnit, baseline and
#                    failure cache; GoogleTest's and Bazel's sharding environment picks the shard; a missing shard,
#                    files of two kinds or a bad environment exit 2
#   errors           every error of a suite file at once, each with "did you mean" where a word is near; CLI11's
#                    errors under the command's own prefix; prove's errors placed in the user's own argument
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
  *"  t.comm  refuted (expected holds): U=[0 1 0 0] V=[0 0 1 0] gives lhs - rhs = [0 0 0 2]"*) ;;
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
selection)
  mkdir suites
  printf 'suite alpha\nvars U V : quat\nholds cb_one: U*x0 == U*x0\nholds cb_two: U^x0 == U\nholds other: V == V\n' >suites/a.mcv
  printf 'suite beta\nvars U : quat\nholds cb_three: U == U\n' >suites/b.mcv
  printf 'not a suite' >suites/notes.txt
  out=$("$bin" run suites 2>/dev/null)
  [ $? = 0 ] || fail "run DIR: $out"
  case $out in *"4 identities: 4 ok"*) ;; *) fail "run DIR decides its suites: $out" ;; esac
  out=$("$bin" run suites -k 'cb and not two' 2>/dev/null)
  names=$(printf '%s\n' "$out" | awk '/  proved/ {print $1}' | tr '\n' ' ')
  [ "$names" = "alpha.cb_one beta.cb_three " ] || fail "-k 'cb and not two' selects [$names]"
  out=$("$bin" run suites -k 'zebra' 2>&1)
  [ $? = 5 ] || fail "-k matching nothing does not exit 5: $out"
  case $out in *"-k 'zebra' selects no identity"*) ;; *) fail "-k matching nothing: $out" ;; esac
  out=$("$bin" run suites --filter 'alpha.cb_on' 2>&1)
  [ $? = 5 ] || fail "--filter matching nothing does not exit 5: $out"
  case $out in *"the nearest: alpha.cb_one"*) ;; *) fail "--filter typo: $out" ;; esac
  out=$("$bin" run suites -k 'cb and' 2>&1)
  [ $? = 2 ] || fail "a malformed -k is not bad usage: $out"
  out=$("$bin" run suites --durations 0 2>/dev/null)
  [ "$(printf '%s\n' "$out" | sed -n '/^slowest 4:$/,$p' | grep -c ' s  ')" = 4 ] || fail "--durations 0: $out"
  out=$("$bin" run suites --durations 1 2>/dev/null)
  [ "$(printf '%s\n' "$out" | sed -n '/^slowest 1:$/,$p' | grep -c ' s  ')" = 1 ] || fail "--durations 1: $out"
  ;;
strict)
  printf 'suite s\nvars k : real\nholds root: k == 0 given sqrt(k) == -k\nholds easy: k + k == 2*k\n' >s.mcv
  "$bin" run s.mcv >/dev/null 2>&1 || fail "without --strict a numeric verdict passes"
  out=$("$bin" run s.mcv --strict 2>&1)
  [ $? = 1 ] || fail "--strict does not fail the run: $out"
  case $out in *"s.root  numeric  no counterexample"*"UNEXPECTED (expected holds)"*) ;; *) fail "text: $out" ;; esac
  case $out in *"  s.root  numeric (expected holds)"*) ;; *) fail "summary: $out" ;; esac
  case $out in *"2 identities: 1 ok, 1 unexpected, 0 errors (1 unproved)"*) ;; *) fail "count: $out" ;; esac
  [ "$("$bin" run s.mcv --strict --format junit 2>/dev/null | grep -c '<failure')" = 1 ] || fail "JUnit: not one failure"
  ok=$("$bin" run s.mcv --strict --format json 2>/dev/null |
       python3 -c 'import json, sys; print(" ".join(r["name"] + "=" + str(r["ok"]) for r in json.load(sys.stdin)["results"]))')
  [ "$ok" = "root=False easy=True" ] || fail "JSON ok: $ok"
  "$bin" run s.mcv --strict --filter s.easy >/dev/null 2>&1 || fail "--strict fails a proved identity"
  ;;
verbosity)
  unset MATHC_PROGRESS
  "$bin" run >default.txt 2>/dev/null || fail "the shipped suites do not pass"
  long=$(awk 'length($0) > 100' default.txt)
  [ -z "$long" ] || fail "default lines over 100 columns: $long"
  grep -q '^    ' default.txt && fail "details of expected verdicts by default: $(grep -m3 '^    ' default.txt)"
  count=$(grep -c '^[a-z_]*\.[a-z_.0-9]*  ' default.txt)
  total=$(tail -1 default.txt | cut -d' ' -f1)
  [ "$count" = "$total" ] || fail "$count identity lines for $total identities"
  "$bin" run -v >verbose.txt 2>/dev/null
  grep -q '^    replay: mathc-verify run --filter cb.associative ' verbose.txt || fail "-v has no replay line"
  grep -q '^    first found: ' verbose.txt || fail "-v has no first-found line"
  [ "$(tail -1 verbose.txt)" = "$(tail -1 default.txt)" ] || fail "-v changes the count"
  quiet=$("$bin" run -q 2>/dev/null)
  [ "$quiet" = "$(tail -1 default.txt)" ] || fail "-q of an all-pass run is more than its count: $quiet"
  "$bin" run -q -v >/dev/null 2>&1
  [ $? = 2 ] || fail "-q with -v is not a usage error"
  printf 'suite t\nvars U V : quat\nholds comm: U^V == V^U\nholds fine: U*x0 == U*x0\n' >t.mcv
  printf 'holds num: sin(sumsq(U))^2 + cos(sumsq(U))^2 == 1 + 0*U(0)\n' >>t.mcv
  "$bin" run t.mcv >both.txt 2>&1
  [ "$(grep -c 't.fine' both.txt)" = 1 ] || fail "with 2>&1 an identity is named twice: $(cat both.txt)"
  quiet=$("$bin" run -q t.mcv 2>/dev/null)
  case $quiet in *t.fine*) fail "-q names an identity that met its expectation: $quiet" ;; esac
  case $quiet in "t.comm  refuted  "*"UNEXPECTED (expected holds)"*"    replay: mathc-verify run t.mcv --filter t.comm"*) ;;
  *) fail "-q does not show the unexpected identity with its details: $quiet" ;; esac
  case $quiet in *"unproved:"*"  t.num: no counterexample in "*) ;; *) fail "the unproved identity is not named: $quiet" ;; esac
  ;;
errors)
  printf 'suite t\nvars U : quat\nhold a: U == U\nvars V : quaternion\nholds b: qinverse(U) == U\nholds c: U == Uu\n' >bad.mcv
  out=$("$bin" run bad.mcv 2>&1)
  [ $? = 2 ] || fail "a suite with errors does not exit 2: $out"
  for expected in "bad.mcv:3:1: error: expected 'suite', 'vars', 'let', 'mode', 'load', 'holds' or 'fails', got 'hold'; did you mean 'holds'?" \
                  "bad.mcv:4:10: error: unknown variable kind 'quaternion' (expected real, complex, quat or cquat); did you mean 'quat'?" \
                  "bad.mcv:5:10: error: undefined function 'qinverse'; did you mean 'qinv'?" \
                  "bad.mcv:6:15: error: undefined name 'Uu'; did you mean 'U'?" \
                  "bad.mcv: 4 errors"; do
    printf '%s\n' "$out" | grep -qxF "$expected" || fail "missing: $expected
in: $out"
  done
  for args in "run --trials abc" "run no-such-file.mcv" "run --format csv" "run -q -v" "prove"; do
    # shellcheck disable=SC2086
    out=$("$bin" $args 2>&1)
    [ $? = 2 ] || fail "$args does not exit 2: $out"
    command=$(printf '%s' "$args" | cut -d' ' -f1)
    case $out in "mathc-verify $command: error: "*) ;; *) fail "$args: not under the command's prefix: $out" ;; esac
  done
  out=$("$bin" prove 'U ** V == U' --vars 'U V : quat' 2>&1)
  case $out in "<identity>:1:4: error: expected an expression, got '*'"*"U ** V == U"*) ;; *) fail "prove's syntax error: $out" ;; esac
  out=$("$bin" prove 'U == V' --vars 'U : quat; V : quaternion' 2>&1)
  case $out in "<--vars>:1:15: error: unknown variable kind 'quaternion'"*"U : quat; V : quaternion"*) ;;
  *) fail "an error in --vars: $out" ;; esac
  ;;
doctest)
  mkdir page
  printf 'suite p\nvars U : quat\nholds a: U == U\n' >page/p.mcv
  printf '# A page\n\n```console\n$ mathc-verify run p.mcv\np.a  proved  (wrong)\n1 identities: 9 ok\n```\n\n    $ mathc-verify eval 1+1\n    ans = 3\n\n>>> 2*3\nans = 6\n' >page/page.md
  out=$("$bin" doctest page/page.md 2>&1)
  [ $? = 1 ] || fail "a page with wrong outputs does not exit 1: $out"
  case $out in *"page/page.md:4: mismatch in \$ mathc-verify run p.mcv"*"page/page.md:9: mismatch in \$ mathc-verify eval 1+1"*) ;;
  *) fail "the mismatches are not named: $out" ;; esac
  case $out in *"doctest: 1 passed, 2 failed"*) ;; *) fail "the count: $out" ;; esac
  "$bin" doctest --update page/page.md >/dev/null 2>&1 || fail "--update fails"
  grep -qx 'p.a  proved  (checked exactly at 3 random points)' page/page.md || fail "--update: $(cat page/page.md)"
  grep -qx '    ans = 2' page/page.md || fail "--update of an indented block: $(cat page/page.md)"
  out=$("$bin" doctest page/page.md 2>&1) || fail "after --update the page fails: $out"
  case $out in *"doctest: 3 passed, 0 failed"*) ;; *) fail "after --update: $out" ;; esac
  ;;
repl_load)
  printf 'function y = twice(x)\n  y = 2*x;\nend\n' >f.m
  out=$(printf 'twice(21)\n' | "$bin" repl --load f.m 2>&1)
  [ "$out" = "ans = 42" ] || fail "repl --load: $out"
  out=$(printf 'load f.m\ntwice(4)\nload missing.m\ntwice(5)\n' | "$bin" repl 2>&1)
  [ $? = 2 ] || fail "a load that fails does not make the exit status 2: $out"
  case $out in "ans = 8"*"missing.m: error: cannot read the file"*"ans = 10") ;; *) fail "load FILE: $out" ;; esac
  out=$("$bin" repl --load missing.m </dev/null 2>&1)
  [ $? = 2 ] || fail "repl --load of a missing file does not exit 2: $out"
  ;;
shards)
  printf 'suite a\nvars U V : quat\nholds t1: U^V^U == U^(V^U)\nfails t2: U^V == V^U\nholds t3: U*V == V*U\n'\
'holds t4: qinv(U)^U == x0\nfails t5: U^U° == x0\nholds t6: (U^V)° == V°^U°\n' >a.mcv
  printf 'suite b\nvars k : real\nholds u1: abs(k) == sqrt(k^2)\nholds u2: (k+1)^2 == k^2 + 2*k + 1\nfails u3: k == k + 1e-12\n'\
'holds u4: k*k == k^2\nholds u5: [k 1] == [k 2]\n' >b.mcv
  printf 'suite c\nvars U : quat\nholds w: U == \n' >c.mcv
  suites="a.mcv b.mcv c.mcv"
  "$bin" run $suites --format json >one.json
  "$bin" run $suites --format junit >one.xml
  "$bin" run a.mcv b.mcv --write-baseline one.base >/dev/null  # a suite that does not parse writes none
  for i in 1 2 3 4; do
    mkdir s$i
    (cd s$i && "$bin" run ../a.mcv ../b.mcv ../c.mcv --shard $i/4 --format json >r.json
     "$bin" run ../a.mcv ../b.mcv ../c.mcv --shard $i/4 --format junit >r.xml
     "$bin" run ../a.mcv ../b.mcv --shard $i/4 --write-baseline b.base >/dev/null)
  done
  "$bin" merge s1/r.json s3/r.json s2/r.json s4/r.json >m.json || fail "merge of JSON reports: $?"
  "$bin" merge s*/r.xml -o m.xml || fail "merge of JUnit reports: $?"
  "$bin" merge s*/b.base >m.base || fail "merge of baselines: $?"
  "$bin" merge s*/b.base.lastfailed >m.cache || fail "merge of failure caches: $?"
  # The shards name their suites from another folder, ../a.mcv where one run says a.mcv.
  python3 - <<'PYEOF' || fail "the merged reports differ from one run's"
import difflib, json, re
def report(path):
    d = json.loads(open(path).read().replace('../', ''))
    for r in d['results']:
        r['seconds'] = None
    return d
one, merged = report('one.json'), report('m.json')
assert len(one['results']) == 11 and one['summary'] == merged['summary'], (one['summary'], merged['summary'])
assert one == merged, [k for k in one if one[k] != merged[k]]
junit = lambda p: re.sub(r'(time|timestamp)="[^"]*"', '', open(p).read()).replace('../', '')
assert junit('one.xml') == junit('m.xml'), ''.join(difflib.unified_diff(junit('one.xml').splitlines(True), junit('m.xml').splitlines(True)))
assert open('one.base').read() == open('m.base').read(), 'baseline'
assert open('one.base.lastfailed').read() == open('m.cache').read() != '', 'failure cache'
PYEOF
  # More shards than identities: the empty ones merge too.
  "$bin" run a.mcv --filter 'a.t[12]' --format junit >two.xml
  for i in 1 2 3; do "$bin" run a.mcv --filter 'a.t[12]' --shard $i/3 --format junit >few$i.xml; done
  "$bin" merge few3.xml few1.xml few2.xml >few.xml || fail "merge with an empty shard: $?"
  [ "$(sed 's/ time="[^"]*"//g; s/ timestamp="[^"]*"//' two.xml)" = "$(sed 's/ time="[^"]*"//g; s/ timestamp="[^"]*"//' few.xml)" ] ||
    fail "an empty shard: $(diff two.xml few.xml)"
  # A test runner's shard: GoogleTest's (0-based), Bazel's with its status file.
  GTEST_TOTAL_SHARDS=4 GTEST_SHARD_INDEX=1 "$bin" run $suites --format json >env.json
  "$bin" run $suites --shard 2/4 --format json >flag.json
  python3 -c "import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); assert a['shard']==b['shard']=={'index':2,'count':4} and [r['name'] for r in a['results']]==[r['name'] for r in b['results']]" env.json flag.json ||
    fail "GTEST_SHARD_INDEX=1 of 4 is not --shard 2/4"
  TEST_TOTAL_SHARDS=2 TEST_SHARD_INDEX=0 TEST_SHARD_STATUS_FILE=$PWD/status "$bin" run $suites -q >/dev/null
  [ -f status ] || fail "TEST_SHARD_STATUS_FILE was not touched"
  out=$(GTEST_TOTAL_SHARDS=4 GTEST_SHARD_INDEX=4 "$bin" run $suites 2>&1)
  [ $? = 2 ] || fail "a shard index past the count: $out"
  out=$("$bin" merge s1/r.json s2/r.json s4/r.json 2>&1)
  [ $? = 2 ] && [[ $out == *"shard 3/4 is missing"* ]] || fail "a missing shard: $out"
  out=$("$bin" merge s1/r.json s2/r.xml 2>&1)
  [ $? = 2 ] && [[ $out == *"merge files of one kind"* ]] || fail "files of two kinds: $out"
  ;;
*)
  fail "no case $case"
  ;;
esac
[ "$failures" = 0 ]
