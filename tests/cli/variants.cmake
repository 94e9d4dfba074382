# SPDX-License-Identifier: GPL-2.0-or-later
# tests/cli/variants.cmake: functions, `run --load`, `run --variant` and `diff --variant` on the real executable
# (docs/variants.md), included from tests/cli/CMakeLists.txt after mathc_cli_test is defined.
set(variants ${PROJECT_SOURCE_DIR}/proofs/suites/variants)
set(suites ${PROJECT_SOURCE_DIR}/proofs/suites)
set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/inputs)

mathc_cli_test("docs/variants.md runs as a doctest" 0 "doctest: [0-9]+ passed, 0 failed"
  doctest ${PROJECT_SOURCE_DIR}/docs/variants.md)

# The shipped variants' diffs, as docs/variants.md shows them.
mathc_cli_test("diff: cinv by the prose makes cinv_right proved" 0
  "^inverse.cinv_right +conditional when U\\(3\\) = 0 -> proved$"
  diff --variant ${variants}/cinv_prose.variant ${suites}/inverse.mcv --trials 200)
mathc_cli_test("diff: cinv by the prose, summary" 0
  "^variant cinv_prose: 11 identities, 3 changed, 0 broken; seed 20261213$"
  diff --variant ${variants}/cinv_prose.variant ${suites}/inverse.mcv --trials 200)
mathc_cli_test("diff --format json" 0
  "\\{\"suite\":\"inverse\",\"name\":\"cinv_right\",\"before\":\\{\"verdict\":\"conditional\",\"condition\":\"U3\"\\},\"after\":\\{\"verdict\":\"proved\",\"condition\":null\\},\"changed\":true,\"broken\":false\\}"
  diff --variant ${variants}/cinv_prose.variant ${suites}/inverse.mcv --trials 200 --format json)
mathc_cli_test("diff --all shows unchanged identities" 0 "^inverse.qinv_left +proved -> proved$"
  diff --variant ${variants}/cinv_prose.variant ${suites}/inverse.mcv --trials 200 --all)
mathc_cli_test("diff: the dual qinv with conjugates breaks the two-sided inverse" 1
  "^cquat.dual_qinv_left +proved -> conditional when sumsq\\(real\\(A\\)\\) - 1 = 0  BROKEN \\(held before\\)$"
  diff --variant ${variants}/dual_qinv_conjugate.variant ${suites}/cquat.mcv --trials 200)
mathc_cli_test("diff: the default qinv as printed breaks the complex IK" 1
  "^ik.complex_solution_1 +proved -> refuted  BROKEN \\(held before\\)$"
  diff --variant ${variants}/default_qinv_printed.variant ${suites}/ik.mcv --trials 200)

# run with a variant or loaded functions.
mathc_cli_test("run --variant decides under the rebindings" 1 "inverse.cinv_right +proved .*UNEXPECTED \\(expected fails\\)"
  run ${suites}/inverse.mcv --variant ${variants}/cinv_prose.variant --trials 200)
mathc_cli_test("run --load brings in functions" 0 "^2 identities: 2 ok, 0 unexpected, 0 errors; seed 20261213$"
  run ${inputs}/uses_functions.mcv --load ${inputs}/functions.m --trials 200)
mathc_cli_test("a suite's load brings in functions" 0 "^2 identities: 2 ok, 0 unexpected, 0 errors; seed 20261213$"
  run ${inputs}/loads_functions.mcv --trials 200)
mathc_cli_test("run without its functions reports the undefined function" 2 "uses_functions.mcv:5:20: error: undefined function 'cbflip'"
  run ${inputs}/uses_functions.mcv --trials 20)

# Bad input: file:line:col, exit 2.
mathc_cli_test("rebinding a name that is not a built-in" 2
  "bad_rebind.variant:4:8: error: cannot rebind 'foo': not a built-in function$"
  diff --variant ${inputs}/bad_rebind.variant ${suites}/inverse.mcv)
mathc_cli_test("rebinding twice" 2 "twice.variant:5:8: error: rebinding 'cinv' twice \\(first at 4:1\\)$"
  run ${suites}/inverse.mcv --variant ${inputs}/twice.variant)
mathc_cli_test("a function defined twice in one file" 2
  "redefined.m:7:14: error: redefining 'f' \\(first defined at 3:1\\)$"
  run ${inputs}/uses_functions.mcv --load ${inputs}/redefined.m)
mathc_cli_test("a function without its end" 2
  "unclosed_function.m:4:9: error: expected 'end' to close function 'f' \\(opened at 3:1\\), got end of input$"
  run ${inputs}/uses_functions.mcv --load ${inputs}/unclosed_function.m)
mathc_cli_test("a call with the wrong number of arguments" 2 "^<stdin>:6:1: error: f takes 2 arguments, got 3$"
  STDIN wrong_arity.m eval)
mathc_cli_test("a function that does not set its output" 2 "^<stdin>:6:1: error: f did not set its output 'W'$"
  STDIN missing_output.m eval)
mathc_cli_test("runaway recursion" 2
  "^<stdin>:6:1: error: recursion deeper than 200 calls in 'f' \\(in 'f' at <stdin>:4:7\\)$"
  STDIN runaway.m eval)
mathc_cli_test("diff needs a variant" 2 "--variant is required" diff ${suites}/inverse.mcv)

# docs/variants.md's diff blocks, each compared with the output of its command (tests/cli/doc_block.sh).
set(doc ${PROJECT_SOURCE_DIR}/docs/variants.md)
function(mathc_doc_block name status)
  add_test(NAME "mathc-verify: docs/variants.md: ${name}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/doc_block.sh ${doc} ${status} $<TARGET_FILE:mathc-verify> ${ARGN})
endfunction()
mathc_doc_block("cinv_prose" 0 diff --variant proofs/suites/variants/cinv_prose.variant proofs/suites/inverse.mcv)
mathc_doc_block("dual_qinv_conjugate" 1 diff --variant proofs/suites/variants/dual_qinv_conjugate.variant proofs/suites/cquat.mcv)
mathc_doc_block("default_qinv_printed" 1 diff --variant proofs/suites/variants/default_qinv_printed.variant
  proofs/suites/cquat.mcv proofs/suites/general_solution.mcv proofs/suites/ik.mcv)
