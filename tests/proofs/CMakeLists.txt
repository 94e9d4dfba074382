# SPDX-License-Identifier: GPL-2.0-or-later
# Tests of mathc::proofs: baselines and selection on hand-built results, the engine, its methods and soundness.
mathc_add_test(mathc_proofs_tests proofs
  LIBRARIES mathc::proofs nlohmann_json::nlohmann_json
  SOURCES baseline_test.cpp select_test.cpp engine_test.cpp variant_test.cpp
          classify_test.cpp method_test.cpp soundness_test.cpp constants_test.cpp judge_test.cpp degree_test.cpp
          schedule_test.cpp)
target_compile_definitions(mathc_proofs_tests PRIVATE MATHC_CLASSIFY_SUITE="${PROJECT_SOURCE_DIR}/proofs/suites/classify.mcv"
                                                   MATHC_SUITES_DIR="${PROJECT_SOURCE_DIR}/proofs/suites")

# Mutants of every true identity of proofs/suites/ (tests/proofs/mutants.hpp): none may be proved falsely, and
# the counterexamples of the false ones are small.
mathc_add_test(mathc_mutation_tests proofs
  LIBRARIES mathc::proofs
  SOURCES mutation_test.cpp shrink_quality_test.cpp mutants.cpp)
target_compile_definitions(mathc_mutation_tests PRIVATE MATHC_SUITES_DIR="${PROJECT_SOURCE_DIR}/proofs/suites")


# `run`, `prove` and `list` on the real executable: exit status and output (tests/cli/expect.sh).
set(expect ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh)
set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/inputs)
function(mathc_run_test name status pattern)
  add_test(NAME "mathc-verify: ${name}" COMMAND ${expect} ${status} "${pattern}" -- $<TARGET_FILE:mathc-verify>
           ${ARGN})
endfunction()
mathc_run_test("run reports each identity and the seed" 0 "^2 identities: 2 ok, 0 unexpected, 0 errors; seed 20261213$"
  run ${inputs}/small.mcv)
mathc_run_test("run marks an unexpected verdict and exits 1" 1 "UNEXPECTED \\(expected holds\\)"
  run ${inputs}/wrong.mcv)
mathc_run_test("run -x stops at the first unexpected verdict" 1
  "stopped at the first unexpected verdict \\(-x\\): 1 of 3 identities decided"
  run ${inputs}/wrong.mcv ${inputs}/small.mcv -x --jobs 1)
mathc_run_test("run --durations lists the slowest" 0 "^ +[0-9]+\\.[0-9]{3} s  small\\.[a-z]+  [a-z]+$"
  run ${inputs}/small.mcv --durations 1)
mathc_run_test("a suite that does not parse names file, line and column" 2
  "unclosed.mcv:6:18: error: expected '\\)' to close '\\(', got '=='" run ${inputs}/unclosed.mcv ${inputs}/small.mcv)
mathc_run_test("no identity of a suite that does not parse is reported" 2 "^2 identities: .* 1 suite file not run"
  run ${inputs}/unclosed.mcv ${inputs}/small.mcv)
mathc_run_test("run --format json has the documented summary" 0
  "\"summary\": \\{\"total\":2,\"ok\":2,\"unexpected\":0,\"errors\":0" run ${inputs}/small.mcv --format json)
mathc_run_test("run --shard checks its argument" 2 "--shard 3/2: I must be between 1 and 2"
  run ${inputs}/small.mcv --shard 3/2)
mathc_run_test("run --filter that matches nothing selects nothing, exit 5" 5 "--filter nothing\\* matches no identity"
  run ${inputs}/small.mcv --filter "nothing*")
mathc_run_test("run --filter names the nearest identities" 5
  "matches no identity; names are suite.name, as small.[a-z_]+; the nearest: small.associative"
  run ${inputs}/small.mcv --filter associativ)
mathc_run_test("an unknown command names the nearest" 2
  "^mathc-verify: error: unknown command 'rnu'; did you mean 'run'\\? The commands: eval, doctest, run" rnu)
mathc_run_test("an unknown option names the nearest, not a file" 2
  "^mathc-verify run: error: unknown option '--trails'; did you mean '--trials'\\?" run --trails 10 ${inputs}/small.mcv)
# Found by review: each was a weaker verdict, a crash that came and went, or a verdict that changed between runs.
mathc_run_test("a function's argument still cancels" 0 "^prove.identity  proved"
  prove "cos((k1^2-1)/(k1-1)) == cos(k1+1)" --vars "k1 : real")
mathc_run_test("a function's argument still cancels, in two inputs" 0 "^prove.identity  proved"
  prove "cos(1/(1/k1+1/k2)) == cos(k1*k2/(k1+k2))" --vars "k1 k2 : real")
mathc_run_test("a power with a symbolic exponent is not a polynomial's" 1 "^prove.identity  refuted"
  prove "k1^(k2+1) == k1^k2" --vars "k1 k2 : real")
mathc_run_test("the expansion limit is on whole nodes, whatever the operands' order" 0 "^prove.identity  proved"
  prove "(k1+k2)*(k1-k2)*(k1^2+k2^2) == k1^4 - k2^4" --vars "k1 k2 : real" --max-terms 3)
