# SPDX-License-Identifier: GPL-2.0-or-later
# mathc::cli, every command of mathc-verify as a library the tests link, and the mathc-verify executable.
find_package(CLI11 QUIET CONFIG)
if(NOT CLI11_FOUND)
  message(FATAL_ERROR "CLI11 not found: install the Debian package libcli11-dev")
endif()

add_library(mathc_cli cli.cpp command.cpp cmd_eval.cpp cmd_doctest.cpp doctest.cpp cmd_run.cpp cmd_prove.cpp cmd_list.cpp
  cmd_expand.cpp cmd_matrix.cpp cmd_classify.cpp cmd_diff.cpp json_output.cpp evidence_text.cpp report.cpp report_html.cpp classify_report.cpp suggest.cpp console_doctest.cpp cmd_repl.cpp repl.cpp line_editor.cpp last_failed.cpp
  cmd_conform.cpp conform_report.cpp cmd_merge.cpp)
add_library(mathc::cli ALIAS mathc_cli)
target_link_libraries(mathc_cli PUBLIC mathc::core mathc::proofs PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
# --version names the commit: the file that says it is written at every build, and changes only with it.
add_custom_target(mathc_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/version_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp)
add_dependencies(mathc_cli mathc_version_info)
target_sources(mathc_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp)
# FLINT's header, for the version --version names.
target_link_libraries(mathc_cli PRIVATE FLINT::FLINT)
# The REPL's line editing: BSD libedit, not GNU readline, whose GPL-3 would change the licence of the program.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)
target_link_libraries(mathc_cli PRIVATE PkgConfig::LIBEDIT)
mathc_setup_target(mathc_cli)
mathc_precompile(mathc_cli <ginac/ginac.h> <Eigen/Core> <CLI/CLI.hpp>)
# In batches: every command includes CLI11, whose header alone compiles 1800 inline functions (4 to 6 s a file).
set_target_properties(mathc_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)

add_executable(mathc-verify main.cpp)
target_link_libraries(mathc-verify PRIVATE mathc::cli)
# Symbols bound once at start, not lazily in every worker the runner forks.
target_link_options(mathc-verify PRIVATE -Wl,-z,now)
mathc_setup_target(mathc-verify)
# The man page, from the --help pages (Debian: help2man), written at build time and installed compressed.
find_program(MATHC_HELP2MAN help2man)
if(MATHC_HELP2MAN)
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/mathc-verify.1 ${PROJECT_BINARY_DIR}/mathc-verify.1.gz
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:mathc-verify> -DHELP2MAN=${MATHC_HELP2MAN}
            -DOUT=${PROJECT_BINARY_DIR}/mathc-verify.1 -P ${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake
    DEPENDS mathc-verify ${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake
    COMMENT "Writing the man page mathc-verify.1")
  add_custom_target(mathc_man ALL DEPENDS ${PROJECT_BINARY_DIR}/mathc-verify.1)
  if(MATHC_INSTALL)
    install(FILES ${PROJECT_BINARY_DIR}/mathc-verify.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endif()
else()
  message(STATUS "help2man not found (Debian: help2man): no man page")
endif()

# The suites are found at ../share/mathc-verify/proofs beside the program, installed or not: in the build tree
# (cli/mathc-verify), a link to the sources' proofs/suites/.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/mathc-verify)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/proofs/suites ${PROJECT_BINARY_DIR}/share/mathc-verify/proofs SYMBOLIC)
