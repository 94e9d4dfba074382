# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/checks.sh: the checks hardening.sh and security.sh make of the real binary, sourced by them. They
# count into $failures and expect $work, the test's own folder, which is the current one.

# check STATUS PATTERN COMMAND...: COMMAND exits with STATUS and its output (stdout and stderr) matches PATTERN.
check() {
  local status=$1 pattern=$2
  shift 2
  local output got
  output=$(timeout 120 "$@" 2>&1 </dev/null)
  got=$?
  if [ "$got" != "$status" ] || ! printf '%s\n' "$output" | grep -Eq -- "$pattern"; then
    echo "FAILED: $* (exit $got, expected $status; pattern: $pattern)"
    printf '%s\n' "$output" | head -c 2000
    echo
    failures=$((failures + 1))
  fi
}

# refute PATTERN COMMAND...: the output of COMMAND does not match PATTERN.
refute() {
  local pattern=$1
  shift
  local output
  output=$(timeout 120 "$@" 2>&1 </dev/null)
  if printf '%s\n' "$output" | grep -Eq -- "$pattern"; then
    echo "FAILED: $* printed what it must not: $pattern"
    printf '%s\n' "$output" | head -c 2000
    failures=$((failures + 1))
  fi
}

fail() {
  echo "FAILED: $*"
  failures=$((failures + 1))
}

# The processes whose command line holds this run's work directory: workers left behind.
leftovers() { pgrep -f -- "$work" | grep -v "^$$\$" || true; }

# wait_for COMMAND...: polls COMMAND until it succeeds, for at most 120 s, so that a test waits for an event
# (a progress line, the last worker's exit) however loaded the machine is, instead of for a guessed time.
wait_for() {
  local k
  for k in $(seq 1200); do
    "$@" && return 0
    sleep 0.1
  done
  return 1
}
no_leftovers() { [ -z "$(leftovers)" ]; }

