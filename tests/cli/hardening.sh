#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/hardening.sh BINARY CASE [enforced|unenforced]: the edges where the command once aborted, hung, left processes behind or
# printed a wrong number, each run through the real binary. A case passes when every check in it holds; each
# failed check prints what it ran and what came back. `unenforced` (the sanitizer build) skips the checks of
# the memory limit, which AddressSanitizer's shadow memory rules out.
set -u
bin=$1
case_name=$2
memory_limit=${3:-enforced}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0

. "$here/checks.sh"

cat >quick.mcv <<'EOF'
suite quick
vars U V : quat
holds conj_product: (U^V)° == V°^U°
holds x0_left: x0*V == [V(0) -V(1) -V(2) V(3)]
EOF

case $case_name in
aborts)
  # Defect 1: every failure to read is a message and exit 2, never `terminate` (exit 134).
  check 2 "cannot read baseline .*: cannot read the file: not a regular file \(a folder\)" "$bin" run quick.mcv --baseline "$work"
  printf '{"format": "mathc-verify-baseline", "version": 1, "identities": {"a": 1e999999}}' >huge.json
  check 2 "baseline huge.json is not JSON: .*number overflow" "$bin" run quick.mcv --baseline huge.json
  printf '{"format": "mathc-verify-baseline", "version": 1, "seed": 1e400, "identities": {}}' >seed.json
  check 2 "baseline seed.json is not JSON" "$bin" run quick.mcv --baseline seed.json
  # Files are regular files within the input limit: a device is refused before a byte is read.
  check 2 "/dev/zero: error: cannot read the file: not a regular file \(a character device\)" "$bin" run /dev/zero
  check 2 "/dev/zero: error: cannot read the file: not a regular file" "$bin" run quick.mcv --load /dev/zero
  check 2 "/dev/zero: error: cannot read the file: not a regular file" "$bin" doctest /dev/zero
  head -c 20000000 /dev/zero | tr '\0' ' ' >big.mcv
  check 2 "big.mcv: error: larger than the input limit of 16777216 bytes" "$bin" run big.mcv
  check 2 "big.mcv: error: larger than the input limit of 1024 bytes" "$bin" run quick.mcv --max-input 1K --load big.mcv
  check 2 "<stdin>: error: larger than the input limit of 65536 bytes" bash -c "'$bin' --max-input 64K eval </dev/zero"
  # The REPL reads a line at a time, each within the input limit: /dev/zero has no newline to stop at.
  check 2 "<stdin>:1: error: a line longer than the input limit of 16777216 bytes" bash -c "'$bin' repl </dev/zero"
  check 2 "<stdin>:2: error: a line longer than the input limit of 1024 bytes" \
    bash -c "{ echo 1+1; head -c 2000 /dev/zero | tr '\\0' 1; } | '$bin' --max-input 1K repl"
  check 2 "<stdin>:3: error: an input longer than the input limit of 1024 bytes" \
    bash -c "{ echo '['; printf '1 %.0s' \$(seq 300); echo; printf '1 %.0s' \$(seq 300); } | '$bin' --max-input 1K repl"
  check 2 "expected a size above 0" "$bin" --max-input 0 eval 1
  refute "terminate called|Aborted" "$bin" run quick.mcv --baseline "$work"
  ;;
