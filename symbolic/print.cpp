// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/print.cpp: a printer of GiNaC expressions that orders sums and products itself, and the expansions
// of `mathc-verify expand` built on it. Numbers, constants and anything unusual go through GiNaC's own printers.
#include "symbolic/print.hpp"

#include "core/lang/error.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

namespace mathc::sym {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

std::vector<std::string> symbol_names(const variable& v) {
  const std::string& n = v.name;
  switch (v.kind) {
    case lang::input_kind::real: return {n};
    case lang::input_kind::complex: return {n + "r", n + "i"};
    case lang::input_kind::quat: return {n + "0", n + "1", n + "2", n + "3"};
    case lang::input_kind::cquat:
      return {n + "r0", n + "r1", n + "r2", n + "r3", n + "i0", n + "i1", n + "i2", n + "i3"};
  }
  return {};
}

namespace {

/// `U_{0}`, `A_{r0}`, `\mathit{Bn}_{0}`: the variable's name, and the rest of the symbol's name as a subscript.
std::string tex_symbol(const std::string& base_name, const std::string& suffix) {
  std::string const base = base_name.size() == 1 ? base_name : "\\mathit{" + base_name + "}";
  return suffix.empty() ? base : base + "_{" + suffix + "}";
}

/// A symbol of no declared variable: its trailing digits as a subscript (`t0` is `t_{0}`).
std::string tex_symbol(const std::string& name) {
  std::size_t split = name.size();
  while (split > 1 && std::isdigit(static_cast<unsigned char>(name[split - 1]))) --split;
  return tex_symbol(name.substr(0, split), name.substr(split));
}

/// `U(3)`, `real(z)`, `imag(A(0))`: the component of `v` that the symbol with this suffix (`3`, `i`, `i0`) names.
std::string math_c_symbol(const variable& v, const std::string& suffix) {
  switch (v.kind) {
    case lang::input_kind::real: return v.name;
    case lang::input_kind::complex: return (suffix == "r" ? "real(" : "imag(") + v.name + ")";
    case lang::input_kind::quat: return v.name + "(" + suffix + ")";
    case lang::input_kind::cquat:
      return (suffix[0] == 'r' ? "real(" : "imag(") + v.name + "(" + suffix.substr(1) + "))";
  }
  return v.name + suffix;
}

template <class Printer>
std::string ginac_print(const ex& x) {
  std::ostringstream out;
  x.print(Printer(out));
  return out.str();
}

bool is_negative_number(const ex& x) { return is_a<numeric>(x) && ex_to<numeric>(x).is_negative(); }

class printer {
 public:
  printer(print_style style, const std::vector<variable>& variables) : style_(style) {
    for (const auto& v : variables)
      for (const auto& n : symbol_names(v)) {
        if (rank_.count(n)) continue;
        rank_.emplace(n, rank_.size());
        tex_.emplace(n, tex_symbol(v.name, n.substr(v.name.size())));
        math_c_.emplace(n, math_c_symbol(v, n.substr(v.name.size())));
      }
  }

  /// Gives the symbols of `x` that no variable declares a place after the declared ones, by name.
  void add_symbols(const ex& x) {
    std::set<std::string> fresh;
    for (auto it = x.preorder_begin(); it != x.preorder_end(); ++it)
      if (is_a<GiNaC::symbol>(*it)) {
        std::string const n = ex_to<GiNaC::symbol>(*it).get_name();
        if (!rank_.count(n)) fresh.insert(n);
      }
    for (const auto& n : fresh) {
      rank_.emplace(n, rank_.size());
      tex_.emplace(n, tex_symbol(n));
    }
  }

  print_style style() const { return style_; }

  /// The whole expression.
  std::string str(const ex& x) const {
    if (is_a<GiNaC::add>(x)) return sum(terms_of(x));
    auto const [negative, body] = signed_term(x);
    return negative ? "-" + body : body;
  }

