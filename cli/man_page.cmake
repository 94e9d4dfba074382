# SPDX-License-Identifier: GPL-2.0-or-later
# cmake -DPROGRAM=... -DHELP2MAN=... -DOUT=... -P man_page.cmake: the man page, by help2man from the program's
# --help, with a COMMANDS section holding each command's own --help page, so the page says all that they say,
# then EXIT STATUS, ENVIRONMENT and FILES; and OUT.gz, compressed as Debian installs man pages (gzip -9n).
# A sanitizer build's program is run here too, before its tests set their suppressions.
set(ENV{ASAN_OPTIONS} detect_leaks=0)
execute_process(COMMAND ${PROGRAM} --help OUTPUT_VARIABLE top RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} --help failed")
endif()
string(REGEX REPLACE ".*Subcommands:\n" "" listed "${top}")
string(REGEX MATCHALL "\n?  [a-z]+ " names "${listed}")
set(include "[COMMANDS]\n")
foreach(name IN LISTS names)
  string(STRIP "${name}" name)
  execute_process(COMMAND ${PROGRAM} ${name} --help OUTPUT_VARIABLE page)
  string(REPLACE "${PROGRAM}" "mathc-verify" page "${page}")
  # roff: a line starting with '.' or a quote is a request; a backslash is an escape.
  string(REPLACE "\\" "\\e" page "${page}")
  string(REGEX REPLACE "\n([.'])" "\n\\\\&\\1" page "\n${page}")
  string(APPEND include ".SS ${name}\n.nf\n${page}\n.fi\n")
endforeach()
# Written here, not found in --help: keep them as cli/cli.hpp (exit_*), the getenv() calls and the install rules say.
string(APPEND include [=[
[EXIT STATUS]
.TP
.B 0
every verdict (or doctest output) is the expected one
.TP
.B 1
some verdict is not the expected one, a doctest printed something else, or an identity is an error
.TP
.B 2
bad usage, an input that does not parse, an evaluation error, a limit broken
.TP
.B 5
.B run
selected no identity (pytest's "no tests ran")
.PP
A run stopped by SIGINT or SIGTERM exits 128 plus the signal's number.
[ENVIRONMENT]
.TP
.B MATHC_PROOFS
the folder whose suites
.B run
and
.B list
decide when no file is named, instead of proofs/suites/ and the installed ones
.TP
.B MATHC_ADAPTERS
the folder of the adapters of
.BR "conform --adapter" ,
instead of lib/mathc-verify/adapters beside the program
.TP
.B NO_COLOR
when set, the text report is not coloured on a terminal (--color always still colours it)
.TP
.B MATHC_PROGRESS
how a run shows its progress: line (a line redrawn on a terminal), stream (a line per identity on standard
error), or none
.TP
.B MATHC_HISTORY
the REPL's history file, instead of ~/.mathc_verify_history
.TP
.B HOME
where the REPL's history file is by default
[FILES]
.TP
.I share/mathc-verify/proofs/
beside the program's bin/: the suites (*.mcv) and their variants/, decided by
.B run
from any folder
.TP
.I proofs/suites/
in the current folder: suites decided before the installed ones
.TP
.I share/doc/mathc-verify/
the documentation, and in examples/ the suites its commands run
.TP
.I lib/mathc-verify/adapters/
the shipped adapters of
.B conform
.TP
.I .mathc-verify-lastfailed
in the current folder: the identities that failed last time, for
.B run --last-failed
(BASELINE.lastfailed with --baseline)
.TP
.I ~/.mathc_verify_history
the REPL's history
]=])
file(WRITE ${OUT}.include "${include}")
# The version of the title from --version's first line: help2man would put the lines after it (the libraries'
# versions) at the end of the description, under "Subcommands".
execute_process(COMMAND ${PROGRAM} --version OUTPUT_VARIABLE version RESULT_VARIABLE status)
string(REGEX MATCH "^[^\n]*" version "${version}")
execute_process(COMMAND ${HELP2MAN} --no-info --section 1 --include ${OUT}.include --version-string "${version}"
                        --name "decide the identities of the Math-c quaternion algebra" --output ${OUT} ${PROGRAM}
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "help2man failed")
endif()
execute_process(COMMAND gzip -9nf -k ${OUT} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "gzip ${OUT} failed")
endif()
