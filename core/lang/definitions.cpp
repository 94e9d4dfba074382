// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/definitions.cpp: function tables, reading definitions files, and combining them.
#include "core/lang/definitions.hpp"

#include "core/lang/diagnostic.hpp"
#include "core/lang/parser.hpp"


namespace mathc::lang {

const function_definition* definitions::find_function(const std::string& name) const {
  auto it = functions.find(name);
  return it == functions.end() ? nullptr : it->second.get();
}

bool overlap(const rebinding& a, const rebinding& b) {
  if (a.target != b.target) return false;
  if (a.mode && b.mode && *a.mode != *b.mode) return false;
  for (std::size_t k = 0; k < a.kinds.size() && k < b.kinds.size(); ++k)
    if (a.kinds[k] && b.kinds[k] && *a.kinds[k] != *b.kinds[k]) return false;
  return true;
}

unsigned rebind_bit(const rebind_target& t) {
  if (const auto* b = std::get_if<builtin>(&t)) return 1u << static_cast<unsigned>(*b);
  return 1u << (24 + static_cast<unsigned>(std::get<quat_operator>(t)));
}

bool has_kind(std::size_t rows, std::size_t cols, bool complex, input_kind kind) {
  bool const quat = (rows == 1 && cols == 4) || (rows == 4 && cols == 1);
  bool const scalar = rows == 1 && cols == 1;
  return (components(kind) == 4 ? quat : scalar) && complex == is_complex(kind);
}

std::shared_ptr<const definitions> with_function(const std::shared_ptr<const definitions>& d,
                                                 std::shared_ptr<const function_definition> f) {
  auto out = d ? std::make_shared<definitions>(*d) : std::make_shared<definitions>();
  out->functions[f->name] = std::move(f);
  return out;
}

std::string position(const source_file& file, source_span span) {
  location const l = locate(file.text, span.offset);
  return std::to_string(l.line) + ":" + std::to_string(l.column);
}

std::shared_ptr<const definitions> load_definitions(const std::string& path, definitions_kind kind) {
  auto const file = std::make_shared<const source_file>(read_source(path));
  try {
    return std::make_shared<const definitions>(parse_definitions(file, kind));
  } catch (error& e) {
    e.in(file);
    throw;
  }
}

std::shared_ptr<const definitions> merge(const std::shared_ptr<const definitions>& a,
                                         const std::shared_ptr<const definitions>& b) {
  if (!b) return a;
  if (!a) return b;
  auto out = std::make_shared<definitions>(*a);
  auto fail = [](const std::shared_ptr<const source_file>& file, source_span span, const std::string& message) {
    throw error(message, span, error_kind::syntax).in(file);
  };
  if (!b->variant.empty()) {
    if (!out->variant.empty() && out->variant != b->variant)
      throw error("two variants in force, '" + out->variant + "' and '" + b->variant + "'", error_kind::syntax);
    out->variant = b->variant;
  }
  for (const auto& [name, f] : b->functions) {
    auto const it = out->functions.find(name);
    if (it == out->functions.end()) {
      out->functions[name] = f;
      continue;
    }
    const function_definition& first = *it->second;
    // The same file read twice (a suite's `load` and `--load`) defines the same function twice: not a conflict.
    bool const same = first.file && f->file && first.file->name == f->file->name &&
                      first.span.offset == f->span.offset && first.file->text == f->file->text;
    if (same) continue;
    std::string const where = first.file ? first.file->name + ":" + position(*first.file, first.span) : "?";
    fail(f->file, f->name_span, "redefining '" + name + "' (first defined at " + where + ")");
  }
  for (const auto& r : b->rebindings) {
    bool duplicate = false;
    for (const auto& q : out->rebindings) {
      if (!overlap(*q, *r)) continue;
      if (q->file && r->file && q->file->name == r->file->name && q->span.offset == r->span.offset) {
        duplicate = true;
        break;
      }
      std::string const where = q->file ? q->file->name + ":" + position(*q->file, q->span) : "?";
      fail(r->file, r->span, "rebinding '" + r->spelling + "' twice (first at " + where + ")");
    }
    if (!duplicate) out->rebindings.push_back(r);
  }
  return out;
}

}  // namespace mathc::lang