options)
  # Defect 2: a bad number is refused with a plain message, never taken as 2^64-5, as no limit, or printed
  # as a 309-digit range.
  for cmd in run classify; do
    check 2 "--trials: expected a whole number from 0 to 1000000000000, got '-5'" "$bin" $cmd --trials -5
  done
  check 2 "--trials: expected a whole number" "$bin" prove 'U == U' --vars 'U : quat' --trials -5
  for t in nan inf -1 0 1e999 abc; do
    check 2 "--timeout: expected a number of seconds above 0, got '$t'" "$bin" run quick.mcv --timeout "$t"
    check 2 "--timeout: expected a number of seconds above 0" "$bin" expand 'U*V' --vars 'U V : quat' --timeout "$t"
  done
  check 2 "--jobs: expected a whole number from 0 to 4096, got '-1'" "$bin" run quick.mcv -j -1
  check 2 "--max-memory: expected a size above 0 such as 65536, 512M or 2G, got '2T'" "$bin" run quick.mcv --max-memory 2T
  refute "[0-9]{40}" "$bin" classify -j -1
  # More jobs than file descriptors allow: fewer workers, the same report.
  check 0 "2 identities: 2 ok" bash -c "ulimit -n 48; '$bin' run quick.mcv -j 4000 --trials 10"
  # Numbers are decimal: no hex, no nan; an expression that starts with '-' is the expression, not options.
  check 2 "--timeout: expected a number of seconds above 0, got '0x10'" "$bin" run quick.mcv --timeout 0x10
  check 2 "--max-terms: expected a number above 0, got 'nan'" "$bin" run quick.mcv --max-terms nan
  check 2 "--durations: expected a whole number from 0 to 1000000000000, got '-5'" "$bin" run quick.mcv --durations -5
  check 2 "<expand>:1:2: error: undefined name 'hU'" "$bin" expand '-hU' --vars 'U : quat'
  check 0 "^\[0\] = -U0$" "$bin" expand '-U' --vars 'U : quat'
  check 0 "^ans = \[-1 0 0 0\]$" "$bin" eval '-x0'
  check 0 "^ans = -5$" "$bin" eval -5
  check 1 "prove.identity  refuted" "$bin" prove '-U == U' --vars 'U : quat'
  check 0 "^\[0\]  -1" "$bin" matrix '-W' --wrt W --vars 'W : quat'
  # 0 jobs is one per core everywhere.
  check 0 "2 identities: 2 ok" "$bin" run quick.mcv -j 0
  check 0 "identities: [0-9]+ ok, 0 unexpected, 0 errors" "$bin" classify -j 0 --trials 50
  ;;
signals)
  # Defect 3: SIGINT and SIGTERM stop the workers, report what was decided, exit 130 and 143; nothing is left
  # running, so `run | cat` ends.
  cat >slow.mcv <<'EOF'
suite slow
vars A B C D E F G H I J : quat
holds quick: A^B == A^B
holds rebracketed: A^B^C^D^E^F^G^H^I^J == A^(B^(C^(D^(E^(F^(G^(H^(I^J)))))))) given sumsq(A) == 1
holds later: A == A
EOF
  for sig in INT TERM; do
    # With --max-terms 1e300, the case split expands the whole residual in GiNaC: minutes. One worker, so that
    # `later` waits behind it.
    "$bin" run "$work/slow.mcv" --jobs 1 --timeout 100 --max-terms 1e300 >out.txt 2>err.txt &
    pid=$!
    wait_for grep -q "slow.quick  *proved" err.txt || fail "SIG$sig: slow.quick was never decided"
    kill -$sig $pid
    wait $pid
    status=$?
    [ "$sig" = INT ] && expected=130 || expected=143
    [ "$status" = "$expected" ] || fail "SIG$sig: exit status $status, expected $expected"
    grep -q "slow.quick  *proved" out.txt || fail "SIG$sig: the decided identity is not reported: $(cat out.txt)"
    grep -q "1 identities: 1 ok" out.txt || fail "SIG$sig: no partial summary: $(cat out.txt)"
    grep -q "interrupted by SIG$sig: 1 of 3 identities decided" err.txt || fail "SIG$sig: $(cat err.txt)"
    wait_for no_leftovers || fail "SIG$sig: workers left running: $(leftovers)"
  done
  # kill -9 of the runner: its workers die with it, and `| cat` ends.
  start=$(date +%s)
  ( "$bin" run "$work/slow.mcv" --timeout 100 --max-terms 1e300 2>progress.txt | cat >/dev/null ) &
  pipeline=$!
  wait_for grep -q "slow.quick  *proved" progress.txt || fail "kill -9: slow.quick was never decided"
  pkill -9 -o -f -- "run $work/slow.mcv" || true
  wait $pipeline
  (( $(date +%s) - start < 120 )) || fail "run | cat did not end after kill -9"
  wait_for no_leftovers || fail "kill -9: workers left running: $(leftovers)"
  # kill -9 while the baseline is written: the old baseline or the new one, never a temporary left behind.
  "$bin" run quick.mcv --write-baseline base.json >/dev/null || fail "cannot write a baseline"
  for k in $(seq 30); do
    "$bin" run quick.mcv --trials 10 --write-baseline base.json >/dev/null 2>&1 &
    pid=$!
    sleep "0.0$((RANDOM % 10))"
    kill -9 $pid 2>/dev/null
    wait $pid 2>/dev/null
  done
  "$bin" run quick.mcv --trials 10 --write-baseline base.json >/dev/null || fail "the last baseline write"
  python3 -c "import json; json.load(open('base.json'))" 2>/dev/null || /usr/bin/python3 -c "import json; json.load(open('base.json'))" ||
    fail "base.json is not JSON after kill -9"
  ls base.json.tmp.* >/dev/null 2>&1 && fail "temporaries left: $(ls base.json.tmp.*)"
  wait_for no_leftovers || fail "baseline: workers left running: $(leftovers)"
  ;;
