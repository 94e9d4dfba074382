#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/install.sh SOURCE BUILD: installs the build into a temporary prefix, then, with only the prefix:
#  - every suite and variant of SOURCE/proofs/suites is installed;
#  - builds tests/cmake/consumer with find_package(mathc), which computes a Hamilton product with mathc::core and
#    with mathc::symbolic and links mathc::proofs, runs it and checks what it prints; builds the same with
#    pkg-config's mathc.pc;
#  - reads the installed man page, and completes a command and an option with the installed bash completion;
#  - moves the prefix, and runs the installed program from an empty folder: it finds its suites beside itself,
#    and MATHC_PROOFS chooses others.
set -euo pipefail
source=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
source "$source/tests/cmake/consumer/check_consumer.sh"

cmake --install "$build" --prefix "$work/prefix" >/dev/null
[ -x "$work/prefix/bin/mathc-verify" ] || fail "no bin/mathc-verify"
[ -f "$work/prefix/lib/cmake/mathc/mathc-config.cmake" ] || fail "no mathc-config.cmake"
[ -f "$work/prefix/include/mathc/core/hamilton.hpp" ] || fail "no headers"
# The data, all of it: each file of proofs/suites, variants/ among them, installed as share/mathc-verify/proofs.
(cd "$source/proofs/suites" && find . -type f | sort) >"$work/data.txt"
grep -q '^\./[a-z_]*\.mcv$' "$work/data.txt" || fail "no suites in $source/proofs/suites"
grep -q '^\./variants/[a-z_]*\.variant$' "$work/data.txt" || fail "no variants in $source/proofs/suites/variants"
while read -r file; do
  cmp -s "$source/proofs/suites/$file" "$work/prefix/share/mathc-verify/proofs/$file" || fail "not installed: $file"
done <"$work/data.txt"

check_consumer "$source" "$work" "of the install" -DCMAKE_PREFIX_PATH="$work/prefix"

# pkg-config: the same program, compiled by hand.
export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
pkg-config --exists mathc mathc-core || fail "no mathc.pc or mathc-core.pc: $(ls "$work/prefix/lib/pkgconfig" 2>&1)"
# shellcheck disable=SC2046
g++ "$source/tests/cmake/consumer/main.cpp" -o "$work/by_pkg_config" $(pkg-config --cflags --libs mathc) ||
  fail "the consumer does not build with pkg-config mathc: $(pkg-config --cflags --libs mathc)"
out=$("$work/by_pkg_config")
[ "$out" = "$(printf '0 0 0 1\na*b\nproved')" ] || [ "$out" = "$(printf '0 0 0 1\nb*a\nproved')" ] ||
  fail "the pkg-config consumer printed: $out"

# The man page has every command's options; the completion completes commands and a command's options.
if command -v help2man >/dev/null; then
  page="$work/prefix/share/man/man1/mathc-verify.1"
  [ -f "$page" ] || fail "no man page"
  for needle in 'SS repl' 'SS run' '\-\-trials' '\-\-exitfirst'; do
    grep -q -- "$needle" "$page" || fail "the man page does not have $needle"
  done
fi
completion="$work/prefix/share/bash-completion/completions/mathc-verify"
[ -f "$completion" ] || fail "no bash completion"
completions=$(bash -c '
  source "$1"
  COMP_WORDS=("$2" re); COMP_CWORD=1; _mathc_verify; echo "${COMPREPLY[*]}"
  COMP_WORDS=("$2" run --tri); COMP_CWORD=2; _mathc_verify; echo "${COMPREPLY[*]}"
  COMP_WORDS=("$2" run --color a); COMP_CWORD=3; _mathc_verify; echo "${COMPREPLY[*]}"' _ "$completion" "$work/prefix/bin/mathc-verify")
[ "$completions" = "$(printf 'repl\n--trials\nauto always')" ] || fail "the completion offers: $completions"

# Moved, and run from a folder with no proofs/suites/: the suites beside the program.
mv "$work/prefix" "$work/moved"
mkdir "$work/empty"
cd "$work/empty"
"$work/moved/bin/mathc-verify" list >list.txt || fail "list: $(cat list.txt)"
grep -q "^cb.transform " list.txt || fail "the installed suites are not found: $(head -3 list.txt)"
"$work/moved/bin/mathc-verify" run --filter 'cb.*' --trials 20 >run.txt || fail "run: $(cat run.txt)"
grep -q "identities: [0-9]* ok, 0 unexpected, 0 errors" run.txt || fail "run: $(tail -2 run.txt)"
mkdir mine
printf 'suite mine\nvars U : quat\nholds twice: U + U == 2*U\n' >mine/mine.mcv
MATHC_PROOFS=$work/empty/mine "$work/moved/bin/mathc-verify" list >mine.txt
[ "$(cut -d' ' -f1 mine.txt)" = "mine.twice" ] || fail "MATHC_PROOFS: $(cat mine.txt)"
echo "installed, found by find_package, and the program finds its suites from anywhere"
