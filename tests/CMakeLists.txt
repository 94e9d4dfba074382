# SPDX-License-Identifier: GPL-2.0-or-later
# One Catch2 executable per tested folder, each case registered with CTest under the folder's prefix.
include(Catch)

# mathc_add_test(NAME PREFIX LIBRARIES... SOURCES...): an executable NAME from SOURCES, linked with LIBRARIES.
function(mathc_add_test name prefix)
  cmake_parse_arguments(ARG "" "" "LIBRARIES;SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE Catch2::Catch2WithMain ${ARG_LIBRARIES})
  mathc_setup_target(${name})
  # The tests' own code optimised less than the libraries it exercises: their files (Catch2's cases, each a long
  # function of assertions) compile in a fifth less time at -O1 than at -O2 (report_test.cpp: 14.1 s, 10.8 s).
  # A Debug build (the sanitizer tree's libraries are at -O1) has them at -O0: half the time under the sanitizers.
  target_compile_options(${name} PRIVATE $<$<CONFIG:RelWithDebInfo>:-O1> $<$<CONFIG:Debug>:-O0>)
  # GiNaC's header only where GiNaC is linked: it has static initialisers.
  if(ARG_LIBRARIES STREQUAL "mathc::core")
    mathc_precompile(${name} <catch2/catch.hpp> <Eigen/Core>)
  else()
    mathc_precompile(${name} <catch2/catch.hpp> <ginac/ginac.h> <Eigen/Core>)
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${prefix}: ")
endfunction()

mathc_add_test(mathc_core_tests core
  LIBRARIES mathc::core
  SOURCES core/algebra_test.cpp core/examples_test.cpp core/errors_test.cpp core/lanes_test.cpp)

mathc_add_test(mathc_lang_tests lang
  LIBRARIES mathc::core
  SOURCES core/lang/lexer_test.cpp core/lang/parser_test.cpp core/lang/diagnostic_test.cpp core/lang/function_test.cpp
          core/lang/error_test.cpp)
if(MATHC_NUMERIC_ONLY)  # the numeric algebra and the language alone
  return()
endif()

mathc_add_test(mathc_symbolic_tests symbolic
  LIBRARIES mathc::symbolic nlohmann_json::nlohmann_json
  SOURCES symbolic/quat_test.cpp symbolic/hamilton_test.cpp symbolic/cb_test.cpp symbolic/inverse_test.cpp
          symbolic/det_test.cpp symbolic/norm_test.cpp symbolic/errors_test.cpp symbolic/differential_test.cpp
          symbolic/evaluate_test.cpp symbolic/print_test.cpp symbolic/matrix_test.cpp symbolic/function_test.cpp
          symbolic/certified_test.cpp)
# The built-in table through both backends: a test of core/lang/, built where the symbolic backend is.
mathc_add_test(mathc_lang_backend_tests lang
  LIBRARIES mathc::symbolic
  SOURCES core/lang/builtins_test.cpp)
# expand's LaTeX is also compiled by pdflatex when it is installed (Debian: texlive-latex-base).
find_program(MATHC_PDFLATEX pdflatex)
if(MATHC_PDFLATEX)
  target_compile_definitions(mathc_symbolic_tests PRIVATE MATHC_PDFLATEX="${MATHC_PDFLATEX}")
endif()


# Debian's python3 with SymPy and mpmath (python3-sympy), for the second opinion and the red-team corpus: the
# tests that need them are left out without it.
find_program(MATHC_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT MATHC_PYTHON3)
  find_program(MATHC_PYTHON3 python3)
endif()
set(MATHC_SYMPY OFF)
if(MATHC_PYTHON3)
  execute_process(COMMAND ${MATHC_PYTHON3} -c "import sympy, mpmath" RESULT_VARIABLE sympy_status
                  OUTPUT_QUIET ERROR_QUIET)
  if(sympy_status EQUAL 0)
    set(MATHC_SYMPY ON)
  endif()
endif()

add_subdirectory(cli)
add_subdirectory(proofs)
add_subdirectory(second_opinion)
add_subdirectory(conform)
add_subdirectory(cmake)
if(MATHC_SANITIZE)
  add_subdirectory(sanitize)
endif()
