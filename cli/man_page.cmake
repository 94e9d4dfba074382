# SPDX-License-Identifier: GPL-2.0-or-later
# cmake -DPROGRAM=... -DHELP2MAN=... -DOUT=... -P man_page.cmake: the man page, by help2man from the program's
# --help, with a COMMANDS section holding each command's own --help page, so the page says all that they say.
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
file(WRITE ${OUT}.include "${include}")
execute_process(COMMAND ${HELP2MAN} --no-info --section 1 --include ${OUT}.include
                        --name "decide the identities of the Math-c quaternion algebra" --output ${OUT} ${PROGRAM}
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "help2man failed")
endif()
