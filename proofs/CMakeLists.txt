# SPDX-License-Identifier: GPL-2.0-or-later
# mathc::proofs: the verdict engine (suites, trials, shrinking, symbolic proof, the runner), its verdicts and baselines.
find_package(nlohmann_json 3 QUIET)
if(NOT nlohmann_json_FOUND)
  message(FATAL_ERROR "nlohmann_json not found: install the Debian package nlohmann-json3-dev")
endif()
# cli/ and tests/ link it by name too; an imported target is otherwise seen only in this directory.
set_target_properties(nlohmann_json::nlohmann_json PROPERTIES IMPORTED_GLOBAL TRUE)

add_library(mathc_proofs
  suite.cpp sides.cpp trial.cpp exact.cpp condition.cpp definite.cpp fraction.cpp polynomial.cpp roots.cpp variety.cpp degree.cpp shrink.cpp
  prove.cpp gather.cpp counterexample.cpp exact_points.cpp judge.cpp runner.cpp schedule.cpp worker.cpp wire.cpp
  evidence.cpp evidence_json.cpp
  verdict.cpp baseline.cpp select.cpp classify.cpp)
add_library(mathc::proofs ALIAS mathc_proofs)
target_include_directories(mathc_proofs PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mathc>)
set_target_properties(mathc_proofs PROPERTIES EXPORT_NAME proofs)
target_link_libraries(mathc_proofs PUBLIC mathc::symbolic nlohmann_json::nlohmann_json PRIVATE FLINT::FLINT)
mathc_setup_target(mathc_proofs)
mathc_precompile(mathc_proofs <ginac/ginac.h> <Eigen/Core> <nlohmann/json.hpp>)
