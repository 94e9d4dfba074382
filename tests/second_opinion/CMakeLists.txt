# SPDX-License-Identifier: GPL-2.0-or-later
# The second opinion: SymPy and mpmath re-decide every identity of proofs/suites/ from `list --format json --expand`, and
# a disagreement with mathc-verify's verdict fails (sympy_decide.py). Debian's python3-sympy brings both.
if(NOT MATHC_SYMPY)
  message(STATUS "SymPy not found: the second opinion is not among the tests (Debian: python3-sympy)")
  return()
endif()

file(GLOB suites CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/proofs/suites/*.mcv)
set(script ${CMAKE_CURRENT_SOURCE_DIR}/sympy_decide.py)
add_test(NAME "second opinion: SymPy agrees with every verdict of proofs/suites/"
         COMMAND ${MATHC_PYTHON3} ${script} $<TARGET_FILE:mathc-verify> ${suites})
add_test(NAME "second opinion: SymPy catches every verdict of proofs/suites/ flipped"
         COMMAND ${MATHC_PYTHON3} ${script} --flip $<TARGET_FILE:mathc-verify> ${suites})
# COST, in seconds: among the longest tests, so they start first.
set_tests_properties("second opinion: SymPy agrees with every verdict of proofs/suites/" PROPERTIES COST 48)
set_tests_properties("second opinion: SymPy catches every verdict of proofs/suites/ flipped" PROPERTIES COST 31)
