# SPDX-License-Identifier: GPL-2.0-or-later
# mathc::symbolic: the algebra over GiNaC expressions, the twin of mathc::core written from docs/algebra.md.
add_library(mathc_symbolic
  quat.cpp format.cpp hamilton.cpp cb.cpp norm.cpp inverse.cpp det.cpp certified.cpp exact_constant.c residual.cpp symbolic_backend.cpp
  print.cpp matrix.cpp)
add_library(mathc::symbolic ALIAS mathc_symbolic)
target_include_directories(mathc_symbolic PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mathc>)
set_target_properties(mathc_symbolic PROPERTIES EXPORT_NAME symbolic)
# Imported targets' headers are included as system headers, which matters here: Calcium's warn under -Wextra.
target_link_libraries(mathc_symbolic PUBLIC mathc::core PkgConfig::GINAC PkgConfig::CLN PRIVATE FLINT::Calcium)
mathc_setup_target(mathc_symbolic)
mathc_precompile(mathc_symbolic <ginac/ginac.h> <Eigen/Core>)
# The precompiled headers are C++; the bridge to Calcium is C.
set_source_files_properties(exact_constant.c PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
