# SPDX-License-Identifier: GPL-2.0-or-later
# The mathc-verify executable tested as a user runs it: exit status and output, through tests/cli/expect.sh.

# mathc_cli_test(NAME STATUS PATTERN [STDIN file in inputs/] ARGS...). Math-c statements with `;` go in files:
# CMake would split an argument at each `;`.
function(mathc_cli_test name status pattern)
  cmake_parse_arguments(ARG "" "STDIN" "" ${ARGN})
  set(input)
  if(DEFINED ARG_STDIN)
    set(input ${CMAKE_CURRENT_SOURCE_DIR}/inputs/${ARG_STDIN})
  endif()
  add_test(NAME "mathc-verify: ${name}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh ${status} "${pattern}" ${input} -- $<TARGET_FILE:mathc-verify>
                   ${ARG_UNPARSED_ARGUMENTS})
endfunction()

mathc_cli_test("docs run as doctests" 0 "doctest: [0-9]+ passed, 0 failed"
  doctest ${PROJECT_SOURCE_DIR}/docs/algebra.md ${PROJECT_SOURCE_DIR}/docs/readings.md
  ${PROJECT_SOURCE_DIR}/docs/language.md ${PROJECT_SOURCE_DIR}/docs/limits.md)
mathc_cli_test("eval prints as Math-c" 0 "^θ = \\[0.866025 -0.19625 0.28035 0.3645\\]$"
  eval "θ = cos(30*pi/180) <-> sin(30*pi/180)*[-0.3925 0.5607 0.7290]")
mathc_cli_test("eval reads standard input" 0 "^ans = \\[3.09838 0.698263 4.53328 5.55112e-17\\]$"
  STDIN cb_rotation.m eval)
mathc_cli_test("eval prints a column on several lines" 0 "^4\\+3i\\]$"
  STDIN complex_2d.m eval -)
mathc_cli_test("a parse error names line and column" 2 "^<stdin>:2:11: error: expected '\\]' to close '\\[', got end of input$"
  STDIN unclosed.m eval)
mathc_cli_test("a shape mismatch names the operator and shapes" 2 "error: \\* between 1x3 and 1x4"
  eval "[1 2 3]*[1 2 3 4]")
mathc_cli_test("an index out of range" 2 "error: V\\(4\\) but V has 4 elements, indexed from 0"
  STDIN out_of_range.m eval)
mathc_cli_test("an undefined name" 2 "<eval>:1:5: error: undefined name 'W'"
  eval "1 + W")
mathc_cli_test("Octave's conj names Math-c's cj" 2 "undefined function 'conj' \\(Math-c's complex conjugate is cj\\(x\\)\\)"
  eval "conj(1+2i)")
mathc_cli_test("Octave's norm names sqrt of sumsq" 2 "undefined function 'norm' \\(a quaternion's norm is sqrt\\(sumsq\\(U\\)\\)\\)"
  eval "norm([1 2 3 4])")
mathc_cli_test("Octave's disp says what prints" 2 "undefined function 'disp' \\(a statement without ';' prints its value\\)"
  eval "disp(2)")
mathc_cli_test("Octave's exp lists Math-c's built-ins" 2 "'exp' is Octave's; Math-c's built-ins are qinv, cinv, det, .*, imag\\)$"
  eval "exp(1)")
mathc_cli_test("Octave's end is not an index" 2 "undefined name 'end' \\(Math-c has no 'end' index"
  STDIN octave_end.m eval)
mathc_cli_test("Octave's 1:4 is only an index" 2 "^<eval>:1:6: error: a range a:b is only an index in Math-c, as in q\\(1:3\\)"
  eval "x = 1:4")
mathc_cli_test("Octave's [1:4] is only an index" 2 "^<eval>:1:3: error: a range a:b is only an index in Math-c"
  eval "[1:4]")
mathc_cli_test("not invertible" 2 "error: qinv: \\[0 0 0 0\\] is not invertible"
  eval "qinv([0 0 0 0])")
mathc_cli_test("a doctest mismatch exits 1" 1 "^  got:      ans = 4$"
  doctest ${CMAKE_CURRENT_SOURCE_DIR}/mismatch.md)