  /// `x` grouped by the monomials of the symbols `names`: `(V0+V1)*U0-V2*U1+V3`.
  std::string collected(const ex& x, const std::set<std::string>& names) const {
    struct group {
      std::vector<int> degrees;
      ex coefficient = 0;
      std::vector<ex> monomial;
    };
    std::map<std::vector<int>, group> groups;
    for (const ex& t : terms_of(x)) {
      std::vector<int> degrees(rank_.size(), 0);
      std::vector<ex> monomial;
      ex rest = 1;
      for (const ex& f : factors_of(t)) {
        auto const s = power_of_symbol(f);
        if (s && s->second > 0 && names.count(s->first)) {
          degrees[rank_.at(s->first)] += s->second;
          monomial.push_back(f);
        } else {
          rest *= f;
        }
      }
      group& g = groups[degrees];
      g.degrees = degrees;
      g.coefficient += rest;
      if (g.monomial.empty()) g.monomial = monomial;
    }
    std::vector<const group*> order;
    for (const auto& [key, g] : groups)
      if (!g.coefficient.is_zero()) order.push_back(&g);
    std::sort(order.begin(), order.end(), [](const group* a, const group* b) {
      return degree_before(a->degrees, b->degrees);
    });
    std::string out;
    for (const group* g : order) {
      std::string piece;
      bool negative = false;
      if (g->monomial.empty()) {
        piece = str(g->coefficient);
        negative = piece[0] == '-';
        if (negative) piece.erase(0, 1);
      } else {
        std::string const m = product(1, g->monomial);
        if (is_a<GiNaC::add>(g->coefficient)) {
          piece = parenthesize(str(g->coefficient)) + times() + m;
        } else {
          auto [neg, body] = signed_term(g->coefficient);
          negative = neg;
          piece = body == "1" ? m : body + times() + m;
        }
      }
      if (negative) out += "-";
      else if (!out.empty()) out += "+";
      out += piece;
    }
    return out.empty() ? "0" : out;
  }

  std::string parenthesize(const std::string& s) const {
    return style_ == print_style::latex ? "\\left(" + s + "\\right)" : "(" + s + ")";
  }

  /// `num/den`, `\frac{num}{den}`: `den` is a name or a parenthesized expression already.
  std::string fraction(const std::string& num, const std::string& den) const {
    if (style_ == print_style::latex) return "\\frac{" + num + "}{" + den + "}";
    return num + "/" + den;
  }

  /// `x` as the numerator or denominator of a fraction written with `/`.
  std::string operand(const ex& x) const {
    std::string const s = str(x);
    if (style_ == print_style::latex) return s;
    bool const compound = is_a<GiNaC::add>(x) || is_a<GiNaC::mul>(x) || is_negative_number(x) ||
                          (is_a<numeric>(x) && !ex_to<numeric>(x).is_integer());
    return compound ? "(" + s + ")" : s;
  }

 private:
  static std::vector<ex> terms_of(const ex& x) {
    std::vector<ex> out;
    if (is_a<GiNaC::add>(x)) {
      for (std::size_t k = 0; k < x.nops(); ++k) out.push_back(x.op(k));
    } else {
      out.push_back(x);
    }
    return out;
  }

  static std::vector<ex> factors_of(const ex& x) {
    std::vector<ex> out;
    if (is_a<GiNaC::mul>(x)) {
      for (std::size_t k = 0; k < x.nops(); ++k) out.push_back(x.op(k));
    } else {
      out.push_back(x);
    }
    return out;
  }

  /// (name, n) for a symbol (n = 1) or a symbol to an integer power n.
  static std::optional<std::pair<std::string, int>> power_of_symbol(const ex& f) {
    if (is_a<GiNaC::symbol>(f)) return std::make_pair(ex_to<GiNaC::symbol>(f).get_name(), 1);
    if (is_a<GiNaC::power>(f) && is_a<GiNaC::symbol>(f.op(0)) && is_a<numeric>(f.op(1)) &&
        ex_to<numeric>(f.op(1)).is_integer())
      return std::make_pair(ex_to<GiNaC::symbol>(f.op(0)).get_name(), ex_to<numeric>(f.op(1)).to_int());
    return std::nullopt;
  }

  /// Graded lexicographic order, highest first: total degree, then the degree of the first symbol, ...
  static bool degree_before(const std::vector<int>& a, const std::vector<int>& b) {
    int ta = 0, tb = 0;
    for (int d : a) ta += d;
    for (int d : b) tb += d;
    if (ta != tb) return ta > tb;
    return a > b;
  }

  std::vector<int> degrees_of(const ex& term) const {
    std::vector<int> out(rank_.size(), 0);
    for (const ex& f : factors_of(term))
      if (auto const s = power_of_symbol(f)) {
        auto const it = rank_.find(s->first);
        if (it != rank_.end()) out[it->second] += s->second;
      }
    return out;
  }