mathc_run_test("prove without --vars says how to declare an undefined name" 2
  "error: undefined name 'U': declare the inputs with --vars, as in --vars 'U : quat' \\(the kinds are real, complex, quat and cquat\\)"
  prove "U^V == V^U")
mathc_run_test("expand without --vars says how to declare an undefined name" 2
  "error: undefined name 'U': declare the inputs with --vars, as in --vars 'U : quat'" expand "U^V")
mathc_run_test("with --vars, an undefined name is only that" 2 "error: undefined name 'W'$"
  prove "U^W == U" --vars "U : quat")
mathc_run_test("run --color always colours a report that is not on a terminal" 0 "small\\.transform +.\\[32mproved"
  run ${inputs}/small.mcv --color always)
mathc_run_test("--color before the command" 0 "small\\.transform +.\\[32mproved" --color=always run ${inputs}/small.mcv)
mathc_run_test("--color takes auto, always or never" 2 "--color: sometimes not in \\{auto,always,never\\}" run ${inputs}/small.mcv --color sometimes)
mathc_run_test("an option written with = is known" 0 "^2 identities: 2 ok" run --trials=10 ${inputs}/small.mcv)
mathc_run_test("run --baseline of a missing file is an error" 2 "cannot read baseline"
  run ${inputs}/small.mcv --baseline ${CMAKE_CURRENT_BINARY_DIR}/no-such-baseline.json)
mathc_run_test("list shows suite.name, expectation and statement" 0 "^small.associative  fails  U\\*\\(V\\*S\\) == \\(U\\*V\\)\\*S$"
  list ${inputs}/small.mcv)
mathc_run_test("prove decides one identity" 0 "^prove.identity  proved  \\(checked exactly at 3 random points\\)$"
  prove "U*V == (x0*V)^(U*x0)" --vars "U V : quat")
mathc_run_test("run --help explains the options" 0 "--write-baseline FILE" run --help)
if(MATHC_XMLLINT)
  add_test(NAME "mathc-verify: run --format junit is well-formed XML (xmllint)"
           COMMAND sh -c "\"$1\" run \"$2\" \"$3\" --format junit > junit.xml; test $? -le 1 && \"$4\" --noout junit.xml"
                   sh $<TARGET_FILE:mathc-verify> ${inputs}/small.mcv ${inputs}/wrong.mcv ${MATHC_XMLLINT}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()

# Each suite of proofs/suites/ is a test of its own: every verdict must meet its expectation.
file(GLOB MATHC_SUITES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/proofs/suites/*.mcv)
foreach(suite_file ${MATHC_SUITES})
  get_filename_component(suite_name ${suite_file} NAME_WE)
  add_test(NAME "suite: ${suite_name}" COMMAND mathc-verify run ${suite_file})
endforeach()

# docs/verdicts.md's examples, each compared with the output of its command (tests/cli/doc_block.sh).
function(mathc_verdict_example name status line)
  add_test(NAME "mathc-verify: docs/verdicts.md: ${name}"
           COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/doc_block.sh ${PROJECT_SOURCE_DIR}/docs/verdicts.md ${status}
                   $<TARGET_FILE:mathc-verify> --line ${line})
endfunction()
mathc_verdict_example("proved through the signs of roots" 0
  "prove 'sqrt(sumsq(U^V)) == sqrt(sumsq(U))*sqrt(sumsq(V))' --vars 'U V : quat'")
mathc_verdict_example("proved on a condition" 0 "prove 'U*x0 == U given U(3) == 0' --vars 'U : quat'")
mathc_verdict_example("refuted exactly on a condition" 1
  "prove 'B*x0 == 1.000001*B given B(3) == 0' --vars 'B : quat'")
mathc_verdict_example("conditional on a sphere" 1 "prove 'U^U° == x0' --vars 'U : quat'")
mathc_verdict_example("proved given the sphere" 0 "prove 'U^U° == x0 given sumsq(U) == 1' --vars 'U : quat'")
mathc_verdict_example("numeric where a condition is not used as a sign" 0 "prove 'k == 0 given sqrt(k) == -k' --vars 'k : real'")
mathc_verdict_example("an index that is not an integer exactly is a located error" 1
  "prove 'U(1 + 1e-20) == U(1)' --vars 'U : quat'")
mathc_verdict_example("a condition without real points is an error" 1
  "prove 'U == x0 given sumsq(U) == -1' --vars 'U : quat'")
mathc_verdict_example("a large expansion is decided at exact random points" 0
  "prove 'A^B^C^D^E^F^G^H^I^J^K^L == A^(B^(C^(D^(E^(F^(G^(H^(I^(J^(K^L))))))))))' --vars 'A B C D E F G H I J K L : quat'")
mathc_verdict_example("proved on several conditions" 0
  "prove 'U == V given U(0) == V(0) and [U(1) U(2) U(3)] == [V(1) V(2) V(3)]' --vars 'U V : quat'")
add_subdirectory(redteam)
