# SPDX-License-Identifier: GPL-2.0-or-later
# The second opinion: SymPy and mpmath re-decide every identity of proofs/ from `list --format json --expand`, and
# a disagreement with mathc-verify's verdict fails (sympy_decide.py). Debian's python3-sympy brings both.
find_program(MATHC_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT MATHC_PYTHON3)
  find_program(MATHC_PYTHON3 python3)
endif()
if(MATHC_PYTHON3)
  execute_process(COMMAND ${MATHC_PYTHON3} -c "import sympy, mpmath" RESULT_VARIABLE sympy_status
                  OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT MATHC_PYTHON3 OR NOT sympy_status EQUAL 0)
  message(STATUS "SymPy not found: the second opinion is not among the tests (Debian: python3-sympy)")
  return()
endif()

file(GLOB suites CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/proofs/*.mcv)
set(script ${CMAKE_CURRENT_SOURCE_DIR}/sympy_decide.py)
add_test(NAME "second opinion: SymPy agrees with every verdict of proofs/"
         COMMAND ${MATHC_PYTHON3} ${script} $<TARGET_FILE:mathc-verify> ${suites})
add_test(NAME "second opinion: SymPy catches every verdict of proofs/ flipped"
         COMMAND ${MATHC_PYTHON3} ${script} --flip $<TARGET_FILE:mathc-verify> ${suites})
