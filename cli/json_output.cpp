// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/json_output.hpp"

#include "proofs/judge/evidence_json.hpp"

#include <ostream>

namespace mathc::cli {
namespace {

using json = nlohmann::ordered_json;

json value_of(const proofs::input_value& v) {
  auto complex_pair = [](std::complex<double> z) { return json::array({number_or_null(z.real()), number_or_null(z.imag())}); };
  if (v.components.size() == 1)
    return v.complex ? complex_pair(v.components[0]) : number_or_null(v.components[0].real());
  json list = json::array();
  for (auto const& z : v.components) list.push_back(v.complex ? complex_pair(z) : number_or_null(z.real()));
  return list;
}

}  // namespace

json number_or_null(double x) { return json(proofs::number_json(x)); }  // the one convention for a non-finite figure

void write_json_document(std::ostream& out, const json& doc, const std::string& rows) {
  auto dump = [](const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); };
  out << "{";
  bool first = true;
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    out << (first ? "" : ",\n ") << dump(it.key()) << ": ";
    first = false;
    if (it.key() != rows || !it->is_array()) {
      out << dump(*it);
      continue;
    }
    out << "[";
    for (std::size_t k = 0; k < it->size(); ++k) out << (k ? ",\n  " : "\n  ") << dump((*it)[k]);
    out << (it->empty() ? "]" : "\n ]");
  }
  out << "}\n";
}

json inputs_json(const std::vector<proofs::input_value>& inputs) {
  json object = json::object();
  for (const auto& v : inputs) object[v.name] = value_of(v);
  return object;
}

nlohmann::ordered_json expansion_json(const sym::expansion& e) {
  sym::expansion_texts const t = sym::texts_of(e);
  nlohmann::ordered_json out;
  if (e.complex) {
    out["re"] = t.re;
    out["im"] = t.im;
  } else {
    out["components"] = t.re;
  }
  out["shape"] = {e.rows, e.cols};
  if (!t.denominator.empty()) out["denominator"] = t.denominator;
  return out;
}

nlohmann::ordered_json matrix_json(const sym::linear_map& m, const std::vector<sym::variable>& variables) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& row : m.entries) {
    nlohmann::ordered_json entries = nlohmann::ordered_json::array();
    for (const auto& x : row) entries.push_back(sym::print(x, sym::print_style::text, variables));
    rows.push_back(std::move(entries));
  }
  return {{"matrix", std::move(rows)}, {"rows", m.row_labels}, {"columns", m.column_labels}};
}

}  // namespace mathc::cli