limits)
  # Defect 4: --timeout bounds everything done for an identity, expand and matrix included; exact arithmetic
  # refuses what it cannot finish; memory has a limit of its own.
  check 1 "prove.identity  error  <identity>:1:1: \^: 2\^1e\+300 has more than 2\^20 bits, too many to compute exactly" \
    "$bin" prove '2^1e300 == 2' --timeout 1
  squarings=k
  for k in $(seq 18); do squarings="($squarings)^2"; done
  check 1 "timed out after 0.75 s" "$bin" prove "$squarings == k" --vars 'k : real' --timeout 1
  check 2 "<expand>:1:1: error: \^: 1e\+300\^1e\+300 has more than 2\^20 bits" "$bin" expand '1e300^1e300'
  # Found by the fuzzer: a non-integer exponent goes through the integer power below it.
  check 2 "<expand>:1:2: error: \^: 2\^2.55556e\+11 has more than 2\^20 bits" "$bin" expand '-2^255555555555.55555555555'
  # ... and distributes it over a product, (2^1277777 * 2^(13/25))^1277777.5, which the bound of its base stops.
  check 2 "<expand>:1:2: error: \^: 2\^31944438/25 has more than 2\^20 bits" \
    "$bin" expand '-2^1277777.52^1277777.555555555555555555555555555555'
  check 2 "<expand>:1:1: error: \^: \(a number of 500002 bits\)\^7/2 has more than 2\^20 bits" "$bin" expand '(2^500000.5)^3.5'
  check 2 "<expand>:1:1: error: \^: \(a number of 300001 bits\)\^4000 has more than 2\^20 bits" \
    "$bin" expand '(2^300000+3*i)^4000'
  check 2 "mathc-verify expand: error: timed out after 1 s" \
    "$bin" expand '(U^V^U^V^U^V)^(U^V^U^V^U^V)^(U^V^U^V^U^V)' --vars 'U V : quat' --factor --timeout 1
  # A proof that times out: a new worker draws the exact random points the verdict then rests on, and the time
  # is both workers', within --timeout: the proof has three quarters of it.
  # eval, doctest and repl evaluate in their own process, under their own --timeout and --max-memory: 2^40
  # calls of fan-out functions end where they ran; the REPL goes on after an input that broke a limit.
  { printf 'function y = f0(x)\n  y = x;\nend\n'
    for k in $(seq 40); do printf 'function y = f%d(x)\n  y = f%d(x) + f%d(x);\nend\n' $k $((k - 1)) $((k - 1)); done
  } >fan.m
  check 2 "<stdin>:124:1: error: timed out after 1 s \(--timeout\)" bash -c "{ cat fan.m; echo 'f40(1)'; } | '$bin' eval --timeout 1"
  check 2 "timed out after 1 s \(--timeout\)" bash -c "{ cat fan.m; echo 'f40(1)'; echo 'y = 3'; } | '$bin' repl --timeout 1"
  check 2 "^y = 3$" bash -c "{ cat fan.m; echo 'f40(1)'; echo 'y = 3'; } | '$bin' repl --timeout 1"
  printf '>>> f = 1\nf = 1\n' >page.md
  check 0 "doctest: 1 passed, 0 failed" "$bin" doctest page.md --timeout 5
  if [ "$memory_limit" = enforced ]; then
    doubling="x = [1 1];"
    for k in $(seq 27); do doubling="$doubling x = [x x];"; done
    check 2 "error: out of memory \(--max-memory" "$bin" eval --max-memory 256M "$doubling 1"
    check 2 "^y = 3$" bash -c "printf '%s\ny = 3\n' '$doubling' | '$bin' repl --max-memory 256M"
    check 2 "error: out of memory \(--max-memory\)" bash -c "printf '%s\ny = 3\n' '$doubling' | '$bin' repl --max-memory 256M"
  fi
  # An identity's scope holds only the lets it uses: an unused, singular let makes no trial undefined, and
  # 1,000 lets under 1,000 identities are not a million evaluations and copies.
  printf 'suite lets\nvars U V : quat\nlet singular = qinv(U - U)\nlet used = U^V\nholds a: used == U^V\n' >lets.mcv
  check 0 "lets.a  proved" "$bin" run lets.mcv --trials 50
  refute "skipped" "$bin" run lets.mcv --trials 50
  printf 'suite lets\nvars U : quat\nlet broken = nowhere(U)\nholds a: U == U\n' >broken_let.mcv
  check 2 "broken_let.mcv:3:14: error: undefined function 'nowhere'" "$bin" run broken_let.mcv
  python3 -c "