mathc_cli_test("--version names the commit" 0 "^mathc-verify ${PROJECT_VERSION} \\(git ([0-9a-f]+(-dirty)?|unknown)\\)$" --version)
mathc_cli_test("--version names the libraries" 0 "^GiNaC [0-9.]+, CLN [0-9.]+, FLINT [0-9.]+, Eigen [0-9.]+$" --version)
mathc_cli_test("usage errors exit 2" 2 "^mathc-verify: error: unknown command 'frobnicate'. The commands: eval," frobnicate)
mathc_cli_test("no command at all is a usage error" 2 "A subcommand is required")

# Evidence a person can read (docs/reports.md, "Text"): what `gives` is, both sides, Math-c's notation, decimals
# beside long rationals (evidence.sh, for the replay tokens' `;`).
add_test(NAME "mathc-verify: evidence shows both sides, in Math-c's notation"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/evidence.sh $<TARGET_FILE:mathc-verify>)
mathc_cli_test("a scalar difference has no brackets" 1 "k=1 gives lhs - rhs = -1/12  UNEXPECTED"
  prove "k/(k+3) == k/3" --vars "k : real" --replay "k=1")
mathc_cli_test("a condition is written in Math-c" 1 "holds when U\\(3\\) \\* V\\(0\\) = 0"
  prove "U*V == (x0*V)^(U*x0) + [0 0 0 2*U(3)*V(0)]" --vars "U V : quat")
mathc_cli_test("the unit sphere reads sumsq(U) - 1" 1 "holds when sumsq\\(U\\) - 1 = 0"
  prove "U^U° == x0" --vars "U : quat")

include(${CMAKE_CURRENT_SOURCE_DIR}/expand.cmake)  # expand, matrix, classify and docs/expand.md

mathc_add_test(mathc_cli_tests cli
  LIBRARIES mathc::cli nlohmann_json::nlohmann_json
  SOURCES eval_test.cpp doctest_test.cpp report_test.cpp classify_report_test.cpp suggest_test.cpp repl_test.cpp)
# The JUnit report is also checked by a real XML parser when one is installed (Debian: libxml2-utils).
find_program(MATHC_XMLLINT xmllint)
if(MATHC_XMLLINT)
  target_compile_definitions(mathc_cli_tests PRIVATE MATHC_XMLLINT="${MATHC_XMLLINT}"
                             MATHC_JUNIT_XSD="${CMAKE_CURRENT_SOURCE_DIR}/junit-ant.xsd")
endif()
include(variants.cmake)

# The edges where the command once aborted, hung, left workers behind or printed a wrong number (hardening.sh).
# Under AddressSanitizer a worker has no memory limit (its shadow memory needs terabytes of address space).
set(memory_limit enforced)
if(MATHC_SANITIZE)
  set(memory_limit unenforced)
