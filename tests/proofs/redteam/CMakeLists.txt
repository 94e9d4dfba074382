# SPDX-License-Identifier: GPL-2.0-or-later
# The red-team corpus (identities.txt): truth.py establishes each line's truth with mpmath at 400 digits, without
# mathc-verify; redteam.py runs mathc-verify on every line and fails on a false proof, a false refutation or a
# conditional whose condition does not hold. Debian's python3-sympy brings mpmath and SymPy.
if(NOT MATHC_SYMPY)
  message(STATUS "mpmath or SymPy not found: the red-team corpus is not among the tests (Debian: python3-sympy)")
  return()
endif()

add_test(NAME redteam.truth COMMAND ${MATHC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/truth.py)
set_tests_properties(redteam.truth PROPERTIES LABELS redteam TIMEOUT 600)
add_test(NAME redteam.verdicts
         COMMAND ${MATHC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/redteam.py $<TARGET_FILE:mathc-verify> -j 2)
# COST: the longest test (22 s, 99 s under the sanitizers) starts first, so that it ends with the rest, not after.
set_tests_properties(redteam.verdicts PROPERTIES LABELS redteam TIMEOUT 3600 COST 100)
