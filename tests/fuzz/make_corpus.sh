#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/fuzz/make_corpus.sh SOURCE_DIR OUT_DIR: the fuzzer's seed inputs, one file each: every `>>>` statement of
# docs/, every side of every identity in proofs/suites/, every Math-c file of the tests and the variants, and the inputs
# the fuzzer once found (tests/fuzz/regressions/).
set -euo pipefail
src=$1 out=$2
mkdir -p "$out"
n=0
emit() { n=$((n + 1)); printf '%s' "$1" >"$out/seed_$n"; }
while IFS= read -r line; do emit "${line#*>>> }"; done < <(grep -h '>>> ' "$src"/docs/*.md)
while IFS= read -r line; do
  body=${line#*: }
  body=${body%% given *}
  emit "${body%% == *}"
  emit "${body#* == }"
done < <(grep -hE '^(holds|fails) ' "$src"/proofs/suites/*.mcv)
for f in "$src"/tests/fuzz/regressions/* "$src"/tests/cli/inputs/*.m "$src"/proofs/suites/variants/*.m "$src"/proofs/suites/variants/*.variant; do
  [ -f "$f" ] && cp "$f" "$out/file_$(basename "$f")"
done
echo "$n seeds and $(ls "$out" | grep -c '^file_') files in $out"
