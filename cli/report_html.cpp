// SPDX-License-Identifier: GPL-2.0-or-later
// cli/report_html.cpp: the HTML report, its typeset statements and its inline SVG plots.
#include "cli/report_html.hpp"

#include "cli/evidence_text.hpp"
#include "proofs/gather/trial.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <complex>
#include <cstdio>
#include <ostream>

namespace mathc::cli {

using namespace proofs;

namespace {

constexpr std::size_t segment_points = 50;  // along first found -> counterexample
constexpr std::size_t slice_cells = 40;     // per side of the slice

std::string decimal(double x, const char* spec = "%.3g") {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, spec, x);
  return buffer;
}

bool is_name_byte(unsigned char c) { return std::isalnum(c) || c == '_' || c >= 0x80; }

// ---------------------------------------------------------------------------------------------------------------
// Plots

/// `n` points evenly along the segment from `from` to `to`, both included; none when the two do not have the same
/// inputs and components.
std::vector<input_point> segment(const input_point& from, const input_point& to, std::size_t n) {
  if (from.size() != to.size()) return {};
  for (std::size_t k = 0; k < from.size(); ++k)
    if (from[k].components.size() != to[k].components.size()) return {};
  std::vector<input_point> out;
  for (std::size_t i = 0; i < n; ++i) {
    double const t = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    input_point p = to;
    for (std::size_t k = 0; k < p.size(); ++k) {
      p[k].exact.clear();  // the doubles are the values along the way
      for (std::size_t c = 0; c < p[k].components.size(); ++c)
        p[k].components[c] = from[k].components[c] + t * (to[k].components[c] - from[k].components[c]);
    }
    out.push_back(std::move(p));
  }
  return out;
}

/// A polyline plot of |LHS - RHS| against the position t along the segment, broken where undefined.
std::string segment_svg(const std::vector<residual_sample>& samples) {
  constexpr double width = 520, height = 220, left = 70, right = 20, top = 15, bottom = 40;
  double top_value = 0;
  for (const auto& s : samples)
    if (s.defined && std::isfinite(s.difference)) top_value = std::max(top_value, s.difference);
  if (top_value <= 0) top_value = 1;
  auto x_of = [&](std::size_t i) {
    return left + (width - left - right) * static_cast<double>(i) / static_cast<double>(samples.size() - 1);
  };
  auto y_of = [&](double v) { return top + (height - top - bottom) * (1 - v / top_value); };
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot segment\" width=\"" + decimal(width) +
                    "\" height=\"" + decimal(height) + "\" viewBox=\"0 0 " + decimal(width) + " " + decimal(height) +
                    "\" role=\"img\" aria-label=\"|lhs - rhs| from the first-found input to the counterexample\">\n";
  svg += "<rect class=\"frame\" x=\"" + decimal(left) + "\" y=\"" + decimal(top) + "\" width=\"" +
         decimal(width - left - right) + "\" height=\"" + decimal(height - top - bottom) + "\"/>\n";
  std::string run;
  auto flush = [&] {
    if (!run.empty()) svg += "<polyline class=\"residual\" points=\"" + run + "\"/>\n";
    run.clear();
  };
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    if (!s.defined || !std::isfinite(s.difference)) {
      flush();
      continue;
    }
    run += (run.empty() ? "" : " ") + decimal(x_of(i), "%.1f") + "," + decimal(y_of(s.difference), "%.1f");
    svg += "<circle class=\"" + std::string(s.holds ? "holds" : "fails") + "\" cx=\"" + decimal(x_of(i), "%.1f") +
           "\" cy=\"" + decimal(y_of(s.difference), "%.1f") + "\" r=\"2\"/>\n";
  }
  flush();
  auto text = [&](double x, double y, const char* anchor, const std::string& words) {
    svg += "<text x=\"" + decimal(x, "%.1f") + "\" y=\"" + decimal(y, "%.1f") + "\" text-anchor=\"" + anchor + "\">" +
           xml_escape(words) + "</text>\n";
  };
  text(left - 6, y_of(top_value) + 4, "end", decimal(top_value));
  text(left - 6, y_of(0) + 4, "end", "0");
  text(left, height - bottom + 16, "start", "first found");
  text(width - right, height - bottom + 16, "end", "counterexample");
  text((left + width - right) / 2, height - 6, "middle", "|lhs - rhs| along the segment");
  return svg + "</svg>\n";
}

