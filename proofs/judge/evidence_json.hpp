// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/judge/evidence_json.hpp: the evidence records (proofs/judge/evidence.hpp) as JSON and back, with nlohmann-json: one
// form for the worker's messages and the JSON report, every figure a number, every kind a snake_case name. The
// schema is in docs/reports.md.
#pragma once

#include "proofs/judge/evidence.hpp"

#include <nlohmann/json_fwd.hpp>

namespace mathc::proofs {

void to_json(nlohmann::json& j, const trial_record& t);
void from_json(const nlohmann::json& j, trial_record& t);
void to_json(nlohmann::json& j, const exact_points& e);
void from_json(const nlohmann::json& j, exact_points& e);
void to_json(nlohmann::json& j, const condition_factor& f);
void from_json(const nlohmann::json& j, condition_factor& f);
void to_json(nlohmann::json& j, const failure& f);
void from_json(const nlohmann::json& j, failure& f);
void to_json(nlohmann::json& j, method m);
void from_json(const nlohmann::json& j, method& m);

namespace step {
// Here, where argument-dependent lookup finds them for a std::variant of this namespace's steps.
void to_json(nlohmann::json& j, const proof_step& s);
void from_json(const nlohmann::json& j, proof_step& s);
}  // namespace step

/// A figure as JSON, which has no NaN or infinity: null when it is not finite, so that every reader parses it; and
/// back, null as NaN. The one convention of the worker's messages and of every JSON report.
nlohmann::json number_json(double x);
double number_from_json(const nlohmann::json& j);

/// The snake_case name of each kind, as JSON and the reporters use it.
const char* name_of(method m);
const char* name_of(failure::kind k);
const char* name_of(step::declined::reason r);
/// `checked`, `declined`, ...: the name of a step's alternative.
const char* name_of(const proof_step& s);

}  // namespace mathc::proofs