  std::string sum(const std::vector<ex>& terms) const {
    struct entry {
      std::vector<int> degrees;
      bool negative;
      std::string body;
    };
    std::vector<entry> entries;
    for (const ex& t : terms) {
      auto [negative, body] = signed_term(t);
      entries.push_back({degrees_of(t), negative, std::move(body)});
    }
    std::sort(entries.begin(), entries.end(), [](const entry& a, const entry& b) {
      if (a.degrees != b.degrees) return degree_before(a.degrees, b.degrees);
      if (a.body != b.body) return a.body < b.body;
      return a.negative < b.negative;
    });
    std::string out;
    for (const auto& e : entries) out += (e.negative ? "-" : out.empty() ? "" : "+") + e.body;
    return out;
  }

  /// A term as its sign and the rest: `-3*U0*V1` is (true, "3*U0*V1").
  std::pair<bool, std::string> signed_term(const ex& t) const {
    if (is_a<numeric>(t)) {
      numeric const n = ex_to<numeric>(t);
      if (n.is_real() && n.is_negative()) return {true, number(-n)};
      return {false, number(n)};
    }
    if (is_a<GiNaC::mul>(t) || (is_a<GiNaC::power>(t) && is_negative_number(t.op(1)))) {
      numeric c = 1;
      std::vector<ex> rest;
      for (const ex& f : factors_of(t)) {
        if (is_a<numeric>(f)) c *= ex_to<numeric>(f);
        else rest.push_back(f);
      }
      bool const negative = c.is_real() && c.is_negative();
      return {negative, product(negative ? -c : c, rest)};
    }
    return {false, atom(t)};
  }

  std::string times() const { return style_ == print_style::latex ? " " : "*"; }

