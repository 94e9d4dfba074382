#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/architecture.sh BINARY SOURCE_DIR CASE: the promises of the layout, checked through the real binary
# and the source tree (docs/architecture.md).
#   printer  a condition that `prove` reports and the `expand` text of the same polynomial are byte-identical
#   located  an error at a node of a suite identity carries file:line:col into the text, JSON and JUnit reports
#   layers   no header of a lower layer includes one of a higher (lang < core < symbolic < proofs < cli), and no
#            JSON is written by hand outside nlohmann-json
set -u
bin=$(realpath "$1") src=$2 case=$3
failures=0
fail() {
  echo "FAILED: $*"
  failures=$((failures + 1))
}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

json_field() {  # json_field PYTHON-EXPRESSION-OF-d < JSON
  python3 -c "import json, sys; d = json.load(sys.stdin); print($1)"
}

case $case in
printer)
  # Two factors, one of several symbols; the JSON report carries each in full.
  vars='U : quat; k : real'
  statement='(k^2 - 1)*(sumsq(U) - 2*U(0)*k)*U == 0*U'
  factors=$("$bin" prove --vars "$vars" "$statement" --format json |
            json_field "'\n'.join(f['text'] for f in d['results'][0]['condition_factors'])")
  # Each factor, written in Math-c, expanded: the condition is in the inputs' component symbols.
  expected=$(for f in 'k + 1' 'k - 1' 'sumsq(U) - 2*U(0)*k'; do "$bin" expand --vars "$vars" "$f" | sed 's/^\[0\] = //'; done)
  [ "$(printf '%s\n' "$factors" | sort)" = "$(printf '%s\n' "$expected" | sort)" ] ||
    fail "prove printed the factors [$factors], expand prints the same polynomials as [$expected]"
  # The text report shows each factor in Math-c, its reading (the components as U(0), ...), and that reading
  # pasted into a `given` makes the identity proved: the reading is the same polynomial as the text.
  readings=$("$bin" prove --vars "$vars" "$statement" --format json |
             json_field "'\n'.join(f['reading'] or f['text'] for f in d['results'][0]['condition_factors'])")
  text=$("$bin" prove --vars "$vars" "$statement")
  case $text in
  *"holds when (U(0)^2-2*U(0)*k+U(1)^2+U(2)^2+U(3)^2) * (k+1) * (k-1) = 0"*) ;;
  *) fail "the text report does not show the condition in Math-c: $text" ;;
  esac
  while IFS= read -r reading; do
    case $text in *"$reading"*) ;; *) fail "the text report does not show the reading '$reading': $text" ;; esac
    given=$("$bin" prove --vars "$vars" "$statement given $reading == 0")
    case $given in
    *"prove.identity  proved"*) ;;
    *) fail "the reading '$reading' pasted into a given does not prove it: $given" ;;
    esac
  done <<<"$readings"
  ;;
located)
  printf 'suite t\nvars U : quat\nholds shape: U*[1 2 3] == U\n' >"$work/t.mcv"
  cd "$work" || exit 1
  text=$("$bin" run t.mcv)
  case $text in
  *"t.shape  error  t.mcv:3:14: * between 1x4 and 1x3"*) ;;
  *) fail "text report without the place: $text" ;;
  esac
  case $text in
  *"    holds shape: U*[1 2 3] == U"*"                 ^~~~~~~~~"*) ;;
  *) fail "text report without the source line and caret: $text" ;;
  esac
  where=$("$bin" run t.mcv --format json | json_field "d['results'][0]['location']")
  [ "$where" = "{'file': 't.mcv', 'line': 3, 'column': 14}" ] || fail "JSON location: $where"
  junit=$("$bin" run t.mcv --format junit)
  case $junit in
  *"<error message=\"* between 1x4 and 1x3"*"t.mcv:3:14: "*"holds shape: U*[1 2 3] == U"*) ;;
  *) fail "JUnit error without the place: $junit" ;;
  esac
  ;;
layers)
  cd "$src" || exit 1
  rank() {
    case $1 in
    core/lang/*) echo 0 ;;
    core/*) echo 1 ;;
    symbolic/*) echo 2 ;;
    proofs/*) echo 3 ;;
    cli/*) echo 4 ;;
    *) echo 9 ;;
    esac
  }
  for file in core/lang/*.[ch]pp core/*.[ch]pp symbolic/*.[ch]pp proofs/*.[ch]pp cli/*.[ch]pp; do
    own=$(rank "$file")
    while IFS= read -r included; do
      [ -n "$included" ] || continue
      [ "$(rank "$included")" -le "$own" ] || fail "$file (layer $own) includes $included (layer $(rank "$included"))"
    done < <(sed -n 's/^#include "\([^"]*\)".*/\1/p' "$file")
  done
  # The language library builds without Eigen: nothing in it includes Eigen or GiNaC.
  if grep -l '#include <\(Eigen\|ginac\|cln\)' core/lang/*.[ch]pp; then fail "core/lang includes Eigen, GiNaC or CLN"; fi
  # JSON is written by nlohmann-json only: no source escapes a string for JSON by hand, nor puts a JSON object
  # together from strings (the JSON report's layout of one result per line joins values nlohmann dumped).
  if grep -n 'json_string\|json_escape\|\\\\u%04x\|"{\\"[a-z]*\\": \[\?"' core/*.[ch]pp core/lang/*.[ch]pp symbolic/*.[ch]pp \
       proofs/*.[ch]pp cli/*.[ch]pp | grep -v '"{\\"results\\": \["'; then
    fail "JSON written by hand (above)"
  fi
  ;;
*)
  echo "architecture.sh: unknown case '$case'"
  exit 2
  ;;
esac
[ "$failures" = 0 ] && echo "architecture: $case: all checks passed"
[ "$failures" = 0 ]
