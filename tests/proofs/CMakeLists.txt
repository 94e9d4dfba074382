# SPDX-License-Identifier: GPL-2.0-or-later
# Tests of mathc::proofs: reports, baselines and selection on hand-built results; the engine's tests join them.
mathc_add_test(mathc_proofs_tests proofs
  LIBRARIES mathc::proofs nlohmann_json::nlohmann_json
  SOURCES report_test.cpp baseline_test.cpp select_test.cpp engine_test.cpp)

# The JUnit report is also checked by a real XML parser when one is installed (Debian: libxml2-utils).
find_program(MATHC_XMLLINT xmllint)
if(MATHC_XMLLINT)
  target_compile_definitions(mathc_proofs_tests PRIVATE MATHC_XMLLINT="${MATHC_XMLLINT}")
endif()