print('suite many'); print('vars U V : quat')
for k in range(1000): print(f'let L{k} = U + {k}')
for k in range(1000): print(f'holds n{k}: U^V == U^V')" >many_lets.mcv
  check 0 "1000 identities: 1000 ok" "$bin" run many_lets.mcv --trials 1
  # list --expand is bounded as expand is.
  printf 'suite s\nvars U V : quat\nholds a: (U^V^U^V^U^V)^(U^V^U^V^U^V)^(U^V^U^V^U^V) == U\n' >wide.mcv
  check 2 "mathc-verify list: error: timed out after 1 s" "$bin" list --expand --format json --timeout 1 wide.mcv
  # A worse verdict that a limit decided is undecided against a baseline, not a regression.
  printf 'suite slowproof\nvars a b c d : real\nholds big: (a+b+c+d)^200 == (a+b+c+d)^199*a + (a+b+c+d)^199*(b+c+d)\n' >slowproof.mcv
  printf '{"format": "mathc-verify baseline", "version": 1, "identities": {"slowproof.big": {"expected": "holds", "verdict": "proved", "ok": true, "condition": null}}}' >proved.json
  check 0 "slowproof.big: proved -> numeric, undecided, not a regression: this run timed out after 0.75 s  UNDECIDED" \
    "$bin" run slowproof.mcv --baseline proved.json --trials 10 --max-terms 1e300 --timeout 1
  check 0 "baseline proved.json: 1 changed, 0 regressed" \
    "$bin" run slowproof.mcv --baseline proved.json --trials 10 --max-terms 1e300 --timeout 1
  # --timeout bounds the identity, both workers together (it took 4.1 s at --timeout 2), and the verdict says
  # that a limit decided it, so that a baseline calls its change undecided.
  "$bin" prove '(a+b+c+d)^200 == (a+b+c+d)^199*a + (a+b+c+d)^199*(b+c+d)' --vars 'a b c d : real' --trials 10 \
    --max-terms 1e300 --timeout 2 --format json >timed.json
  python3 -c "
