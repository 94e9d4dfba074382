#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/last_failed.sh BIN: `run --last-failed` decides what failed last time, and the cache follows the runs:
# mended identities leave it, a run of a part keeps the rest, nothing left means everything is decided again.
set -uo pipefail
bin=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
cd "$work" || exit 1
export MATHC_PROGRESS=none
printf 'suite t\nvars U V : quat\nholds a: U^V == V^U\nholds b: U + V == V + U\nfails c: U*V == V*U\nholds d: U*V == V*U\n' >t.mcv
decided() { grep -v '^ ' | grep -v ' identities: ' | grep -v '^unexpected:$' | cut -d' ' -f1 | tr '\n' ' '; }

"$bin" run t.mcv --trials 20 >/dev/null
[ "$(cat .mathc-verify-lastfailed | tr '\n' ' ')" = "t.a t.d " ] || fail "the cache: $(cat .mathc-verify-lastfailed)"
[ "$("$bin" run t.mcv --trials 20 --last-failed | decided)" = "t.a t.d " ] || fail "--last-failed did not decide t.a and t.d"
sed -i 's/holds a: U^V == V^U/holds a: U^V == U^V/' t.mcv
[ "$("$bin" run t.mcv --trials 20 --lf | decided)" = "t.a t.d " ] || fail "--lf did not decide t.a and t.d again"
[ "$(cat .mathc-verify-lastfailed)" = "t.d" ] || fail "t.a, mended, is still in the cache: $(cat .mathc-verify-lastfailed)"
sed -i 's/holds d: U\*V == V\*U/holds d: U*V == U*V/' t.mcv
"$bin" run t.mcv --trials 20 --filter t.b >/dev/null
[ "$(cat .mathc-verify-lastfailed)" = "t.d" ] || fail "a run of t.b forgot t.d: $(cat .mathc-verify-lastfailed)"
"$bin" run t.mcv --trials 20 --lf >/dev/null
[ ! -s .mathc-verify-lastfailed ] || fail "t.d, mended, is still in the cache"
out=$("$bin" run t.mcv --trials 20 --lf 2>err.txt)
grep -q "no identity failed last time (.mathc-verify-lastfailed): deciding all 4" err.txt || fail "no note: $(cat err.txt)"
[ "$(decided <<<"$out")" = "t.a t.b t.c t.d " ] || fail "not all decided: $out"
# Beside a baseline.
"$bin" run t.mcv --trials 20 --write-baseline base.json >/dev/null
[ -f base.json.lastfailed ] || fail "no cache beside the baseline"
echo "last-failed: the cache follows the runs"