/// One input component of a slice: `U(3)`, its value at the centre and half the width of the range shown.
struct slice_axis {
  std::size_t input = 0, component = 0;
  std::string label;
  double centre = 0, half = 1;
};

/// The symbol of a component as the condition's factors write it (`U3`, `k`), and as Math-c does (`U(3)`).
std::string symbol_of(const input_value& v, std::size_t c) {
  return v.components.size() > 1 ? v.name + std::to_string(c) : v.name;
}

bool names_symbol(const std::string& text, const std::string& symbol) {
  for (std::size_t at = text.find(symbol); at != std::string::npos; at = text.find(symbol, at + 1)) {
    bool const starts = at == 0 || !is_name_byte(static_cast<unsigned char>(text[at - 1]));
    std::size_t const end = at + symbol.size();
    bool const ends = end == text.size() || !is_name_byte(static_cast<unsigned char>(text[end]));
    if (starts && ends) return true;
  }
  return false;
}

/// Two components to slice over: those the condition names first, then the others in order; fewer than two
/// when the identity has fewer.
std::vector<slice_axis> slice_axes(const result& r) {
  std::vector<slice_axis> named, others;
  for (std::size_t k = 0; k < r.counter->inputs.size(); ++k) {
    const input_value& v = r.counter->inputs[k];
    for (std::size_t c = 0; c < v.components.size(); ++c) {
      double const centre = v.components[c].real();
      // Twice the centre's size each way: a component's 0, where conditions often are, is in the slice.
      slice_axis a{k, c, v.components.size() > 1 ? v.name + "(" + std::to_string(c) + ")" : v.name, centre,
                   std::max(1.0, 2 * std::abs(centre))};
      if (v.complex) a.label = "re " + a.label;
      bool in_condition = false;
      for (const auto& f : r.condition_factors) in_condition = in_condition || names_symbol(f.text, symbol_of(v, c));
      (in_condition ? named : others).push_back(a);
    }
  }
  named.insert(named.end(), others.begin(), others.end());
  if (named.size() > 2) named.resize(2);
  return named;
}

/// The value of cell `i` of `slice_cells` along an axis: the centre is cell slice_cells / 2 exactly.
double cell_value(const slice_axis& a, std::size_t i) {
  double const half_cells = static_cast<double>(slice_cells / 2);
  return a.centre + a.half * (static_cast<double>(i) - half_cells) / half_cells;
}

std::vector<input_point> slice_points(const input_point& centre, const slice_axis& x, const slice_axis& y) {
  std::vector<input_point> out;
  for (std::size_t row = 0; row < slice_cells; ++row)
    for (std::size_t col = 0; col < slice_cells; ++col) {
      input_point p = centre;
      for (auto& v : p) v.exact.clear();
      auto set = [&](const slice_axis& a, double value) {
        auto& z = p[a.input].components[a.component];
        z = {value, z.imag()};
      };
      set(x, cell_value(x, col));
      set(y, cell_value(y, slice_cells - 1 - row));  // the first row at the top is the largest value
      out.push_back(std::move(p));
    }
  return out;
}

/// A cell's colour: green where the identity holds, grey where undefined, else from light to dark red as
/// log10 |LHS - RHS| goes from `low` to `high`.
std::string cell_colour(const residual_sample& s, double low, double high) {
  if (!s.defined || !std::isfinite(s.difference)) return "#bdbdbd";
  if (s.holds) return "#1a9850";
  double const f = high > low ? std::clamp((std::log10(s.difference) - low) / (high - low), 0.0, 1.0) : 1.0;
  auto mix = [&](int a, int b) { return std::to_string(static_cast<int>(std::lround(a + f * (b - a)))); };
  return "rgb(" + mix(254, 165) + "," + mix(224, 15) + "," + mix(139, 21) + ")";
}