endif()
foreach(case aborts options signals limits numerics reproducible static)
  add_test(NAME "mathc-verify: hardening: ${case}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hardening.sh $<TARGET_FILE:mathc-verify> ${case} ${memory_limit})
endforeach()
set_tests_properties("mathc-verify: hardening: limits" PROPERTIES COST 27)  # seconds: started among the first

# What a suite, baseline, cache or output someone else prepared can make the binary do (security.sh).
foreach(case writes reads baselines output reports)
  add_test(NAME "mathc-verify: security: ${case}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/security.sh $<TARGET_FILE:mathc-verify> ${case})
endforeach()

# Installed into a temporary prefix: find_package(mathc) from tests/cmake/consumer, and the program run from
# elsewhere (with the install rules: MATHC_INSTALL).
if(MATHC_INSTALL)
  add_test(NAME "mathc-verify: installed, found by find_package, run from anywhere"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  # The README's quick start and docs/api.md's example program, read from the pages, done with the install alone.
  add_test(NAME "mathc-verify: installed, the README's quick start and docs/api.md's example work"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_docs.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
endif()
# run --last-failed and its cache.
add_test(NAME "mathc-verify: run --last-failed decides what failed last time"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/last_failed.sh $<TARGET_FILE:mathc-verify>)
# The .deb packages from cpack, checked by lintian, and a numeric-only build that needs Eigen alone (builds of their
# own: not again under the sanitizers).
if(MATHC_INSTALL AND NOT MATHC_SANITIZE)
  add_test(NAME "mathc-verify: cpack makes a .deb"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} deb)
  # In a tree of its own, beside the other tests (a PROCESSORS 2 would make it wait for every other test to end).
  add_test(NAME "mathc-verify: a numeric-only build needs Eigen alone"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} numeric)
  # cpack's first step brings the build up to date, which in the built tree that CTest runs on checks and makes
  # nothing (1.7 s), so it runs beside the other tests. COST: the two take a minute each, and start first, so
  # that neither is left to run alone at the end.
  set_tests_properties("mathc-verify: cpack makes a .deb" PROPERTIES COST 65)
  set_tests_properties("mathc-verify: a numeric-only build needs Eigen alone" PROPERTIES COST 56)
endif()

# The REPL at a real terminal, a tmux pane (Debian: tmux); piped, through mathc_cli_test below.
find_program(MATHC_TMUX tmux)
if(MATHC_TMUX)
  add_test(NAME "mathc-verify: repl at a terminal: prompt, completion, editing, history"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/repl.sh $<TARGET_FILE:mathc-verify>)
endif()
mathc_cli_test("repl not at a terminal goes on after an error" 2 "^ans = 6$" STDIN repl_session.m repl)
mathc_cli_test("repl not at a terminal reports the error with its caret" 2 "^<input 2>:1:6: error: undefined name 'Q'$"
  STDIN repl_session.m repl)

# The promises of the layout (docs/architecture.md): one printer, diagnostics with their place, the layers.
foreach(case printer located layers)
  add_test(NAME "mathc-verify: architecture: ${case}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture.sh $<TARGET_FILE:mathc-verify> ${PROJECT_SOURCE_DIR} ${case})
endforeach()

# Every console transcript of the pages that have them prints exactly what the page shows, through doctest.
add_test(NAME "mathc-verify: doctest runs the console transcripts of docs/"
         COMMAND $<TARGET_FILE:mathc-verify> doctest --timeout 300 ${PROJECT_SOURCE_DIR}/docs/suites.md
                 ${PROJECT_SOURCE_DIR}/docs/expand.md ${PROJECT_SOURCE_DIR}/docs/repl.md
                 ${PROJECT_SOURCE_DIR}/docs/limits.md ${PROJECT_SOURCE_DIR}/docs/verdicts.md)

# `prove` takes the definitions `run` takes: --load and --variant.
mathc_cli_test("prove --load brings in functions" 0 "^prove.identity  proved"
  prove "cbflip(U, V) == V°^U" --vars "U V : quat" --load ${CMAKE_CURRENT_SOURCE_DIR}/inputs/functions.m)
mathc_cli_test("prove without --load does not know them" 2 "<identity>:1:1: error: undefined function 'cbflip'"
  prove "cbflip(U, V) == V°^U" --vars "U V : quat")
mathc_cli_test("prove --variant puts its rebindings in force" 0 "^prove.identity  proved"
  prove "U*cinv(U) == x0" --vars "U : quat" --variant ${PROJECT_SOURCE_DIR}/proofs/suites/variants/cinv_prose.variant)

# A condition with a pole at some drawn inputs is solved around it (tests/cli/inputs/condition_pole.mcv).
mathc_cli_test("a pole of the condition at a drawn input is no solution there" 0 "^pole.t0  proved"
  run ${CMAKE_CURRENT_SOURCE_DIR}/inputs/condition_pole.mcv)

# The failures named again after a report of several identities, each on one line of at most 100 columns; -q, -v.
foreach(case failure_summary strict selection verbosity errors doctest repl_load shards)
  add_test(NAME "mathc-verify: daily use: ${case}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/daily.sh $<TARGET_FILE:mathc-verify> ${case})
endforeach()

# The reports for CI and for people (docs/reports.md): JUnit against the strict Ant schema, JSON against
# docs/report.schema.json, the self-contained HTML page (ci_reports.sh; 77 when its checker is not installed).
foreach(case junit json html)
  add_test(NAME "mathc-verify: ci reports: ${case}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ci_reports.sh $<TARGET_FILE:mathc-verify> ${PROJECT_SOURCE_DIR} ${case})
  set_tests_properties("mathc-verify: ci reports: ${case}" PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
