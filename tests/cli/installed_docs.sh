#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/installed_docs.sh SOURCE BUILD: what the README and docs/api.md tell a user to do, done with only an
# installed tree, each step read from the page itself, so that the test fails when a page changes to something
# that does not work installed:
#  - README.md's "Quick start": its install command, run as written (`build` is BUILD, ~ a temporary home); each
#    file it shows (a block whose first line is `// NAME`) written; each `$ mathc-verify ...` transcript run from
#    that folder, with the `>> ` lines of a REPL session as its input, and its output compared with the page's;
#  - docs/api.md's example program, built against the install with find_package(mathc) as the page's
#    CMakeLists.txt does, and run: it prints what the page shows.
set -euo pipefail
source=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
export MATHC_PROGRESS=none NO_COLOR=1 HOME=$work/home
mkdir -p "$HOME" "$work/user"

# The quick start's indented blocks, each line without its 4 spaces, a blank line between blocks.
sed -n '/^## Quick start/,/^## /p' "$source/README.md" | sed -n 's/^    //p; /^$/p' | cat -s >"$work/quick_start.txt"
install_line=$(grep -m1 '^cmake --install build' "$work/quick_start.txt") || fail "the quick start installs nothing"
ln -s "$build" "$work/build"
(cd "$work" && eval "${install_line%%#*}") >"$work/install.log" 2>&1 || fail "$install_line: $(tail -5 "$work/install.log")"
prefix=$(sed 's/.*--prefix \([^ ]*\).*/\1/' <<<"$install_line")
prefix=${prefix/#\~/$HOME}
[ -x "$prefix/bin/mathc-verify" ] || fail "'$install_line' installed no bin/mathc-verify in $prefix"
export PATH=$prefix/bin:$PATH

# Files, transcripts: blocks are separated by blank lines.
commands=0
block=()
check_block() {
  ((${#block[@]})) || return 0
  if [[ ${block[0]} =~ ^//\ ([A-Za-z0-9_.]+)$ ]]; then
    printf '%s\n' "${block[@]:1}" >"$work/user/${BASH_REMATCH[1]}"
  elif [[ ${block[0]} == '$ mathc-verify '* ]]; then
    local input=() expected=() line
    for line in "${block[@]:1}"; do
      if [[ $line == '>> '* ]]; then input+=("${line#>> }"); else expected+=("$line"); fi
    done
    local got
    got=$(cd "$work/user" && printf '%s\n' "${input[@]}" | eval "${block[0]#\$ }" 2>&1) || true
    [ "$got" = "$(printf '%s\n' "${expected[@]}")" ] ||
      fail "README.md's '${block[0]}' printed, installed:"$'\n'"$(diff <(printf '%s\n' "${expected[@]}") <(printf '%s\n' "$got"))"
    commands=$((commands + 1))
  fi
  block=()
}
while IFS= read -r line; do
  if [ -z "$line" ]; then check_block; else block+=("$line"); fi
done <"$work/quick_start.txt"
check_block
((commands >= 2)) || fail "the quick start has $commands transcripts, expected its REPL session and its run"

# docs/api.md: the ```cpp and ```cmake blocks of its example, and the ```text block of what it prints.
mkdir "$work/api"
code_block() { awk -v fence="\`\`\`$1" '$0 == fence { inside = 1; next } inside && /^```/ { exit } inside { print }' "$source/docs/api.md"; }
code_block cpp >"$work/api/main.cpp"
code_block cmake >"$work/api/CMakeLists.txt"
code_block text >"$work/api/expected.txt"
[ -s "$work/api/main.cpp" ] && [ -s "$work/api/CMakeLists.txt" ] && [ -s "$work/api/expected.txt" ] ||
  fail "docs/api.md has no cpp, cmake and text blocks"
cmake -S "$work/api" -B "$work/api/build" -DCMAKE_PREFIX_PATH="$prefix" >"$work/api.log" 2>&1 ||
  fail "docs/api.md's CMakeLists.txt: $(tail -20 "$work/api.log")"
cmake --build "$work/api/build" >>"$work/api.log" 2>&1 || fail "docs/api.md's example: $(tail -20 "$work/api.log")"
program=$(find "$work/api/build" -maxdepth 1 -type f -executable | head -1)
(cd "$work" && "$program") >"$work/api/got.txt" 2>&1 || fail "docs/api.md's example exited $?: $(cat "$work/api/got.txt")"
diff "$work/api/expected.txt" "$work/api/got.txt" || fail "docs/api.md's example printed the above"
echo "installed: the README's quick start ($commands transcripts) and docs/api.md's example do what the pages show"
