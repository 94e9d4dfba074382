#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/security.sh BINARY CASE: what a suite, baseline, cache or output someone else prepared can make the
# real binary do (docs/security.md): write nowhere but where it was asked, read nothing into a report that it
# was not meant to, and never block. Each case passes when every check in it holds.
set -u
bin=$1
case_name=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0
. "$here/checks.sh"

cat >bad.mcv <<'EOF'
suite bad
vars U : quat
holds doubled: U == 2*U
EOF
echo "the victim's contents" >victim

# The victim file still holds what it held.
intact() { [ "$(cat victim)" = "the victim's contents" ] || fail "$1: the victim was written: $(cat victim)"; }

case $case_name in
writes)
  # A link planted at the cache's old temporary name, or at the cache, is never written through.
  ln -s victim .mathc-verify-lastfailed.tmp
  check 1 "1 unexpected" "$bin" run bad.mcv --trials 10
  intact "the cache's temporary"
  rm .mathc-verify-lastfailed .mathc-verify-lastfailed.tmp
  ln -s victim .mathc-verify-lastfailed
  check 1 "warning: cannot write the failure cache .mathc-verify-lastfailed: not a regular file \(a symbolic link\)" \
    "$bin" run bad.mcv --trials 10
  intact "the cache"
  rm .mathc-verify-lastfailed
  # --write-baseline refuses anything but a regular file or a new name, before the run.
  ln -s victim link.json
  check 2 "error: cannot write baseline link.json: not a regular file \(a symbolic link\)" \
    "$bin" run bad.mcv --write-baseline link.json
  intact "--write-baseline through a link"
  mkfifo fifo.json
  check 2 "error: cannot write baseline fifo.json: not a regular file \(a FIFO\)" "$bin" run bad.mcv --write-baseline fifo.json
  check 2 "error: cannot write baseline /dev/null: not a regular file \(a character device\)" \
    "$bin" run bad.mcv --write-baseline /dev/null
  ls link.json.tmp.* fifo.json.tmp.* >/dev/null 2>&1 && fail "temporaries left behind"
  # A planted link at a temporary name of the baseline writer is never followed either.
  for k in $(seq 0 20); do ln -sf victim "base.json.tmp.$$.$k"; done
  check 1 "1 unexpected" "$bin" run bad.mcv --trials 10 --write-baseline base.json
  intact "the baseline's temporary"
  python3 -c "import json; json.load(open('base.json'))" || fail "base.json is not JSON"
  ;;
baselines)
  # A hostile baseline's conditions are compared in linear time with bounded depth: no crash, no stall.
  cat >cond.mcv <<'EOF'
suite cond
vars U V : quat
holds x0_right: U*x0 == U
EOF
  "$bin" run cond.mcv --trials 10 --write-baseline base.json >/dev/null
  grep -q '"condition": "U3"' base.json || fail "no condition to tamper with: $(cat base.json)"
  deep="$(printf '(%.0s' $(seq 20000))U3$(printf ')%.0s' $(seq 20000))"
  for hostile in "$deep" '2^(2^30)*U3' '2^1073741824*U3' '2*U3'; do
    python3 -c "
import json, sys
d = json.load(open('base.json'))
d['identities']['cond.x0_right']['condition'] = sys.argv[1]
json.dump(d, open('hostile.json', 'w'))" "$hostile"
    # A nonzero constant factor, however large, does not change where a condition holds.
    if [ "$hostile" = '2*U3' ] || [ "$hostile" = '2^1073741824*U3' ]; then
      check 1 "baseline hostile.json: 0 changed, 0 regressed" timeout 20 "$bin" run cond.mcv --trials 10 --baseline hostile.json
    else
      check 1 "cond.x0_right: condition .* -> U3" timeout 20 "$bin" run cond.mcv --trials 10 --baseline hostile.json
    fi
  done
  ;;