std::string slice_svg(const slice_axis& x, const slice_axis& y, const std::vector<residual_sample>& samples) {
  constexpr double cell = 8, left = 60, top = 10, bottom = 45, legend = 150;
  double const side = cell * slice_cells, width = left + side + legend, height = top + side + bottom;
  double low = INFINITY, high = -INFINITY;
  for (const auto& s : samples)
    if (s.defined && !s.holds && std::isfinite(s.difference) && s.difference > 0) {
      low = std::min(low, std::log10(s.difference));
      high = std::max(high, std::log10(s.difference));
    }
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot slice\" width=\"" + decimal(width) +
                    "\" height=\"" + decimal(height) + "\" viewBox=\"0 0 " + decimal(width) + " " + decimal(height) +
                    "\" role=\"img\" aria-label=\"where the identity holds, over " + xml_escape(x.label, true) +
                    " and " + xml_escape(y.label, true) + "\">\n";
  for (std::size_t row = 0; row < slice_cells; ++row)
    for (std::size_t col = 0; col < slice_cells; ++col)
      svg += "<rect x=\"" + decimal(left + cell * static_cast<double>(col)) + "\" y=\"" +
             decimal(top + cell * static_cast<double>(row)) + "\" width=\"" + decimal(cell) + "\" height=\"" +
             decimal(cell) + "\" fill=\"" + cell_colour(samples[row * slice_cells + col], low, high) + "\"/>\n";
  // The counterexample, at the centre cell.
  double const centre_x = left + cell * (slice_cells / 2 + 0.5), centre_y = top + cell * (slice_cells / 2 - 0.5);
  svg += "<circle class=\"centre\" cx=\"" + decimal(centre_x) + "\" cy=\"" + decimal(centre_y) + "\" r=\"4\"/>\n";
  auto text = [&](double tx, double ty, const char* anchor, const std::string& words) {
    svg += "<text x=\"" + decimal(tx, "%.1f") + "\" y=\"" + decimal(ty, "%.1f") + "\" text-anchor=\"" + anchor +
           "\">" + xml_escape(words) + "</text>\n";
  };
  text(left, top + side + 14, "start", decimal(cell_value(x, 0)));
  text(left + side, top + side + 14, "end", decimal(cell_value(x, slice_cells - 1)));
  text(left + side / 2, top + side + 32, "middle", x.label);
  text(left - 4, top + side, "end", decimal(cell_value(y, 0)));
  text(left - 4, top + 10, "end", decimal(cell_value(y, slice_cells - 1)));
  text(left - 4, top + side / 2, "end", y.label);
  double const lx = left + side + 12;
  auto key = [&](double ky, const std::string& fill, const std::string& words) {
    svg += "<rect x=\"" + decimal(lx) + "\" y=\"" + decimal(ky) + "\" width=\"10\" height=\"10\" fill=\"" + fill + "\"/>\n";
    text(lx + 14, ky + 9, "start", words);
  };
  key(top, "#1a9850", "holds");
  key(top + 16, "rgb(254,224,139)", std::isfinite(low) ? "fails, 1e" + decimal(low, "%.0f") : "fails");
  key(top + 32, "rgb(165,15,21)", std::isfinite(high) ? "fails, 1e" + decimal(high, "%.0f") : "fails");
  key(top + 48, "#bdbdbd", "undefined");
  text(lx, top + 76, "start", "o counterexample");
  return svg + "</svg>\n";
}

// ---------------------------------------------------------------------------------------------------------------
// The page

