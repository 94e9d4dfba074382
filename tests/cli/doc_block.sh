#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/doc_block.sh DOC STATUS BINARY ARGS...: finds the line `$ mathc-verify ARGS...` in the Markdown file DOC,
# runs BINARY ARGS... in the directory of the project (DOC's parent's parent), and passes when it exits with STATUS
# and its standard output is exactly the lines that follow the `$` line up to the closing code fence.
# With `--line 'ARGS'` instead of ARGS..., the arguments are read from that text as a shell would, quotes and all.
set -u
# What a terminal shows: a run's progress, streamed when the output is not a terminal, is not part of it.
export MATHC_PROGRESS=none
doc=$1 status=$2 binary=$3
shift 3
if [ "${1:-}" = --line ]; then
  line=$2
  command_line="\$ mathc-verify $line"
  eval "set -- $line"
fi
command_line=${command_line:-"\$ mathc-verify $*"}
expected=$(awk -v want="$command_line" '
  found && /^```/ { exit }
  found { print }
  $0 == want { found = 1 }' "$doc")
if [ -z "$expected" ]; then
  echo "doc_block.sh: no block '$command_line' in $doc"
  exit 1
fi
cd "$(dirname "$doc")/.." || exit 1
got=$("$binary" "$@" 2>/dev/null)
code=$?
if [ "$got" != "$expected" ]; then
  echo "doc_block.sh: the output of '$command_line' differs from $doc:"
  diff <(printf '%s\n' "$expected") <(printf '%s\n' "$got")
  exit 1
fi
if [ "$code" != "$status" ]; then
  echo "doc_block.sh: exit status $code, expected $status"
  exit 1
fi
echo "doc_block.sh: '$command_line' prints what $doc shows"
