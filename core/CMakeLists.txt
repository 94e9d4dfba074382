# SPDX-License-Identifier: GPL-2.0-or-later
# mathc::lang, the Math-c language: sources and diagnostics, lexer, parser, syntax tree, the built-in table,
# definitions and the evaluator template. No Eigen, no GiNaC: both backends build on it.
add_library(mathc_lang
  lang/source.cpp lang/files.cpp lang/deadline.cpp lang/diagnostic.cpp lang/lexer.cpp lang/ast.cpp lang/parser.cpp lang/builtins.cpp
  lang/definitions.cpp lang/mode.cpp lang/error.cpp lang/suggest.cpp)
add_library(mathc::lang ALIAS mathc_lang)
target_include_directories(mathc_lang PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mathc>)
set_target_properties(mathc_lang PROPERTIES EXPORT_NAME lang)
mathc_setup_target(mathc_lang)

# mathc::core: the numeric algebra (Eigen), the numeric backend of the language and the numeric session.
add_library(mathc_core
  quat.cpp format.cpp hamilton.cpp cb.cpp norm.cpp inverse.cpp det.cpp
  numeric_backend.cpp numeric_input.cpp print.cpp session.cpp external.cpp)
add_library(mathc::core ALIAS mathc_core)
target_include_directories(mathc_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mathc>)
set_target_properties(mathc_core PROPERTIES EXPORT_NAME core)
target_link_libraries(mathc_core PUBLIC mathc::lang Eigen3::Eigen)
mathc_setup_target(mathc_core)
mathc_precompile(mathc_core <Eigen/Core> <string> <vector> <map>)