import json; r = json.load(open('timed.json'))['results'][0]
assert r['seconds'] <= 2.3, r['seconds']
assert r['limit'] == 'timed out after 1.5 s', r['limit']" || fail "--timeout 2: $(cat timed.json)"
  # The exact random points the verdict rests on, as data: a set that grows with the degree bound (50 * 200).
  "$bin" prove '(a+b+c+d)^200 == (a+b+c+d)^199*a + (a+b+c+d)^199*(b+c+d)' --vars 'a b c d : real' --trials 10 \
    --max-terms 1e300 --timeout 1 --format json >points.json
  python3 -c "
import json; r = json.load(open('points.json'))['results'][0]
record = r['record']; e = record['exact_points']
assert r['verdict'] == 'numeric' and record['method'] == 'exact_points', r
assert (e['points'], e['range'], e['set_size'], e['degree'], e['bound_degree']) == (8, 10000, 20001, 200, 200), e
assert abs(e['error_probability'] / (200 / 20001) ** 8 - 1) < 1e-9, e
assert record['steps'][0] == {'step': 'stopped', 'why': 'timed out after 0.75 s'}, record['steps']" ||
    fail "--timeout 1, exact random points: $(cat points.json)"
  if [ "$memory_limit" = enforced ]; then
    # Arb and Calcium allocate through FLINT, whose failed allocation aborted a worker (signal 6) until the
    # checked allocator was installed as the worker starts.
    for m in 20M 24M 28M; do
      refute "signal 6|Aborted" "$bin" run "$here/../../proofs/suites/cquat.mcv" --filter cquat.det_reduces --max-memory $m
    done
    # A syntax tree of 8 million nodes, inside the input limit, runs out of address space: a message, exit 2,
    # as its destructor neither allocates nor recurses.
    head -c 16000000 /dev/zero | tr '\0' '+' | sed 's/+/1+/g' | head -c 16000000 >ones.m
    echo 1 >>ones.m
    check 2 "mathc-verify: error: out of memory" bash -c "ulimit -v 1000000; '$bin' eval <ones.m"
    check 2 "mathc-verify expand: error: exceeded the memory limit of 100 MiB \(--max-memory\)" \
      "$bin" expand '(a+b+c+d)^200' --vars 'a b c d : real' --max-memory 100M
    # The proof runs out of memory (--max-terms lets it try); the trials and exact random points still decide,
    # and say so.
    big='(a+b+c+d)^200 == (a+b+c+d)^199*a + (a+b+c+d)^199*(b+c+d)'
    check 0 "prove.identity  numeric .*exceeded the memory limit of 100 MiB \(--max-memory\); holds at 8 exact random points" \
      "$bin" prove "$big" --vars 'a b c d : real' --max-memory 100M --trials 10 --max-terms 1e300
    refute "bad_alloc" "$bin" prove "$big" --vars 'a b c d : real' --max-memory 100M --trials 10 --max-terms 1e300
    # Without it, the estimate of 5e120 terms, over a thousand times the limit, declines the expansion before it
    # starts.
    check 0 "error probability <= \(200/20001\)\^8 = 9.996e-17; not expanded: its residual is estimated at about 5.16e\+120 terms, over a thousand times --max-terms 100000" \
      "$bin" prove "$big" --vars 'a b c d : real' --trials 10
  fi
  check 2 "mathc-verify matrix: error: timed out after 1 s" \
    "$bin" matrix '(U^V^U^V^U^V)^(U^V^U^V^U^V)^(U^V^U^V^U^V)^W' --wrt W --vars 'U V W : quat' --timeout 1
  ;;
