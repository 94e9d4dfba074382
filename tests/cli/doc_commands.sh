#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/doc_commands.sh [--update] MATHC_VERIFY DIR FILE.md...: runs the shell examples of Markdown files,
# in DIR, with `mathc-verify` meaning the executable MATHC_VERIFY, and passes when each shows exactly the output
# the command prints (stdout and stderr together). With --update it writes the outputs into the files instead.
#
# Two forms of example:
#   ```console                      a `$ ` line is a command, the lines after it (to the next `$ ` line or the
#   $ mathc-verify expand 'U*V' ... closing fence) its output
#   [0] = ...
#   ```
#   <!-- $ mathc-verify classify --format md -->    the lines up to `<!-- end -->` are the output, as Markdown
#   | product | ...
#   <!-- end -->
set -u
# What a terminal shows: a run's progress, streamed when the output is not a terminal, is not part of it.
export MATHC_PROGRESS=none
update=0
if [ "${1:-}" = "--update" ]; then update=1; shift; fi
exe=$1 dir=$2
shift 2

mathc-verify() { "$exe" "$@"; }

# run COMMAND: its output, ending in exactly one newline.
run() {
  local out
  out=$(cd "$dir" && eval "$1" 2>&1)
  printf '%s\n' "$out"
}

status=0
commands=0
for file in "$@"; do
  regenerated=$(
    state=text
    while IFS= read -r line || [ -n "$line" ]; do
      case $state in
        text)
          printf '%s\n' "$line"
          if [ "$line" = '```console' ]; then
            state=console
          elif [[ $line =~ ^'<!-- $ '(.*)' -->'$ ]]; then
            run "${BASH_REMATCH[1]}"
            state=raw
          fi
          ;;
        console)
          if [[ $line == '$ '* ]]; then
            printf '%s\n' "$line"
            run "${line#\$ }"
          elif [ "$line" = '```' ]; then
            printf '%s\n' "$line"
            state=text
          fi
          ;;
        raw)
          if [ "$line" = '<!-- end -->' ]; then
            printf '%s\n' "$line"
            state=text
          fi
          ;;
      esac
    done <"$file"
    printf '.'  # keeps the file's final newlines through $( )
  )
  regenerated=${regenerated%.}
  n=$(grep -c -e '^\$ ' -e '^<!-- \$ ' "$file")
  commands=$((commands + n))
  if [ "$update" = 1 ]; then
    printf '%s' "$regenerated" >"$file"
  elif ! diff -u --label "$file (as written)" --label "$file (as run)" "$file" - <<<"${regenerated%$'\n'}"; then
    echo "doc_commands.sh: $file: the output of its examples has changed (--update rewrites it)"
    status=1
  fi
done
echo "doc_commands.sh: $commands commands in $# files$([ "$status" = 0 ] && echo ", all as shown")"
exit $status