constexpr const char* style = R"(body{font-family:sans-serif;margin:2em;color:#222;max-width:80em}
table{border-collapse:collapse;width:100%}th,td{border:1px solid #ccc;padding:.3em .5em;text-align:left;vertical-align:top}
th{background:#f0f0f0}tr.unexpected{background:#fde8e8}.verdict{font-weight:bold}.proved{color:#1a7f37}
.numeric{color:#9a6700}.refuted,.conditional{color:#8250df}.error{color:#cf222e}.statement{font-family:serif;font-size:1.1em}
.statement var{font-style:italic}.statement .op{padding:0 .15em}.statement .kw{font-weight:bold;font-style:normal}
.evidence{font-family:monospace;white-space:pre-wrap}section{margin-top:2em;border-top:1px solid #ccc}
.plot .frame{fill:none;stroke:#888}.plot .residual{fill:none;stroke:#0550ae;stroke-width:1.5}
.plot circle.fails{fill:#0550ae}.plot circle.holds{fill:#1a9850}.plot circle.centre{fill:none;stroke:#000;stroke-width:1.5}
.plot text{font:11px sans-serif;fill:#222}figure{margin:1em 0}figcaption{font-size:.9em;color:#555}
)";

std::string anchor_of(std::size_t k) { return "identity-" + std::to_string(k); }

bool plotted(const result& r) {
  return r.counter && (r.got == verdict::refuted || r.got == verdict::conditional);
}

void write_details(std::ostream& out, const report& rep, const result& r, std::size_t k) {
  out << "<section id=\"" << anchor_of(k) << "\">\n<h2>" << xml_escape(qualified_name(r)) << " <span class=\"verdict "
      << to_string(r.got) << "\">" << to_string(r.got) << "</span></h2>\n";
  out << "<p class=\"statement\">" << typeset_statement(r.statement) << "</p>\n";
  out << "<p class=\"evidence\">" << xml_escape(evidence_detail(r));
  if (!r.counter->first_found.empty()) out << "\nfirst found: " << xml_escape(format_inputs(r.counter->first_found));
  out << "\ncounterexample: " << xml_escape(format_inputs(r.counter->inputs)) << "</p>\n";
  if (!rep.residuals) {
    out << "<p>No plot: the identity was not at hand to evaluate.</p>\n</section>\n";
    return;
  }
  // Without a first-found point (a counterexample from exact random points), the segment starts at 0.
  input_point from = r.counter->first_found;
  if (from.empty()) {
    from = r.counter->inputs;
    for (auto& v : from) std::fill(v.components.begin(), v.components.end(), std::complex<double>());
  }
  std::vector<input_point> const along = segment(from, r.counter->inputs, segment_points);
  if (!along.empty()) {
    out << "<figure>\n" << segment_svg(rep.residuals(r, along))
        << "<figcaption>|lhs - rhs| at " << segment_points << " points from "
        << (r.counter->first_found.empty() ? "0" : "the input first found") << " to the shrunk counterexample."
        << "</figcaption>\n</figure>\n";
  }
  if (r.got == verdict::conditional) {
    std::vector<slice_axis> const axes = slice_axes(r);
    if (axes.size() == 2) {
      out << "<figure>\n" << slice_svg(axes[0], axes[1], rep.residuals(r, slice_points(r.counter->inputs, axes[0], axes[1])))
          << "<figcaption>Where it holds: " << slice_cells << " by " << slice_cells << " values of "
          << xml_escape(axes[0].label) << " and " << xml_escape(axes[1].label)
          << " around the counterexample, the other inputs as there.</figcaption>\n</figure>\n";
    } else {
      out << "<p>No slice: the identity has one input component.</p>\n";
    }
  }
  out << "</section>\n";
}

}  // namespace

std::vector<residual_sample> residuals_at(const identity& id, const std::vector<input_point>& points) {
  std::vector<residual_sample> out(points.size());
  try {
    std::vector<point_check> const checks = check_points(id, points);
    for (std::size_t k = 0; k < checks.size() && k < out.size(); ++k)
      if (checks[k].outcome != check::undefined)
        out[k] = {true, checks[k].outcome == check::holds, checks[k].difference};
  } catch (const std::exception&) {
    // An error that does not depend on the point (it would have been the verdict): nothing to plot.
  }
  return out;
}

std::string typeset_statement(std::string_view s) {
  std::string out;
  std::size_t at = 0;
  auto span = [&](const char* cls, std::string_view text) {
    out += std::string("<span class=\"") + cls + "\">" + xml_escape(text) + "</span>";
  };
  while (at < s.size()) {
    unsigned char const c = static_cast<unsigned char>(s[at]);
    std::size_t end = at + 1;
    if (s.substr(at, 2) == "\xC2\xB0") {  // the conjugate's degree sign is an operator, not part of a name
      span("op", s.substr(at, 2));
      end = at + 2;
    } else if (std::isdigit(c) || (c == '.' && at + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[at + 1])))) {
      while (end < s.size() && (std::isdigit(static_cast<unsigned char>(s[end])) || s[end] == '.')) ++end;
      if (end + 1 < s.size() && (s[end] == 'e' || s[end] == 'E') &&
          (std::isdigit(static_cast<unsigned char>(s[end + 1])) || s[end + 1] == '-' || s[end + 1] == '+')) {
        end += 2;
        while (end < s.size() && std::isdigit(static_cast<unsigned char>(s[end]))) ++end;
      }
      if (end < s.size() && s[end] == 'i') ++end;  // an imaginary literal, 3i
      span("num", s.substr(at, end - at));
    } else if (is_name_byte(c)) {
      while (end < s.size() && is_name_byte(static_cast<unsigned char>(s[end])) && s.substr(end, 2) != "\xC2\xB0") ++end;
      std::string_view const word = s.substr(at, end - at);
      if (word == "given" || word == "and") span("kw", word);
      else out += "<var>" + xml_escape(word) + "</var>";
    } else if (s.substr(at, 2) == "==") {
      span("op eq", "=");
      end = at + 2;
    } else if (std::string_view("+-*/^<>=!&|~'.:\\").find(static_cast<char>(c)) != std::string_view::npos) {
      while (end < s.size() && std::string_view("+-*/^<>=!&|~'.:\\").find(s[end]) != std::string_view::npos &&
             s.substr(end, 2) != "==")
        ++end;
      span("op", s.substr(at, end - at));
    } else {
      out += xml_escape(s.substr(at, 1));
    }
    at = end;
  }
  return out;
}

void write_html(std::ostream& out, const report& rep) {
  summary const s = summarize(rep.results);
  out << "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n"
      << "<title>mathc-verify report</title>\n<style>\n" << style << "</style>\n</head>\n<body>\n"
      << "<h1>mathc-verify report</h1>\n";
  out << "<p class=\"summary\">" << s.total << " identities: " << s.ok << " ok, " << s.unexpected << " unexpected, "
      << s.errors << " errors";
  if (s.unproved) out << " (" << s.unproved << " unproved)";
  out << "; seed " << rep.seed << "; " << started_utc(rep, "%Y-%m-%d %H:%M:%S UTC") << "</p>\n";
  for (const auto& f : rep.file_errors)
    out << "<p class=\"error evidence\">suite file not run: " << xml_escape(lang::render(f.diagnostic)) << "</p>\n";
  out << "<table class=\"verdicts\">\n<thead><tr><th>identity</th><th>expected</th><th>verdict</th><th>result</th>"
      << "<th>statement</th>"
      << "<th>evidence</th><th>seconds</th></tr></thead>\n<tbody>\n";
  for (std::size_t k = 0; k < rep.results.size(); ++k) {
    const result& r = rep.results[k];
    std::string const name = xml_escape(qualified_name(r));
    out << "<tr class=\"" << (r.ok() ? "ok" : "unexpected") << "\"><td>"
        << (plotted(r) ? "<a href=\"#" + anchor_of(k) + "\">" + name + "</a>" : name) << "</td><td>"
        << to_string(r.expected) << "</td><td class=\"verdict " << to_string(r.got) << "\">" << to_string(r.got)
        << "</td><td>" << (r.ok() ? "ok" : "unexpected") << "</td><td class=\"statement\">" << typeset_statement(r.statement)
        << "</td><td class=\"evidence\">" << xml_escape(evidence_detail(r)) << "</td><td>"
        << decimal(std::isfinite(r.seconds) ? r.seconds : 0, "%.3f") << "</td></tr>\n";
  }
  out << "</tbody>\n</table>\n";
  for (std::size_t k = 0; k < rep.results.size(); ++k)
    if (plotted(rep.results[k])) write_details(out, rep, rep.results[k], k);
  out << "</body>\n</html>\n";
}

}  // namespace mathc::cli
