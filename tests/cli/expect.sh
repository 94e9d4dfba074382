#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/expect.sh STATUS PATTERN [INPUT_FILE] -- COMMAND...: runs COMMAND (with INPUT_FILE on its standard
# input when given) and passes when it exits with STATUS and its output, stdout and stderr together, matches the
# extended regular expression PATTERN.
set -u
# What a terminal shows: a run's progress, streamed when the output is not a terminal, is not part of it.
export MATHC_PROGRESS=none
status=$1 pattern=$2
shift 2
input=/dev/null
if [ "$1" != "--" ]; then input=$1; shift; fi
shift
output=$("$@" 2>&1 <"$input")
got=$?
printf '%s\n' "$output"
if [ "$got" != "$status" ]; then
  echo "expect.sh: exit status $got, expected $status"
  exit 1
fi
if ! printf '%s\n' "$output" | grep -Eq -- "$pattern"; then
  echo "expect.sh: output does not match: $pattern"
  exit 1
fi