  /// Sorts factors: symbols and their powers in symbol order, then everything else by its text.
  std::vector<std::string> ordered(const std::vector<ex>& factors) const {
    std::vector<std::pair<std::size_t, std::string>> keyed;
    for (const ex& f : factors) {
      std::size_t rank = rank_.size();
      if (auto const s = power_of_symbol(f)) {
        auto const it = rank_.find(s->first);
        if (it != rank_.end()) rank = it->second;
      }
      keyed.emplace_back(rank, factor(f));
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::string> out;
    for (auto& k : keyed) out.push_back(std::move(k.second));
    return out;
  }

  /// c times the factors, a factor with a negative exponent going to the denominator.
  std::string product(const numeric& c, const std::vector<ex>& factors) const {
    std::vector<ex> up, down;
    for (const ex& f : factors) {
      if (is_a<GiNaC::power>(f) && is_negative_number(f.op(1))) down.push_back(GiNaC::pow(f.op(0), -f.op(1)));
      else up.push_back(f);
    }
    bool const rational = c.is_rational();
    std::vector<std::string> num = ordered(up), den = ordered(down);
    if (rational) {
      if (c.denom() != 1) den.insert(den.begin(), number(c.denom()));
      if (c.numer() != 1 || num.empty()) num.insert(num.begin(), number(c.numer()));
    } else if (c != 1 || num.empty()) {
      num.insert(num.begin(), number(c));
    }
    auto join = [&](const std::vector<std::string>& parts) {
      std::string out;
      for (const auto& p : parts) out += (out.empty() ? "" : times()) + p;
      return out;
    };
    if (den.empty()) return join(num);
    if (style_ == print_style::latex) return fraction(join(num), join(den));
    return join(num) + "/" + (den.size() > 1 ? "(" + join(den) + ")" : den[0]);
  }

  /// A factor of a product: a sum in parentheses.
  std::string factor(const ex& f) const {
    if (is_a<GiNaC::add>(f)) return parenthesize(str(f));
    return atom(f);
  }

  std::string number(const numeric& n) const {
    switch (style_) {
      case print_style::text:
      case print_style::math_c: return ginac_print<GiNaC::print_dflt>(n);
      case print_style::latex: return ginac_print<GiNaC::print_latex>(n);
      case print_style::c: {
        std::string s = ginac_print<GiNaC::print_csrc_double>(n);
        return s;
      }
    }
    return "";
  }

  /// The base of a power, in parentheses unless it is a symbol, a function or a positive integer.
  std::string base(const ex& b) const {
    bool const simple = is_a<GiNaC::symbol>(b) || is_a<GiNaC::function>(b) || is_a<GiNaC::constant>(b) ||
                        (is_a<numeric>(b) && ex_to<numeric>(b).is_pos_integer());
    return simple ? atom(b) : parenthesize(str(b));
  }

  std::string power(const ex& p) const {
    const ex& b = p.op(0);
    const ex& e = p.op(1);
    if (is_negative_number(e)) return product(1, {p});
    if (is_a<numeric>(e) && ex_to<numeric>(e) == numeric(1, 2)) {
      if (style_ == print_style::latex) return "\\sqrt{" + str(b) + "}";
      return "sqrt(" + str(b) + ")";
    }
    bool const integer = is_a<numeric>(e) && ex_to<numeric>(e).is_integer();
    switch (style_) {
      case print_style::text:
      case print_style::math_c:
        return base(b) + "^" + (integer ? str(e) : "(" + str(e) + ")");
      case print_style::latex:
        return base(b) + "^{" + str(e) + "}";
      case print_style::c:
        if (integer && ex_to<numeric>(e).to_int() <= 3 && (is_a<GiNaC::symbol>(b) || is_a<GiNaC::function>(b))) {
          std::string out = atom(b);
          for (int k = 1; k < ex_to<numeric>(e).to_int(); ++k) out += "*" + atom(b);
          return out;
        }
        return "pow(" + str(b) + ", " + str(e) + ")";
    }
    return "";
  }

  std::string function(const ex& f) const {
    std::string const name = ex_to<GiNaC::function>(f).get_name();
    std::string args;
    for (std::size_t k = 0; k < f.nops(); ++k) args += (k ? ", " : "") + str(f.op(k));
    switch (style_) {
      case print_style::text:
      case print_style::math_c: return name + "(" + args + ")";
      case print_style::latex: {
        if (name == "abs") return "\\left|" + args + "\\right|";
        static const std::set<std::string> known{"sin", "cos", "tan", "exp", "log", "sinh", "cosh", "tanh"};
        std::string const head = known.count(name) ? "\\" + name : "\\operatorname{" + name + "}";
        return head + "\\left(" + args + "\\right)";
      }
      case print_style::c: return (name == "abs" ? std::string("fabs") : name) + "(" + args + ")";
    }
    return "";
  }

  std::string atom(const ex& x) const {
    if (is_a<GiNaC::symbol>(x)) {
      std::string const n = ex_to<GiNaC::symbol>(x).get_name();
      if (style_ == print_style::latex) {
        auto const it = tex_.find(n);
        return it != tex_.end() ? it->second : tex_symbol(n);
      }
      auto const it = math_c_.find(n);
      return style_ == print_style::math_c && it != math_c_.end() ? it->second : n;
    }
    if (is_a<numeric>(x)) return number(ex_to<numeric>(x));
    if (is_a<GiNaC::add>(x) || is_a<GiNaC::mul>(x)) return str(x);
    if (is_a<GiNaC::power>(x)) return power(x);
    if (is_a<GiNaC::function>(x)) return function(x);
    if (is_a<GiNaC::constant>(x) && style_ == print_style::c && x.is_equal(GiNaC::Pi)) return "M_PI";
    switch (style_) {
      case print_style::text:
      case print_style::math_c: return ginac_print<GiNaC::print_dflt>(x);
      case print_style::latex: return ginac_print<GiNaC::print_latex>(x);
      case print_style::c: return ginac_print<GiNaC::print_csrc_double>(x);
    }
    return "";
  }

  print_style style_;
  std::map<std::string, std::size_t> rank_;
  std::map<std::string, std::string> tex_;
  std::map<std::string, std::string> math_c_;
};

/// Every part of the expansion, in print order: each element's re, then (complex) its im.
std::vector<ex> parts_of(const expansion& e) {
  std::vector<ex> out;
  for (std::size_t k = 0; k < e.re.size(); ++k) {
    out.push_back(e.re[k]);
    if (e.complex) out.push_back(e.im[k]);
  }
  return out;
}

printer make_printer(const expansion& e, print_style style) {
  printer p(style, e.options.variables);
  for (const ex& x : parts_of(e)) p.add_symbols(x);
  p.add_symbols(e.denominator);
  return p;
}

std::set<std::string> collect_names(const expansion& e) {
  std::set<std::string> out;
  if (!e.options.collect) return out;
  for (const auto& v : e.options.variables)
    if (v.name == *e.options.collect)
      for (const auto& n : symbol_names(v)) out.insert(n);
  return out;
}

/// The name of the common denominator: `d`, unless a symbol is called that.
std::string denominator_name(const expansion& e) {
  std::set<std::string> taken;
  for (const auto& v : e.options.variables)
    for (const auto& n : symbol_names(v)) taken.insert(n);
  std::string name = "d";
  while (taken.count(name)) name += "_";
  return name;
}

/// The numerator of a component as the options ask: collected, or as it is.
std::string numerator_text(const printer& p, const expansion& e, const ex& x) {
  if (e.options.collect) return p.collected(x, collect_names(e));
  return p.str(x);
}

/// The number of nodes of `x`, the size by which common subexpressions are taken smallest first.
std::size_t tree_size(const ex& x) {
  std::size_t n = 0;
  for (auto it = x.preorder_begin(); it != x.preorder_end(); ++it) ++n;
  return n;
}

/// `x / e.denominator` in lowest terms, as SymPy's cancel() gives it: the quotient and the denominator left, when
/// the two share a factor (`d*V0/d` is `V0`); nullopt when they share none, or are too large to divide out.
std::optional<std::pair<ex, ex>> cancelled(const expansion& e, const ex& x) {
  constexpr std::size_t most_nodes = 20000;  // gcd() of larger ones can take long; they stay over d
  if (tree_size(x) + tree_size(e.denominator) > most_nodes) return std::nullopt;
  try {
    ex const g = GiNaC::gcd(x, e.denominator);
    if (is_a<numeric>(g)) return std::nullopt;
    ex num, den;
    if (!GiNaC::divide(x, g, num) || !GiNaC::divide(e.denominator, g, den)) return std::nullopt;
    return std::make_pair(num.expand(), den.expand());
  } catch (const std::exception&) {
    return std::nullopt;  // not polynomials: as it is
  }
}

/// Whether some component is written over the common denominator, once each is in lowest terms: else there is
/// no `d = ...` to write.
bool writes_denominator(const expansion& e) {
  if (e.denominator.is_equal(1)) return false;
  for (const ex& x : parts_of(e))
    if (!x.is_zero() && !cancelled(e, x)) return true;
  return false;
}

/// One component whole: the numerator over `den` (a name, or the denominator's text) when there is one; with
/// `lowest`, in lowest terms: a component that shares a factor with the denominator is written over what is left
/// of it, as its own text.
std::string component_text(const printer& p, const expansion& e, const ex& x, const std::string& den,
                           bool lowest_terms = true) {
  if (e.denominator.is_equal(1) || x.is_zero()) return numerator_text(p, e, x);
  if (auto const lowest = lowest_terms ? cancelled(e, x) : std::nullopt) {
    expansion own = e;
    own.denominator = lowest->second;
    std::string const rest = lowest->second.is_equal(1) ? "" : p.operand(lowest->second);
    return component_text(p, own, lowest->first, rest);
  }
  std::string const num = numerator_text(p, e, x);
  bool const sum = is_a<GiNaC::add>(x) || (e.options.collect && num.find_first_of("+-", 1) != std::string::npos);
  if (p.style() == print_style::latex) {
    if (num[0] == '-' && !sum) return "-" + p.fraction(num.substr(1), den);
    return p.fraction(num, den);
  }
  return (sum ? "(" + num + ")" : num) + "/" + den;
}

/// `[0]`, `[1,2]`: the component's place, 0-based; a vector by one index, a matrix by row and column.
std::string place(const expansion& e, std::size_t k) {
  if (e.rows == 1 || e.cols == 1) return "[" + std::to_string(k) + "]";
  return "[" + std::to_string(k % e.rows) + "," + std::to_string(k / e.rows) + "]";
}

bool polynomial(const ex& x) {
  GiNaC::exset seen;  // each symbol once: is_polynomial tries every one at every term
  for (auto it = x.preorder_begin(); it != x.preorder_end(); ++it)
    if (is_a<GiNaC::symbol>(*it)) seen.insert(*it);
  GiNaC::lst symbols;
  for (const ex& s : seen) symbols.append(s);
  return x.is_polynomial(symbols);
}


}  // namespace

std::string print(const ex& x, print_style style, const std::vector<variable>& variables) {
  printer p(style, variables);
  p.add_symbols(x);
  return p.str(x);
}

ex with_leading_plus(const ex& x, const std::vector<variable>& variables) {
  printer p(print_style::text, variables);
  p.add_symbols(x);
  return p.str(x).starts_with('-') ? -x : x;
}

expansion expansion_of(const sym::symbolic_backend::value& v, const expand_options& options) {
  if (options.collect) {
    bool const known = std::any_of(options.variables.begin(), options.variables.end(),
                                   [&](const variable& x) { return x.name == *options.collect; });
    if (!known) throw error("--collect " + *options.collect + ": no input named " + *options.collect);
  }
  expansion out;
  out.rows = v.rows;
  out.cols = v.cols;
  out.complex = v.complex;
  out.options = options;

  std::vector<ex> nums, dens;
  auto split = [&](const ex& part) {
    ex const x = part.expand();
    if (polynomial(x)) {
      nums.push_back(x);
      dens.push_back(1);
      return;
    }
    ex const nd = GiNaC::normal(x).numer_denom();
    nums.push_back(nd.op(0).expand());
    dens.push_back(nd.op(1).expand());
  };
  for (const auto& e : v.elements) {
    split(e.re);
    if (v.complex) split(e.im);
  }

  bool const numeric_denominators =
      std::all_of(dens.begin(), dens.end(), [](const ex& d) { return is_a<numeric>(d); });
  if (numeric_denominators) {
    for (std::size_t k = 0; k < nums.size(); ++k) nums[k] = (nums[k] / dens[k]).expand();
  } else {
    try {
      ex common = 1;
      for (const ex& d : dens) common = GiNaC::lcm(common, d).expand();
      // The numeric content and the sign go to the numerators: the denominator is primitive, and its leading
      // coefficient (in the symbols' order) is positive.
      numeric content = common.integer_content();
      std::map<std::string, ex> symbols;  // by name, so the leading coefficient is the same in every run
      for (auto it = common.preorder_begin(); it != common.preorder_end(); ++it)
        if (is_a<GiNaC::symbol>(*it)) symbols.emplace(ex_to<GiNaC::symbol>(*it).get_name(), *it);
      ex lead = common;
      for (const auto& [name, s] : symbols) lead = lead.lcoeff(s);
      if (is_negative_number(lead)) content = -content;
      common = (common / content).expand();
      std::vector<ex> scaled;
      for (std::size_t k = 0; k < nums.size(); ++k) {
        ex q;
        if (!GiNaC::divide(common, dens[k], q)) throw error("no common denominator");
        scaled.push_back((nums[k] * q).expand());
      }
      // Integer coefficients in the numerators: `Ai0/d` with d = 2*(...), not `Ai0/2/d`.
      numeric scale = 1;
      for (const ex& n : scaled)
        if (!n.is_zero()) scale = GiNaC::lcm(scale, n.integer_content().denom());
      for (auto& n : scaled) n = (n * scale).expand();
      nums = scaled;
      out.denominator = (common * scale).expand();
    } catch (const std::exception&) {
      // Not polynomials (a square root of a symbol, say): each component keeps its own denominator.
      for (std::size_t k = 0; k < nums.size(); ++k) nums[k] = nums[k] / dens[k];
      out.denominator = 1;
    }
  }

  if (options.factor && !options.collect) {
    for (auto& n : nums) {
      try {
        n = GiNaC::factor(n);
      } catch (const std::exception&) {
        // factor() takes polynomials only; anything else is shown expanded.
      }
    }
    try {
      out.denominator = GiNaC::factor(out.denominator);
    } catch (const std::exception&) {
    }
  }

  for (std::size_t k = 0, j = 0; k < v.elements.size(); ++k) {
    out.re.push_back(nums[j++]);
    if (v.complex) out.im.push_back(nums[j++]);
  }
  return out;
}

std::string print_fraction(const ex& x, const std::vector<variable>& variables) {
  sym::symbolic_backend::value v;
  v.elements.push_back({x, 0});
  expand_options options;
  options.variables = variables;
  expansion const e = expansion_of(v, options);
  printer const p = make_printer(e, print_style::text);
  std::string const num = p.str(e.re[0]);
  if (e.denominator.is_equal(1) || e.re[0].is_zero()) return num;
  bool const sum = is_a<GiNaC::add>(e.re[0]);
  std::string const den = p.str(e.denominator);
  return (sum ? "(" + num + ")" : num) + "/" + (is_a<GiNaC::add>(e.denominator) || is_a<GiNaC::mul>(e.denominator) ? "(" + den + ")" : den);
}

std::string to_text(const expansion& e) {
  printer const p = make_printer(e, print_style::text);
  std::string out;
  std::string const d = denominator_name(e);
  if (writes_denominator(e)) out += d + " = " + p.str(e.denominator) + "\n";
  for (int part = 0; part < (e.complex ? 2 : 1); ++part)
    for (std::size_t k = 0; k < e.re.size(); ++k) {
      std::string const label = std::string(e.complex ? (part ? "im" : "re") : "") + place(e, k);
      out += label + " = " + component_text(p, e, part ? e.im[k] : e.re[k], d) + "\n";
    }
  return out;
}

std::string to_latex(const expansion& e) {
  printer const p = make_printer(e, print_style::latex);
  std::vector<std::string> rows;
  std::string const d = denominator_name(e);
  if (writes_denominator(e)) rows.push_back(d + " &= " + p.str(e.denominator));
  for (int part = 0; part < (e.complex ? 2 : 1); ++part)
    for (std::size_t k = 0; k < e.re.size(); ++k) {
      // The braces keep `[` after a `\\` from being read as the `\\[length]` argument.
      std::string const label =
          std::string("{") + (e.complex ? (part ? "\\operatorname{im}" : "\\operatorname{re}") : "") + place(e, k) + "}";
      rows.push_back(label + " &= " + component_text(p, e, part ? e.im[k] : e.re[k], d));
    }
  std::string out = "\\begin{align}\n";
  for (std::size_t k = 0; k < rows.size(); ++k) out += "  " + rows[k] + (k + 1 < rows.size() ? " \\\\\n" : "\n");
  return out + "\\end{align}\n";
}

std::string to_latex_matrix(const expansion& e, const std::string& name) {
  printer const p = make_printer(e, print_style::latex);
  auto const element = [&](std::size_t k) {
    std::string const re = p.str(e.re[k]);
    if (!e.complex || e.im[k].is_zero()) return re;
    std::string const im = p.str(e.im[k]);
    bool const sum = is_a<GiNaC::add>(e.im[k]);
    std::string const i = (sum ? "\\left(" + im + "\\right)" : im) + " i";
    if (e.re[k].is_zero()) return i;
    return re + (i[0] == '-' ? " " : " + ") + i;
  };
  std::string out = name + " = ";
  if (!e.denominator.is_equal(1)) out += "\\frac{1}{" + p.str(e.denominator) + "} ";
  if (e.re.size() == 1) return out + element(0) + "\n";
  out += "\\begin{pmatrix}\n";
  for (std::size_t r = 0; r < e.rows; ++r) {
    out += "  ";
    for (std::size_t c = 0; c < e.cols; ++c) out += (c ? " & " : "") + element(c * e.rows + r);
    out += r + 1 < e.rows ? " \\\\\n" : "\n";
  }
  return out + "\\end{pmatrix}\n";
}

expansion_texts texts_of(const expansion& e) {
  printer const p = make_printer(e, print_style::text);
  std::string const den = e.denominator.is_equal(1) ? "" : p.operand(e.denominator);
  expansion_texts out;
  for (const ex& x : e.re) out.re.push_back(component_text(p, e, x, den));
  for (const ex& x : e.im) out.im.push_back(component_text(p, e, x, den));
  if (writes_denominator(e)) out.denominator = p.str(e.denominator);
  return out;
}

namespace {

/// to_c()'s statements, writing component k's part (0 real, 1 imaginary) to `target(k, part)`.
template <class Target>
std::string c_statements(const expansion& e, Target target) {
  std::vector<ex> parts = parts_of(e);
  bool const has_denominator = !e.denominator.is_equal(1);
  ex denominator = e.denominator;

  // Common subexpressions: sums, powers of anything but a symbol and function calls that occur more than
  // once, each given a name t0, t1, ... smallest first, so a larger one is written with the smaller ones.
  std::map<ex, int, GiNaC::ex_is_less> count;
  auto tally = [&](const ex& x) {
    for (auto it = x.preorder_begin(); it != x.preorder_end(); ++it) {
      const ex& y = *it;
      bool const candidate = is_a<GiNaC::add>(y) || is_a<GiNaC::function>(y) ||
                             (is_a<GiNaC::power>(y) && !is_a<GiNaC::symbol>(y.op(0)));
      if (candidate) ++count[y];
    }
  };
  for (const ex& x : parts) tally(x);
  if (has_denominator) tally(denominator);
  std::vector<ex> repeated;
  for (const auto& [y, n] : count)
    if (n > 1) repeated.push_back(y);
  std::stable_sort(repeated.begin(), repeated.end(),
                   [](const ex& a, const ex& b) { return tree_size(a) < tree_size(b); });

  std::set<std::string> taken;
  for (const auto& v : e.options.variables)
    for (const auto& n : symbol_names(v)) taken.insert(n);
  std::string prefix = "t";
  while (taken.count(prefix + "0")) prefix += "_";

  expansion named = e;  // the same options, for the printer's symbol order
  std::vector<std::pair<std::string, ex>> temporaries;
  GiNaC::exmap so_far;
  for (const ex& y : repeated) {
    ex const value = y.subs(so_far);
    bool const integer_power = is_a<GiNaC::power>(value) && is_a<GiNaC::symbol>(value.op(0)) &&
                               is_a<numeric>(value.op(1)) && ex_to<numeric>(value.op(1)).is_integer();
    if (is_a<GiNaC::symbol>(value) || integer_power) continue;  // already a name, or a product of one
    std::string const name = prefix + std::to_string(temporaries.size());
    GiNaC::symbol const t(name);
    temporaries.emplace_back(name, value);
    so_far[y] = t;
    for (auto& x : parts) x = x.subs(GiNaC::exmap{{value, t}});
    denominator = denominator.subs(GiNaC::exmap{{value, t}});
  }

  printer p(print_style::c, e.options.variables);
  for (const auto& [name, value] : temporaries) p.add_symbols(value);
  for (const ex& x : parts) p.add_symbols(x);
  p.add_symbols(denominator);

  std::string out;
  for (const auto& [name, value] : temporaries) out += "const double " + name + " = " + p.str(value) + ";\n";
  std::string const d = denominator_name(e);
  if (has_denominator) out += "const double " + d + " = " + p.str(denominator) + ";\n";
  named.denominator = denominator;
  for (std::size_t k = 0, j = 0; k < e.re.size(); ++k)
    for (int part = 0; part < (e.complex ? 2 : 1); ++part)
      // Over d as it was computed: the temporaries hide the factors a component shares with it.
      out += target(k, part) + " = " + component_text(p, named, parts[j++], d, false) + ";\n";
  return out;
}

}  // namespace

std::string to_c(const expansion& e) {
  return c_statements(e, [&](std::size_t k, int part) {
    return std::string(e.complex ? (part ? "r_im" : "r_re") : "r") + "[" + std::to_string(k) + "]";
  });
}

std::string to_c_function(const expansion& e, const std::string& name) {
  // Only the components the result uses are unpacked: a C compiler warns of the others.
  std::set<std::string> used, taken{name};
  for (const ex& x : parts_of(e))
    for (auto it = x.preorder_begin(); it != x.preorder_end(); ++it)
      if (is_a<GiNaC::symbol>(*it)) used.insert(ex_to<GiNaC::symbol>(*it).get_name());
  for (auto it = e.denominator.preorder_begin(); it != e.denominator.preorder_end(); ++it)
    if (is_a<GiNaC::symbol>(*it)) used.insert(ex_to<GiNaC::symbol>(*it).get_name());
  for (const auto& v : e.options.variables) {
    taken.insert(v.name);
    for (const auto& n : symbol_names(v)) taken.insert(n);
  }
  std::string result = "r";
  while (taken.count(result)) result += "_";
  std::vector<std::string> params, unpack;
  for (const auto& v : e.options.variables) {
    std::vector<std::string> const symbols = symbol_names(v);
    switch (v.kind) {
      case lang::input_kind::real: params.push_back("double " + v.name); continue;
      case lang::input_kind::complex: params.push_back("const double " + v.name + "[2]"); break;
      case lang::input_kind::quat: params.push_back("const double " + v.name + "[4]"); break;
      case lang::input_kind::cquat: params.push_back("const double " + v.name + "[4][2]"); break;
    }
    std::string line;
    for (std::size_t k = 0; k < symbols.size(); ++k) {
      if (!used.count(symbols[k])) continue;
      // A cquat's symbols are Ar0..Ar3 then Ai0..Ai3: element k % 4, part k / 4.
      std::string const element = v.kind == lang::input_kind::cquat
                                      ? "[" + std::to_string(k % 4) + "][" + std::to_string(k / 4) + "]"
                                      : "[" + std::to_string(k) + "]";
      line += (line.empty() ? "  const double " : ", ") + symbols[k] + " = " + v.name + element;
    }
    if (!line.empty()) unpack.push_back(line + ";");
  }
  bool const returned = !e.complex && e.re.size() == 1;
  if (!returned)
    params.push_back("double " + result + "[" + std::to_string(e.re.size()) + "]" + (e.complex ? "[2]" : ""));
  std::string out = std::string(returned ? "double " : "void ") + name + "(";
  for (std::size_t k = 0; k < params.size(); ++k) out += (k ? ", " : "") + params[k];
  out += ") {\n";
  for (const auto& line : unpack) out += line + "\n";
  std::string const body = c_statements(e, [&](std::size_t k, int part) {
    if (returned) return "const double " + result;
    return result + "[" + std::to_string(k) + "]" + (e.complex ? "[" + std::to_string(part) + "]" : "");
  });
  std::istringstream lines(body);
  for (std::string line; std::getline(lines, line);) out += "  " + line + "\n";
  if (returned) out += "  return " + result + ";\n";
  return out + "}\n";
}

}  // namespace mathc::sym