reads)
  # A suite loads only .m files in its own folder (or an --allow-load one); nothing else reaches a report.
  mkdir -p shared/sub
  printf 'suite env\nload /proc/self/environ\nvars U : quat\nholds x: U == U\n' >shared/env.mcv
  printf 'suite up\nload ../outside.m\nvars U : quat\nholds x: U == U\n' >shared/up.mcv
  ln -s /proc/self/environ shared/env.m
  printf 'suite link\nload env.m\nvars U : quat\nholds x: U == U\n' >shared/link.mcv
  printf 'SECRET_TOKEN=hunter2\n' >shared/secret.txt
  printf 'suite txt\nload secret.txt\nvars U : quat\nholds x: U == U\n' >shared/txt.mcv
  printf 'function y = f(x)\n  y = 2*x;\nend\n' >outside.m
  printf 'function y = g(x)\n  y = 3*x;\nend\n' >shared/sub/inside.m
  printf 'suite ok\nload sub/inside.m\nvars U : quat\nholds x: g(U) == 3*U\n' >shared/ok.mcv
  export MATHC_SECRET=hunter2
  for format in text json junit; do
    for s in env up link txt; do
      refute "hunter2|MATHC_SECRET" "$bin" run shared/$s.mcv --format $format
    done
  done
  check 2 "shared/env.mcv:2:6: error: cannot load '/proc/self/environ': a suite loads only Math-c definitions, files named \*.m" \
    "$bin" run shared/env.mcv
  check 2 "shared/up.mcv:2:6: error: cannot load 'shared/../outside.m': outside the suite's folder \(--allow-load FOLDER allows another\)" \
    "$bin" run shared/up.mcv
  check 2 "outside the suite's folder" "$bin" run shared/link.mcv
  check 2 "a suite loads only Math-c definitions" "$bin" run shared/txt.mcv
  check 0 "1 identities: 1 ok" "$bin" run shared/ok.mcv
  check 0 "1 identities: 1 ok" "$bin" --allow-load . run shared/up.mcv
  # Even where a folder allows it, a file with a NUL byte is not Math-c source, and none of it is shown.
  check 2 "cannot read 'shared/env.m': not Math-c source: a NUL byte at line 1" "$bin" --allow-load /proc run shared/link.mcv
  refute "hunter2" "$bin" --allow-load /proc run shared/link.mcv
  # A FIFO (or a device) is refused at once, as a suite, a load, a baseline, a doctest page or a cache.
  mkfifo fifo.mcv fifo.m fifo.json fifo.md
  check 2 "fifo.mcv: error: cannot read the file: not a regular file \(a FIFO\)" "$bin" run fifo.mcv
  check 2 "fifo.m: error: cannot read the file: not a regular file \(a FIFO\)" "$bin" run bad.mcv --load fifo.m
  check 2 "cannot read baseline fifo.json: cannot read the file: not a regular file \(a FIFO\)" \
    "$bin" run bad.mcv --baseline fifo.json
  check 2 "fifo.md: error: cannot read the file: not a regular file \(a FIFO\)" "$bin" doctest fifo.md
  check 2 "fifo.m: error: cannot read the file: not a regular file \(a FIFO\)" "$bin" prove 'U == U' --vars 'U : quat' --variant fifo.m
  rm -f .mathc-verify-lastfailed
  mkfifo .mathc-verify-lastfailed
  check 1 "1 unexpected" "$bin" run bad.mcv --trials 10 --last-failed
  rm .mathc-verify-lastfailed
  ln -s /dev/zero .mathc-verify-lastfailed
  check 1 "1 unexpected" "$bin" run bad.mcv --trials 10 --last-failed
  rm .mathc-verify-lastfailed
  ;;
output)
  # Output that is lost is an error, exit 2, whatever the command; a closed pipe does not lose a baseline.
  for cmd in "eval 1+1" "expand U*V --vars 'U V : quat'" "prove 'U == U' --vars 'U : quat'" "list" "run bad.mcv --trials 10"; do
    check 2 "error: cannot write the output" bash -c "'$bin' $cmd >/dev/full"
    check 2 "error: cannot write the output: standard output is closed" bash -c "'$bin' $cmd >&-"
  done
  # A report larger than a pipe holds, to a reader that stops at once.
  { echo "suite many"; echo "vars U V : quat"; for k in $(seq 300); do echo "holds n$k: U^V == U^V"; done; } >many.mcv
  bash -c "'$bin' run many.mcv --trials 1 --write-baseline piped.json --format json 2>err.txt | head -c 1 >/dev/null"
  python3 -c "import json; d = json.load(open('piped.json')); assert len(d['identities']) == 300" ||
    fail "the baseline asked for is lost to a closed pipe"
  grep -q "cannot write the output" err.txt || fail "a closed pipe is not reported: $(cat err.txt)"
  ;;
reports)
  # Bytes from a suite reach no report raw: malformed UTF-8, noncharacters and escape sequences are replaced.
  printf 'suite s\xff\nvars U : quat\nholds x: U == U\n' >utf8.mcv
  printf 'suite s\nvars U : quat\nholds x\xef\xbf\xbe: U == U\n' >nonchar.mcv
  printf 'suite s\nvars U : quat\nholds x: U == U \x1b]0;owned\x07\x1b[31m\n' >escape.mcv
  printf 'suite s\nvars U : quat\nholds x: U == \xc2\x9b31m\n' >c1.mcv
  for s in utf8 nonchar escape c1; do
    check 2 "error" "$bin" run $s.mcv
    "$bin" run $s.mcv --format junit >$s.xml 2>/dev/null
    python3 -c "import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])" $s.xml || fail "$s: ill-formed JUnit"
    "$bin" run $s.mcv --format json >$s.json 2>/dev/null
    python3 -c "import sys, json; json.load(open(sys.argv[1], encoding='utf-8'))" $s.json || fail "$s: ill-formed JSON"
    for format in text junit; do
      "$bin" run $s.mcv --format $format >out.txt 2>&1
      LC_ALL=C grep -q $'\x1b\|\x07\|\xc2\x9b' out.txt && fail "$s: raw control bytes reach the $format output"
    done
  done
  check 2 "utf8.mcv:1:8: error: invalid UTF-8 in a name" "$bin" run utf8.mcv
  check 2 "nonchar.mcv:3:8: error: a noncharacter in a name" "$bin" run nonchar.mcv
  ;;
*)
  echo "unknown case $case_name"
  exit 2
  ;;
esac
exit $((failures > 0))
