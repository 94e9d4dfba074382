#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/repl.sh BIN: `mathc-verify repl` at a real terminal, a tmux pane, typed into key by key: the prompt,
# Tab completion of a built-in and of a variable, line editing (Ctrl-A, a multi-byte `°`), an error with its caret
# and the session going on, a bracket continued on the next line, format long, who, Ctrl-C cancelling a line, help;
# then a second session that finds the first one's lines in its history (Up); then a history file planted as a link
# or a FIFO.
set -euo pipefail
bin=$1
work=$(mktemp -d)
socket="mathc-repl-$$"
tmux_() { tmux -L "$socket" "$@"; }
trap 'tmux_ kill-server 2>/dev/null || true; rm -rf "$work"' EXIT
fail() {
  echo "FAILED: $*"
  echo "--- the pane:"
  tmux_ capture-pane -p -t repl 2>/dev/null || true
  exit 1
}

start() {
  tmux_ new-session -d -s repl -x 120 -y 50 \
    "env HOME=$work MATHC_HISTORY=$work/history LANG=C.UTF-8 LC_ALL=C.UTF-8 '$bin' repl"
  tmux_ set-option -t repl remain-on-exit on >/dev/null
  expect_line '^>> ?$'
}

# Waits up to 60 s (a loaded machine) for a line of the pane matching the extended regular expression $1.
expect_line() {
  for _ in $(seq 600); do
    tmux_ capture-pane -p -t repl | grep -Eq -- "$1" && return 0
    sleep 0.1
  done
  fail "no line matching: $1"
}

# Waits up to 60 s for the REPL's process to end.
wait_for_exit() {
  for _ in $(seq 600); do
    [ "$(tmux_ display-message -p -t repl '#{pane_dead}')" = 1 ] && return
    sleep 0.1
  done
}

type_line() {  # the keys of $1 literally, then Enter
  tmux_ send-keys -t repl -l -- "$1"
  tmux_ send-keys -t repl Enter
}

start
type_line 'U = [1 2 3 4]'
expect_line '^U = \[1 2 3 4\]$'
tmux_ send-keys -t repl -l 'sums'
tmux_ send-keys -t repl Tab
type_line '(U)'
expect_line '^>> sumsq\(U\)$'
expect_line '^ans = 30$'
tmux_ send-keys -t repl -l 'Wide = 2'
tmux_ send-keys -t repl Enter
tmux_ send-keys -t repl -l 'Wi'
tmux_ send-keys -t repl Tab
type_line '*U°'
expect_line '^ans = \[2 -4 -6 -8\]$'
type_line 'qinv(W)'
expect_line '^<input 5>:1:6: error: undefined name .W.$'
expect_line '^     \^$'
tmux_ send-keys -t repl -l '2*3'
tmux_ send-keys -t repl C-a
type_line '1+'
expect_line '^ans = 7$'
type_line 'V = [1 2'
expect_line '^\.\. ?$'
type_line '3 4]'
expect_line '^V = \[1 2 ;$'
expect_line '^3 4\]$'
type_line 'format long'
type_line 'pi'
expect_line '^ans = 3.141592653589793$'
type_line 'who'
expect_line '^  Wide +1x1 real$'
# Ctrl-C cancels the line being typed, and an input left open; the session and its variables go on.
tmux_ send-keys -t repl -l 'Wide + [1'
tmux_ send-keys -t repl C-c
tmux_ send-keys -t repl -l 'Wide*21'
tmux_ send-keys -t repl Enter
expect_line '^ans = 42$'
type_line 'help sumsq'
expect_line '^sumsq\(x\): the sum of the squared magnitudes of the elements$'
type_line 'exit'
wait_for_exit
[ "$(tmux_ display-message -p -t repl '#{pane_dead}')" = 1 ] || fail "exit did not end the session"
grep -q 'sumsq(U)' "$work/history" || fail "the history file does not have the lines typed"
tmux_ kill-server

# A new session: Up twice brings back `help sumsq`, before `exit`; format is back to Math-c's 6 digits.
start
tmux_ send-keys -t repl Up Up
tmux_ send-keys -t repl Enter
expect_line '^sumsq\(x\): the sum'
type_line 'pi'
expect_line '^ans = 3.14159$'
echo "ok: the REPL at a terminal"

tmux_ kill-server

# A history file someone planted: a link is not written through, a FIFO does not block the start.
echo "the victim's contents" >"$work/victim"
rm -f "$work/history"
ln -s "$work/victim" "$work/history"
start
type_line '1+1'
expect_line '^ans = 2$'
type_line 'exit'
wait_for_exit
[ "$(cat "$work/victim")" = "the victim's contents" ] || fail "the history was written through a link"
tmux_ kill-server
rm -f "$work/history"
mkfifo "$work/history"
start
type_line '2+2'
expect_line '^ans = 4$'
echo "ok: a planted history file"
