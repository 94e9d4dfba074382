# SPDX-License-Identifier: GPL-2.0-or-later
# mathc::core: the numeric algebra (Eigen) and, later, the Math-c front end.
add_library(mathc_core
  quat.cpp mode.cpp format.cpp hamilton.cpp cb.cpp norm.cpp inverse.cpp det.cpp
  lang/builtins.cpp lang/numeric_backend.cpp lang/print.cpp lang/session.cpp)
add_library(mathc::core ALIAS mathc_core)
target_include_directories(mathc_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(mathc_core PUBLIC Eigen3::Eigen)
mathc_setup_target(mathc_core)
mathc_precompile(mathc_core <Eigen/Core> <string> <vector> <map>)
target_sources(mathc_core PRIVATE lang/source.cpp lang/diagnostic.cpp lang/lexer.cpp lang/ast.cpp lang/parser.cpp
  lang/numeric_input.cpp lang/definitions.cpp)
