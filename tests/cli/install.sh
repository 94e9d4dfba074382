#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/install.sh SOURCE BUILD: installs the build into a temporary prefix, then, with only the prefix:
#  - every suite and variant of SOURCE/proofs/suites is installed;
#  - builds tests/cmake/consumer with find_package(mathc), which computes a Hamilton product with mathc::core and
#    with mathc::symbolic and links mathc::proofs, runs it and checks what it prints; builds the same with
#    pkg-config's mathc.pc, which leaves the language standard to the compiler's command; builds
#    tests/cmake/core_consumer with find_package(mathc COMPONENTS core) where GiNaC, FLINT and nlohmann-json
#    cannot be found; mathc-targets.cmake names FLINT by its imported target, not by a path;
#  - reads the installed man page (compressed; with EXIT STATUS, ENVIRONMENT, FILES), and completes commands,
#    options and each command's --format choices with the installed bash, zsh and fish completions, which offer
#    what the command's --help says;
#  - moves the prefix, and runs the installed program from an empty folder: it finds its suites beside itself,
#    and MATHC_PROOFS chooses others.
set -euo pipefail
source=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
source "$source/tests/cmake/consumer/check_consumer.sh"
source "$source/tests/cmake/core_consumer/check_core_consumer.sh"

cmake --install "$build" --prefix "$work/prefix" >/dev/null
[ -x "$work/prefix/bin/mathc-verify" ] || fail "no bin/mathc-verify"
[ -f "$work/prefix/lib/cmake/mathc/mathc-config.cmake" ] || fail "no mathc-config.cmake"
[ -f "$work/prefix/include/mathc/core/hamilton.hpp" ] || fail "no headers"
[ -f "$work/prefix/include/mathc/mathc.hpp" ] || fail "no umbrella header mathc/mathc.hpp"
! grep -n 'libflint\|/usr/lib' "$work/prefix/lib/cmake/mathc/mathc-targets.cmake" ||
  fail "mathc-targets.cmake names a library by its path (above), not by an imported target"
# The data, all of it: each file of proofs/suites, variants/ among them, installed as share/mathc-verify/proofs.
(cd "$source/proofs/suites" && find . -type f | sort) >"$work/data.txt"
grep -q '^\./[a-z_]*\.mcv$' "$work/data.txt" || fail "no suites in $source/proofs/suites"
grep -q '^\./variants/[a-z_]*\.variant$' "$work/data.txt" || fail "no variants in $source/proofs/suites/variants"
while read -r file; do
  cmp -s "$source/proofs/suites/$file" "$work/prefix/share/mathc-verify/proofs/$file" || fail "not installed: $file"
done <"$work/data.txt"

check_consumer "$source" "$work" "of the install" -DCMAKE_PREFIX_PATH="$work/prefix"
check_core_consumer "$source" "$work" "$work/prefix"

# pkg-config: the same program, compiled by hand.
export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
pkg-config --exists mathc mathc-core || fail "no mathc.pc or mathc-core.pc: $(ls "$work/prefix/lib/pkgconfig" 2>&1)"
[[ $(pkg-config --cflags mathc mathc-core) != *-std=* ]] || fail "the .pc files choose the standard: $(pkg-config --cflags mathc)"
# shellcheck disable=SC2046
g++ -std=c++20 "$source/tests/cmake/consumer/main.cpp" -o "$work/by_pkg_config" $(pkg-config --cflags --libs mathc) ||
  fail "the consumer does not build with pkg-config mathc: $(pkg-config --cflags --libs mathc)"
out=$("$work/by_pkg_config")
[ "$out" = "$(printf '0 0 0 1\na*b\nproved')" ] || [ "$out" = "$(printf '0 0 0 1\nb*a\nproved')" ] ||
  fail "the pkg-config consumer printed: $out"

# The man page has every command's options, and the sections the --help pages do not say; the lines of --version
# after the first are not under "Subcommands".
if command -v help2man >/dev/null; then
  page="$work/prefix/share/man/man1/mathc-verify.1.gz"
  [ -f "$page" ] || fail "no man page"
  gzip -dc "$page" >"$work/page.1"
  for needle in 'SS repl' 'SS run' '\-\-trials' '\-\-exitfirst' 'SH "EXIT STATUS"' 'SH ENVIRONMENT' 'SH FILES' \
                'B MATHC_PROOFS' 'B MATHC_ADAPTERS' 'B NO_COLOR'; do
    grep -q -- "$needle" "$work/page.1" || fail "the man page does not have $needle"
  done
  libraries=$("$work/prefix/bin/mathc-verify" --version | sed -n 2p)
  ! sed -n '/^\.SS "Subcommands:"/,/^\.SH/p' "$work/page.1" | grep -nF "$libraries" ||
    fail "the version lines are under Subcommands (above)"