numerics)
  # Defect 5: no undefined conversion, no silent 0 or inf, inverses across the whole range of double.
  check 2 "<eval>:1:16: error: index 1e\+300 is out of range" "$bin" eval 'q=[1 2 3 4]; q(1e300)'
  check 2 "<eval>:1:18: error: index 1e\+300 is out of range" "$bin" eval 'q=[1 2 3 4]; q(0:1e300)'
  check 0 "^ans = \[1e-155 0 0 0\]$" "$bin" eval 'qinv([1e155 0 0 0])'
  check 0 "^ans = \[1e\+200 0 0 0\]$" "$bin" eval 'qinv([1e-200 0 0 0])'
  check 0 "^ans = \[5e\+199 -5e\+199 0 0\]$" "$bin" eval 'qinv([1e-200 1e-200 0 0])'
  check 0 "^ans = \[1e-200 0 0 0\]$" "$bin" eval 'cinv([1e200 0 0 0])'
  check 0 "^ans = \[1 0 0 0\]$" "$bin" eval 'unitV([1e200 0 0 0])'
  check 0 "^ans = \[0.707107 0 0 0.707107\]$" "$bin" eval 'unitV([1e-200 0 0 1e-200])'
  # Powers of two scale exactly: a complex quaternion's inverse far below 1 is the same inverse, scaled.
  check 0 "^ans = \[0 0 0 0\]$" "$bin" eval 'q = [1+1i 2 3-2i 4]; qinv(2^-700*q)*2^-700 - qinv(q)'
  check 0 "^ans = \[0 0 0 0\]$" "$bin" eval 'QuaternionMode(1); q = [1+1i 2 3-2i 4]; qinv(2^600*q)*2^600 - qinv(q)'
  check 2 "<eval>:1:11: error: overflow: a value beyond the range of double" "$bin" eval '[1 2 3 4]*(1e308*10)'
  check 2 "<eval>:1:10: error: overflow" "$bin" eval 'x=1e200; x*x - x*x'
  check 2 "<eval>:1:1: error: overflow" "$bin" eval '2^100000'
  check 2 "<eval>:1:1: error: number below the range of double, so it would be 0 '1e-400'" "$bin" eval '1e-400'
  check 0 "^ans = 1e-310$" "$bin" eval '1e-310'
  # An index of 1 - 2.5e-301, 1 in doubles, whose root Calcium reads in 85 ms: read once and refused, within the
  # timeout. Every trial read it again until the timeout ended them, and "timed out" was the error.
  check 1 "an index must be an integer constant: .* is not an integer \(about 1.00000\)" \
    "$bin" prove 'U((sqrt(1e300 + 1) - 1e150)*2e150) == U(1)' --vars 'U : quat'
  refute "nan|inf" "$bin" eval '[1 2 3 4]*(1e308*10)'
  # `matrix` takes only what is linear in --wrt, checked by structure (a polynomial of degree 1, 0 at V = 0): abs(W)
  # is sqrt(W0^2), whose derivative is constant wherever W0 != 0, and was once printed as a matrix.
  check 2 "^mathc-verify matrix: error: abs\(W\) is not linear in W: \[0\] is not a polynomial in W's components: it has sqrt\(W0\^2\)$" \
    "$bin" matrix 'abs(W)' --wrt W --vars 'W : quat'
  for e in 'abs(W(0))*W' 'sqrt(W(0)^2)*W' 'W*abs(W(0))/W(0)' 'unitV(W)' 'W/sumsq(W)' 'cos(W(0))*W' 'W*2^W(0)' \
    'W(0)^W(1)*W' '0^(W(1)-1)*W' 'W/0^W(1)' 'W*W(0)^-k'; do
    check 2 "^mathc-verify matrix: error: .* is not linear in W: \[0\] " "$bin" matrix "$e" --wrt W --vars 'k : real; W : quat'
  done
  check 0 "^\[0\]  sqrt\(k\^2\)" "$bin" matrix 'abs(k)*W' --wrt W --vars 'k : real; W : quat'
  # GiNaC's exceptions (`power::eval(): division by zero`) are our message, placed, exit 2.
  check 2 "^<matrix>:1:1: error: division by zero in component \[0\]$" "$bin" matrix 'V*0^(U(1)-1)' --wrt V --vars 'U V : quat'
  check 2 "^<matrix>:1:3: error: division by zero$" "$bin" matrix 'W*det([0^(W(1)-1) 1;1 1])' --wrt W --vars 'W : quat'
  check 2 "^mathc-verify matrix: error: --vars: c: division by zero$" "$bin" matrix 'W*c' --wrt W --vars 'W : quat; c = inv(0^(W(1)-1))'
  check 2 "^<matrix>:1:1: error: division by zero$" "$bin" matrix 'V/0' --wrt V --vars 'V : quat'
  for e in 'V*0^(U(1)-1)' 'W*det([0^(W(1)-1) 1;1 1])' '0^(W(1)-1)*W' 'W/0^W(1)' 'W(0)^W(1)'; do
    refute "power::|eval\(\)|pow\(0,0\)" "$bin" matrix "$e" --wrt W --vars 'U V W : quat'
  done
  # Found by fuzz_engine: a condition's sampling met GiNaC's pole_error, and a point solved onto a condition
  # leaked GiNaC's terms (LSan).
  for f in pole_error_given_sin_reciprocal leak_point_on_subs; do
    refute "power::|eval\(\)|LeakSanitizer" "$bin" run "$here/../fuzz/regressions/$f.mcv" --trials 50
  done
  # A library's exception met while expanding or proving is worded as ours, placed where it can be.
  check 2 "<expand>:1:1: error: division by zero" "$bin" expand '0^(W(1)-1)*W' --vars 'W : quat'
  check 2 "<expand>:1:3: error: division by zero" "$bin" expand 'W*det([0^(W(1)-1) 1;1 1])' --vars 'W : quat'
  for cmd in "expand '0^(W(1)-1)*W' --vars 'W : quat'" "prove 'W*det([0^(W(1)-1) 1;1 1]) == W' --vars 'W : quat'"; do
    refute "power::|eval\(\)|pow\(0,0\)" bash -c "'$bin' $cmd"
  done
  ;;
