# SPDX-License-Identifier: GPL-2.0-or-later
# mathc::proofs: the verdict engine (suites, trials, shrinking, symbolic proof, the runner), its verdicts and baselines.
find_package(nlohmann_json 3 QUIET)
if(NOT nlohmann_json_FOUND)
  message(FATAL_ERROR "nlohmann_json not found: install the Debian package nlohmann-json3-dev")
endif()
# cli/ and tests/ link it by name too; an imported target is otherwise seen only in this directory.
set_target_properties(nlohmann_json::nlohmann_json PROPERTIES IMPORTED_GLOBAL TRUE)

# By stage, as an identity meets them: read and selected, its trials gathered, proved, evaluated exactly, judged;
# the runner and its workers around them; baselines and the classification table over many verdicts; and conform/,
# which holds a user's implementation of the operators against the reference.
add_library(mathc_proofs
  identity/suite.cpp identity/sides.cpp identity/select.cpp identity/keywords.cpp identity/symbolic_value.cpp
  gather/gather.cpp gather/trial.cpp gather/shrink.cpp
  prove/prove.cpp prove/variety.cpp prove/roots.cpp prove/definite.cpp prove/fraction.cpp prove/polynomial.cpp
  prove/degree.cpp
  exact/exact.cpp exact/exact_points.cpp exact/counterexample.cpp exact/condition.cpp
  judge/judge.cpp judge/verdict.cpp judge/evidence.cpp judge/evidence_json.cpp
  run/runner.cpp run/schedule.cpp run/worker.cpp run/wire.cpp
  compare/baseline.cpp compare/classify.cpp
  conform/operators.cpp conform/inputs.cpp conform/compare.cpp conform/shrink.cpp conform/conventions.cpp
  conform/conform.cpp conform/plugin.cpp conform/program.cpp conform/storage.cpp conform/suites.cpp
  api/mathc.cpp)
add_library(mathc::proofs ALIAS mathc_proofs)
# <mathc/mathc.hpp>, the embedding façade (proofs/api/mathc.hpp), from include/ installed, from a copy built.
configure_file(api/mathc.hpp ${PROJECT_BINARY_DIR}/api/mathc/mathc.hpp COPYONLY)
target_include_directories(mathc_proofs PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/api> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mathc>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(mathc_proofs PROPERTIES EXPORT_NAME proofs)
target_link_libraries(mathc_proofs PUBLIC mathc::symbolic nlohmann_json::nlohmann_json PRIVATE FLINT::FLINT ${CMAKE_DL_LIBS})
mathc_setup_target(mathc_proofs)
mathc_precompile(mathc_proofs <ginac/ginac.h> <Eigen/Core> <nlohmann/json.hpp>)

# The shipped adapters of `conform --adapter` (proofs/conform/adapters/).
add_subdirectory(conform/adapters)