fi
bin=$work/prefix/bin/mathc-verify
completion="$work/prefix/share/bash-completion/completions/mathc-verify"
[ -f "$completion" ] || fail "no bash completion"
completions=$(bash -c '
  source "$1"
  COMP_WORDS=("$2" re); COMP_CWORD=1; _mathc_verify; echo "${COMPREPLY[*]}"
  COMP_WORDS=("$2" run --tri); COMP_CWORD=2; _mathc_verify; echo "${COMPREPLY[*]}"
  COMP_WORDS=("$2" run --color a); COMP_CWORD=3; _mathc_verify; echo "${COMPREPLY[*]}"' _ "$completion" "$bin")
[ "$completions" = "$(printf 'repl\n--trials\nauto always')" ] || fail "the completion offers: $completions"
# Each command's --format choices, as its --help page lists them: `--format TEXT:{text,json,junit}`.
formats_of() { "$bin" "$1" --help | grep -oE -- '--format [A-Z]+:\{[^}]*\}' | sed 's/.*{//; s/}//; s/,/ /g'; }
commands=$("$bin" --help | sed -n '/^Subcommands:/,$p' | awk 'NR > 1 && /^  [a-z]/ {print $1}')
[ -n "$commands" ] || fail "no commands in --help"
for command in $commands; do
  formats=$(formats_of "$command") || continue
  offered=$(bash -c 'source "$1"; COMP_WORDS=("$2" "$3" --format ""); COMP_CWORD=3; _mathc_verify; echo "${COMPREPLY[*]}"' \
            _ "$completion" "$bin" "$command")
  [ "$offered" = "$formats" ] || fail "bash completes $command --format with '$offered', its --help says '$formats'"
  [[ " $offered " != *" csv "* ]] || fail "bash offers $command --format csv"
done
# zsh: the installed function, run with compadd and _files standing in for zsh's completion system.
zsh_completion="$work/prefix/share/zsh/vendor-completions/_mathc-verify"
[ "$(head -1 "$zsh_completion")" = "#compdef mathc-verify" ] || fail "no zsh completion, or no #compdef first"
if command -v zsh >/dev/null; then
  zsh_offers() {  # zsh_offers WORD...: what the zsh completion offers for the last WORD
    zsh -fc 'compadd() { print -r -- ${(j: :)${(P)${@[-1]}}} }; _files() { print files }
             words=("$@"); CURRENT=$#; source "$0"' "$zsh_completion" "$bin" "$@"
  }
  [ "$(zsh_offers re)" = "$(printf '%s\n' $commands | tr '\n' ' ' | sed 's/ $//')" ] ||
    fail "zsh completes commands with: $(zsh_offers re)"
  [[ " $(zsh_offers run --tri) " == *" --trials "* ]] || fail "zsh completes run's options with: $(zsh_offers run --tri)"
  [ "$(zsh_offers run --format '')" = "$(formats_of run)" ] ||
    fail "zsh completes run --format with: $(zsh_offers run --format '')"
fi
# fish: `complete -C` completes a command line as fish's prompt does.
fish_completion="$work/prefix/share/fish/vendor_completions.d/mathc-verify.fish"
[ -f "$fish_completion" ] || fail "no fish completion"
if command -v fish >/dev/null; then
  # fish sorts what it offers: so are the words compared with it.
  sorted() { tr ' ' '\n' | sort | tr '\n' ' ' | sed 's/ $//'; }
  fish_offers() { fish --no-config -c "source \$argv[1]; complete -C \"\$argv[2]\"" "$fish_completion" "$1" | cut -f1 | sorted; }
  mkdir -p "$work/fishbin"
  ln -sf "$bin" "$work/fishbin/mathc-verify"
  export PATH=$work/fishbin:$PATH
  [ "$(fish_offers 'mathc-verify rep')" = repl ] || fail "fish completes commands with: $(fish_offers 'mathc-verify rep')"
  [[ " $(fish_offers 'mathc-verify run --tri') " == *" --trials "* ]] || fail "fish completes run's options with: $(fish_offers 'mathc-verify run --tri')"
  [ "$(fish_offers 'mathc-verify run --format ')" = "$(formats_of run | sorted)" ] ||
    fail "fish completes run --format with: $(fish_offers 'mathc-verify run --format ')"
fi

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