reproducible)
  # Defect 6: the same seed gives byte-identical JSON apart from timings, at any --jobs.
  strip() { sed -E 's/"seconds": ?[0-9.e+-]+/"seconds": 0/g' "$1"; }
  # Two processes, each with its own workers: GiNaC's term order differs between them, the report may not. The
  # time limit is generous, so that a slow machine (or the sanitizer build) gives each proof the time it needs.
  "$bin" run --jobs 1 --timeout 600 --format json >a.json
  "$bin" run --jobs 2 --timeout 600 --format json >b.json
  [ -s a.json ] && grep -q '"residual":\["' a.json || fail "no report with a residual"
  cmp -s <(strip a.json) <(strip b.json) || fail "--jobs 1 and --jobs 2 differ: $(diff <(strip a.json) <(strip b.json) | head -5)"
  ;;
static)
  # Defect 7: an undefined name is found before anything runs, with its place; chains of any length; a long
  # line is shown as an excerpt.
  printf 'suite t\nvars U : quat\nholds a: U == W\n' >undeclared.mcv
  check 2 "undeclared.mcv:3:15: error: undefined name 'W'" "$bin" run undeclared.mcv
  printf 'suite t\nvars U : quat\nholds a: U == frob(U)\n' >unknown.mcv
  check 2 "unknown.mcv:3:15: error: undefined function 'frob'" "$bin" run unknown.mcv
  check 2 "<identity>:1:6: error: undefined name 'W'\$" "$bin" prove 'U == W' --vars 'U : quat'
  { printf 'suite chain\nvars k : real\nholds long: '
    for k in $(seq 5000); do printf 'k+'; done
    printf '0 == 5000*k\n'; } >chain.mcv
  check 0 "chain.long  proved" "$bin" run chain.mcv
  { printf 'x = ['; for k in $(seq 300000); do printf '1 '; done; printf ')\n'; } >long.m
  check 2 "^\.\.\.1 1 1 1.* \)$" bash -c "'$bin' eval <long.m"
  [ "$(bash -c "'$bin' eval <long.m" 2>&1 | wc -c)" -lt 400 ] || fail "a long line is echoed whole"
  printf 'ab\xff = 3\n' >bad_utf8.m
  check 2 "<stdin>:1:3: error: invalid UTF-8 '\\\\xff'" bash -c "'$bin' eval <bad_utf8.m"
  ;;
*)
  echo "unknown case $case_name"
  exit 2
  ;;
esac
exit $((failures > 0))
