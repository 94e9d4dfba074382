// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/identity/suite.cpp: the suite parser. Directives are read a line at a time; the expressions in them by the
// Math-c parser, so their errors carry the same spans and rendering.
#include "proofs/identity/suite.hpp"

#include "core/lang/builtins.hpp"
#include "core/lang/diagnostic.hpp"
#include "core/lang/parser.hpp"
#include "core/lang/suggest.hpp"

#include <algorithm>
#include <functional>
#include <optional>
#include <type_traits>
#include <cctype>
#include <filesystem>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace mathc::proofs {
namespace {

std::vector<std::filesystem::path>& extra_load_folders() {
  static std::vector<std::filesystem::path> folders;
  return folders;
}

/// Whether `inside` is `folder` or below it; both are canonical paths.
bool is_within(const std::filesystem::path& inside, const std::filesystem::path& folder) {
  auto const [end, _] = std::mismatch(folder.begin(), folder.end(), inside.begin(), inside.end());
  return end == folder.end();
}

/// Why a suite in `suite_folder` may not load `file`, if it may not: it must be a `.m` file that, links
/// resolved, lies in the suite's folder or an --allow-load folder.
std::optional<std::string> load_refusal(const std::filesystem::path& file, const std::filesystem::path& suite_folder) {
  namespace fs = std::filesystem;
  if (file.extension() != ".m") return "a suite loads only Math-c definitions, files named *.m";
  std::error_code ec;
  fs::path const target = fs::weakly_canonical(file, ec);
  if (ec) return std::string(ec.message());
  std::vector<fs::path> allowed{fs::weakly_canonical(suite_folder.empty() ? "." : suite_folder, ec)};
  for (const auto& f : extra_load_folders()) allowed.push_back(f);
  for (const auto& folder : allowed)
    if (!folder.empty() && is_within(target, folder)) return std::nullopt;
  return "outside the suite's folder (--allow-load FOLDER allows another)";
}

bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || (c & 0x80); }

/// A cursor over one line of a suite.
class line_reader {
 public:
  line_reader(const lang::source_file& file, std::size_t begin, std::size_t end)
      : file_(file), pos_(begin), end_(end) {}

  std::size_t pos() const { return pos_; }
  void seek(std::size_t p) { pos_ = p; }

  void skip_space() {
    while (pos_ < end_ && (file_.text[pos_] == ' ' || file_.text[pos_] == '\t' || file_.text[pos_] == '\r')) ++pos_;
  }

  /// True at the end of the line or at a `//` comment.
  bool at_end() {
    skip_space();
    return pos_ >= end_ || file_.text.compare(pos_, 2, "//") == 0 || file_.text[pos_] == '%' ||
           file_.text[pos_] == '#';
  }

  /// A name at the cursor, or "" (the cursor does not move then). Its bytes above 0x7F must be well-formed
  /// UTF-8 and no noncharacter (U+FFFE, U+FFFF): a name reaches every report, and XML allows neither.
  std::string word() {
    skip_space();
    std::size_t const b = pos_;
    while (pos_ < end_ && is_name_char(file_.text[pos_])) ++pos_;
    for (std::size_t k = b; k < pos_;) {
      std::size_t const n = lang::utf8_length(file_.text, k);
      bool const noncharacter = n == 3 && file_.text.compare(k, 2, "\xEF\xBF") == 0 &&
                                (static_cast<unsigned char>(file_.text[k + 2]) & 0xFE) == 0xBE;
      if (n == 0 || noncharacter)
        throw error(n == 0 ? "invalid UTF-8 in a name" : "a noncharacter in a name", {k, std::max<std::size_t>(n, 1)},
                    error_kind::syntax);
      k += n;
    }
    return file_.text.substr(b, pos_ - b);
  }

  /// A name with `.`-separated parts, `cb.associative`, or "" (an identity's name: proofs/classify.mcv groups
  /// identities as `product.property`).
  std::string dotted_word() {
    std::string out = word();
    while (!out.empty() && pos_ + 1 < end_ && file_.text[pos_] == '.' && is_name_char(file_.text[pos_ + 1])) {
      ++pos_;
      out += "." + word();
    }
    return out;
  }

  bool consume(char c) {
    skip_space();
    if (pos_ < end_ && file_.text[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  /// The span of the token at the cursor (at least one byte, for a caret), for messages.
  lang::source_span here() {
    skip_space();
    std::size_t e = pos_;
    while (e < end_ && is_name_char(file_.text[e])) ++e;
    return {pos_, std::max<std::size_t>(e - pos_, 1)};
  }

  /// What is at the cursor, quoted for "expected X, got Y".
  std::string got() {
    if (at_end()) return "end of line";
    lang::source_span const s = here();
    return "'" + file_.text.substr(s.offset, s.length) + "'";
  }

  [[noreturn]] void fail(const std::string& expected) {
    throw error("expected " + expected + ", got " + got(), here(), error_kind::syntax);
  }

  void expect_end() {
    if (!at_end()) fail("end of line");
  }

 private:
  const lang::source_file& file_;
  std::size_t pos_, end_;
};

/// The names a variable's symbols take (docs/suites.md, "Symbols").
std::vector<std::string> symbol_names(const std::string& name, lang::input_kind kind) {
  switch (kind) {
    case lang::input_kind::real: return {name};
    case lang::input_kind::complex: return {name + "r", name + "i"};
    case lang::input_kind::quat: return {name + "0", name + "1", name + "2", name + "3"};
    case lang::input_kind::cquat:
      return {name + "r0", name + "r1", name + "r2", name + "r3", name + "i0", name + "i1", name + "i2", name + "i3"};
  }
  return {};
}

/// The bindings of `scope` that an identity made of `sides` needs: every input and constant (`inputs`, their
/// indices), and each `let` whose name the sides use, directly or through the lets they use; `index` finds a
/// binding by its name (a suite declares each name once). What it costs follows what the identity uses, not the
/// size of the scope: 10,000 lets cost nothing per identity.
bindings used_bindings(const bindings& scope, const std::unordered_map<std::string, std::size_t>& index,
                       const std::vector<std::size_t>& inputs, std::initializer_list<const lang::expr*> sides) {
  std::vector<std::size_t> kept = inputs;
  std::unordered_set<std::size_t> taken(inputs.begin(), inputs.end());
  std::vector<const lang::expr*> pending(sides);
  for (std::size_t k : inputs)
    if (scope[k]->value) pending.push_back(scope[k]->value.get());
  while (!pending.empty()) {
    const lang::expr* e = pending.back();
    pending.pop_back();
    if (!e) continue;
    for_each_name(*e, [&](const std::string& n, lang::source_span, bool) {
      auto const found = index.find(n);
      if (found == index.end() || !taken.insert(found->second).second) return;
      kept.push_back(found->second);
      pending.push_back(scope[found->second]->value.get());
    });
  }
  std::sort(kept.begin(), kept.end());
  bindings out;
  for (std::size_t k : kept) out.push_back(scope[k]);
  return out;
}

class suite_parser {
 public:
  explicit suite_parser(std::shared_ptr<const lang::source_file> file) : file_(std::move(file)) {}

  /// The errors of one file reported, at most.
  static constexpr std::size_t max_errors = 20;

  /// The lines that did not parse, after parse(): the suite it returned has the others.
  std::vector<error>& errors() { return errors_; }

  suite parse() {
    suite out;
    out.file = file_;
    const std::string& text = file_->text;
    // A line that does not parse is reported, and the next one read, so that one run shows every error of a
    // file; the first error is thrown with the others after it (error::also()).
    std::vector<error> errors;
    line_number_ = 0;
    for (std::size_t begin = 0; begin <= text.size();) {
      std::size_t end = text.find('\n', begin);
      if (end == std::string::npos) end = text.size();
      ++line_number_;
      try {
        line(out, begin, end);
      } catch (const error& e) {
        if (e.kind() != error_kind::syntax) throw;
        if (errors.size() < max_errors) errors.push_back(e);
        if (out.name.empty()) break;  // without its suite line every later line would say so again
      }
      begin = end + 1;
    }
    if (out.name.empty() && errors.empty())
      throw error("expected a 'suite NAME' line, got end of input", {text.size(), 0}, error_kind::syntax);
    errors_ = std::move(errors);
    for (auto& id : out.identities) id.functions = functions_;
    out.scope = scope_;
    return out;
  }

 private:
  std::vector<error> errors_;
  void line(suite& out, std::size_t begin, std::size_t end) {
    line_reader in(*file_, begin, end);
    if (in.at_end()) return;
    lang::source_span const at = in.here();
    std::string const directive = in.word();
    if (directive == "suite") {
      if (!out.name.empty())
        throw error("a second 'suite' line (this file is suite '" + out.name + "')", at, error_kind::syntax);
      out.name = in.word();
      if (out.name.empty()) in.fail("the suite's name");
      in.expect_end();
      return;
    }
    if (out.name.empty()) throw error("expected 'suite NAME' first, got '" + directive + "'", at, error_kind::syntax);
    if (directive == "vars") return vars(in);
    if (directive == "let") return let(in);
    if (directive == "mode") return mode(in);
    if (directive == "load") return load(in, at, end);
    if (directive == "holds" || directive == "fails") return identity_line(out, in, directive, at, end);
    throw error("expected 'suite', 'vars', 'let', 'mode', 'load', 'holds' or 'fails', got " +
                    (directive.empty() ? in.got()
                                       : "'" + directive + "'" +
                                             lang::did_you_mean(directive, {"suite", "vars", "let", "mode", "load",
                                                                            "holds", "fails"})),
                directive.empty() ? in.here() : at, error_kind::syntax);
  }

  /// vars: NAME... ':' KIND  |  NAME '=' EXPR
  void vars(line_reader& in) {
    std::vector<std::pair<std::string, lang::source_span>> names;
    for (;;) {
      lang::source_span const s = in.here();
      std::string const n = in.word();
      if (n.empty()) break;
      names.emplace_back(n, s);
    }
    if (names.empty()) in.fail("a variable name");
    if (names.size() == 1 && in.consume('=')) {
      auto b = std::make_shared<binding>();
      b->from = binding::source::fixed;
      b->name = names[0].first;
      b->span = names[0].second;
      b->value = expression(in);
      in.expect_end();
      declare(std::move(b));
      return;
    }
    if (!in.consume(':')) in.fail("':' and a kind, or '=' and a value");
    lang::source_span const kind_at = in.here();
    std::string const kind_word = in.word();
    auto const kind = lang::parse_input_kind(kind_word);
    if (!kind)
      throw error("unknown variable kind " + (kind_word.empty() ? in.got() : "'" + kind_word + "'") +
                      " (expected real, complex, quat or cquat)" +
                      lang::did_you_mean(kind_word, {"real", "complex", "quat", "cquat"}),
                  kind_at, error_kind::syntax);
    in.expect_end();
    for (auto& [n, s] : names) {
      auto b = std::make_shared<binding>();
      b->name = n;
      b->span = s;
      b->kind = *kind;
      declare(std::move(b));
    }
  }

  /// let: NAME '=' EXPR
  void let(line_reader& in) {
    auto b = std::make_shared<binding>();
    b->from = binding::source::derived;
    b->span = in.here();
    b->name = in.word();
    if (b->name.empty()) in.fail("a name");
    if (!in.consume('=')) in.fail("'='");
    b->value = expression(in);
    in.expect_end();
    declare(std::move(b));
  }

  /// mode: 'default' | 'dual'
  void mode(line_reader& in) {
    lang::source_span const at = in.here();
    std::string const m = in.word();
    auto const parsed = parse_mode(m);
    if (!parsed)
      throw error("expected 'default' or 'dual', got " + (m.empty() ? in.got() : "'" + m + "'"), at,
                  error_kind::syntax);
    mode_ = *parsed;
    in.expect_end();
  }

  /// load: PATH   (to the end of the line, relative to the suite's directory)
  void load(line_reader& in, lang::source_span at, std::size_t end) {
    in.skip_space();
    std::size_t const begin = in.pos();
    std::string path = file_->text.substr(begin, end - begin);
    while (!path.empty() && std::isspace(static_cast<unsigned char>(path.back()))) path.pop_back();
    lang::source_span const path_at{begin, std::max<std::size_t>(path.size(), 1)};
    if (path.empty()) in.fail("a file to load");
    std::filesystem::path const folder = std::filesystem::path(file_->name).parent_path();
    std::filesystem::path full(path);
    if (full.is_relative()) full = folder / full;
    if (std::optional<std::string> const why = load_refusal(full, folder))
      throw error("cannot load '" + full.string() + "': " + *why, path_at, error_kind::syntax);
    std::shared_ptr<const lang::definitions> loaded;
    try {
      loaded = lang::load_definitions(full.string(), lang::definitions_kind::functions);
    } catch (const error& e) {
      if (e.kind() != error_kind::file) throw;  // one that does not parse is placed in it
      throw error("cannot read '" + full.string() + "': " + e.what(), path_at, error_kind::syntax);
    }
    functions_ = lang::merge(functions_, loaded);
    (void)at;
  }

  /// identity: ('holds' | 'fails') NAME ':' EXPR '==' EXPR ['given' EXPR '==' EXPR {'and' EXPR '==' EXPR}]
  void identity_line(suite& out, line_reader& in, const std::string& directive, lang::source_span at,
                     std::size_t end) {
    identity id;
    id.suite = out.name;
    id.expected = directive == "holds" ? expectation::holds : expectation::fails;
    lang::source_span const name_at = in.here();
    id.name = in.dotted_word();
    if (id.name.empty()) in.fail("the identity's name");
    if (identity_names_.count(id.name))
      throw error("a second identity named '" + id.name + "'", name_at, error_kind::syntax);
    if (!in.consume(':')) in.fail("':' after the identity's name");
    std::tie(id.lhs, id.rhs) = equation(in, "an identity 'LHS == RHS'");
    lang::source_span const given_at = in.here();
    if (in.word() == "given") {
      std::tie(id.given_lhs, id.given_rhs) = equation(in, "a condition 'P == Q' after 'given'");
      id.given_parts = 1;
      // `P == Q and R == S` is the one condition [P <-> R] == [Q <-> S]: each element of each side must agree.
      while (true) {
        lang::source_span const and_at = in.here();
        if (in.word() != "and") {
          in.seek(and_at.offset);
          break;
        }
        auto [lhs, rhs] = equation(in, "a condition 'R == S' after 'and'");
        id.given_lhs = joined(std::move(id.given_lhs), std::move(lhs));
        id.given_rhs = joined(std::move(id.given_rhs), std::move(rhs));
        ++id.given_parts;
      }
    } else {
      in.seek(given_at.offset);
    }
    if (!in.at_end()) in.fail(id.given_lhs ? "'and' or end of line" : "'given' or end of line");
    id.mode = mode_;
    id.scope = used_bindings(scope_, index_, inputs_, {id.lhs.get(), id.rhs.get(), id.given_lhs.get(), id.given_rhs.get()});
    id.file = file_;
    id.span = {at.offset, end - at.offset};
    id.line = line_number_;
    identity_names_.insert(id.name);
    out.identities.push_back(std::move(id));
  }

  /// `a <-> b`, spanning both.
  static lang::expr_ptr joined(lang::expr_ptr a, lang::expr_ptr b) {
    auto e = std::make_unique<lang::expr>();
    e->span = merge(a->span, b->span);
    e->node = lang::binary{lang::binary_op::concat, std::move(a), std::move(b)};
    return e;
  }

  std::pair<lang::expr_ptr, lang::expr_ptr> equation(line_reader& in, const std::string& what) {
    in.skip_space();
    std::size_t const at = in.pos();
    lang::expr_ptr e = expression(in);
    auto* eq = std::get_if<lang::binary>(&e->node);
    if (!eq || eq->op != lang::binary_op::equal)
      throw error("expected " + what + ", got no '=='", {at, in.pos() - at}, error_kind::syntax);
    return {std::move(eq->lhs), std::move(eq->rhs)};
  }

  lang::expr_ptr expression(line_reader& in) {
    in.skip_space();
    std::size_t offset = in.pos();
    lang::expr_ptr e = lang::parse_expression_at(*file_, offset);
    in.seek(offset);
    return e;
  }

  void declare(std::shared_ptr<binding> b) {
    auto refuse = [&](const std::string& why) { throw error(why, b->span, error_kind::syntax); };
    if (lang::find_constant(b->name) || lang::find_builtin(b->name))
      refuse("'" + b->name + "' is a built-in name and cannot be a variable");
    if (taken_.count(b->name)) refuse("'" + b->name + "' is declared twice, or clashes with a variable's component");
    std::vector<std::string> const symbols =
        b->from == binding::source::input ? symbol_names(b->name, b->kind) : std::vector<std::string>{};
    for (const auto& s : symbols) {
      if (lang::find_constant(s) || lang::find_builtin(s))
        refuse("a " + std::string(lang::to_string(b->kind)) + " named '" + b->name + "' would have a component " + s +
               ", which is a built-in name" + (s == "x0" ? " (the constant [1 0 0 0])" : ""));
      if (s != b->name && taken_.count(s)) refuse("the component " + s + " of '" + b->name + "' clashes with a variable");
    }
    taken_.insert(b->name);
    for (const auto& s : symbols) taken_.insert(s);
    index_[b->name] = scope_.size();
    if (b->from != binding::source::derived) inputs_.push_back(scope_.size());
    scope_.push_back(std::move(b));
  }

  std::shared_ptr<const lang::source_file> file_;
  bindings scope_;
  std::unordered_map<std::string, std::size_t> index_;  ///< each binding of scope_ by name
  std::vector<std::size_t> inputs_;                     ///< the inputs and constants of scope_
  std::unordered_set<std::string> identity_names_;  ///< of the identities parsed so far
  std::size_t line_number_ = 0;                     ///< of the line being parsed, 1-based
  std::set<std::string> taken_;
  quat_mode mode_ = quat_mode::standard;
  std::shared_ptr<const lang::definitions> functions_;
};

}  // namespace

std::string identity::statement() const {
  auto slice = [&](const lang::expr& a, const lang::expr& b) {
    return file->text.substr(a.span.offset, b.span.end() - a.span.offset);
  };
  std::string out = slice(*lhs, *rhs);
  if (given_lhs) out += " given " + slice(*given_lhs, *given_rhs);
  return out;
}

void allow_loads_from(std::vector<std::string> folders) {
  std::vector<std::filesystem::path>& out = extra_load_folders();
  out.clear();
  for (const auto& f : folders) {
    std::error_code ec;
    out.push_back(std::filesystem::weakly_canonical(f, ec));
  }
}

suite parse_suite(std::shared_ptr<const lang::source_file> file, std::vector<error>* errors) {
  suite_parser parser(std::move(file));
  suite s = parser.parse();
  if (errors) {
    errors->insert(errors->end(), parser.errors().begin(), parser.errors().end());
  } else if (!parser.errors().empty()) {
    error first = parser.errors().front();
    throw first.followed_by({parser.errors().begin() + 1, parser.errors().end()});
  }
  return s;
}

void add_definitions(suite& s, const std::shared_ptr<const lang::definitions>& extra) {
  if (!extra) return;
  // Identities of one suite share their definitions: merge once per distinct table.
  std::vector<std::pair<const lang::definitions*, std::shared_ptr<const lang::definitions>>> done;
  for (auto& id : s.identities) {
    auto it = std::find_if(done.begin(), done.end(), [&](const auto& d) { return d.first == id.functions.get(); });
    if (it == done.end()) {
      done.emplace_back(id.functions.get(), lang::merge(id.functions, extra));
      it = done.end() - 1;
    }
    id.functions = it->second;
  }
}

void for_each_name(const lang::expr& e, const std::function<void(const std::string&, lang::source_span, bool)>& visit) {
  std::vector<const lang::expr*> work{&e};  // no recursion: a chain is as deep as it is long
  while (!work.empty()) {
    const lang::expr* x = work.back();
    work.pop_back();
    std::visit(
        [&](const auto& node) {
          using T = std::decay_t<decltype(node)>;
          if constexpr (std::is_same_v<T, lang::name>) {
            visit(node.id, x->span, false);
          } else if constexpr (std::is_same_v<T, lang::unary> || std::is_same_v<T, lang::conjugate>) {
            work.push_back(node.operand.get());
          } else if constexpr (std::is_same_v<T, lang::binary>) {
            work.push_back(node.rhs.get());
            work.push_back(node.lhs.get());
          } else if constexpr (std::is_same_v<T, lang::call>) {
            visit(node.callee, node.callee_span, true);
            for (auto a = node.args.rbegin(); a != node.args.rend(); ++a) work.push_back(a->get());
          } else if constexpr (std::is_same_v<T, lang::range>) {
            work.push_back(node.last.get());
            work.push_back(node.first.get());
          } else if constexpr (std::is_same_v<T, lang::matrix>) {
            for (auto row = node.rows.rbegin(); row != node.rows.rend(); ++row)
              for (auto item = row->rbegin(); item != row->rend(); ++item) work.push_back(item->get());
          }
        },
        x->node);
  }
}

namespace {

/// Throws a syntax error at the first name in `e` that nothing defines: not a binding of `id`, a constant, a
/// built-in or one of its functions. A built-in named without arguments is one too. `names`, when given, holds the
/// names of id.scope, for a scope too long to search each time.
void check_names_in(const identity& id, const lang::expr& e, const std::unordered_set<std::string>* names = nullptr) {
  auto const bound = [&](const std::string& n) {
    if (names) return names->count(n) != 0;
    return std::any_of(id.scope.begin(), id.scope.end(), [&](const auto& b) { return b->name == n; });
  };
  auto const user = [&](const std::string& n) { return id.functions && id.functions->functions.count(n) > 0; };
  // What a mistyped name may have meant: the functions (built-in and the suite's), or the variables and constants.
  auto const functions = [&] {
    std::vector<std::string> out;
    for (const auto& b : lang::all_builtins()) out.emplace_back(b.name);
    if (id.functions)
      for (const auto& [name, f] : id.functions->functions) out.push_back(name);
    return out;
  };
  auto const values = [&] {
    std::vector<std::string> out;
    for (const auto& b : id.scope) out.push_back(b->name);
    for (const char* c : {"pi", "x0", "i", "j"}) out.emplace_back(c);
    return out;
  };
  for_each_name(e, [&](const std::string& n, lang::source_span span, bool called) {
    if (bound(n) || lang::find_constant(n) || user(n)) return;
    if (called) {
      if (!lang::find_builtin(n))
        throw error("undefined function '" + n + "'" + lang::did_you_mean(n, functions()), span, error_kind::syntax);
    } else if (lang::find_builtin(n)) {
      throw error("'" + n + "' is a function: call it with arguments", span, error_kind::syntax);
    } else {
      throw error("undefined name '" + n + "'" + lang::did_you_mean(n, values()), span, error_kind::syntax);
    }
  });
}

}  // namespace

void check_names(const identity& id) {
  for (const auto& b : id.scope)
    if (b->value) check_names_in(id, *b->value);
  for (const lang::expr* e : {id.lhs.get(), id.rhs.get(), id.given_lhs.get(), id.given_rhs.get()})
    if (e) check_names_in(id, *e);
}

void check_names(const suite& s) {
  // Every undefined name of the file, each place once (a `let` is checked with each identity that uses it).
  std::vector<error> errors;
  auto const checked = [&](auto&& check) {
    try {
      check();
    } catch (const error& e) {
      if (e.kind() != error_kind::syntax) throw;
      bool const seen = std::any_of(errors.begin(), errors.end(), [&](const error& f) {
        return f.span() && e.span() && f.span()->offset == e.span()->offset && f.file() == e.file();
      });
      if (!seen) errors.push_back(e);
    }
  };
  for (const auto& id : s.identities) checked([&] { check_names(id); });
  // The lets no identity uses, each with the bindings before it in scope, and the functions the last
  // identity sees.
  identity context;
  if (!s.identities.empty()) context.functions = s.identities.back().functions;
  std::unordered_set<std::string> names;
  for (const auto& b : s.scope) {
    if (b->value) checked([&] { check_names_in(context, *b->value, &names); });
    context.scope.push_back(b);
    names.insert(b->name);
  }
  if (!errors.empty()) {
    error first = errors.front();
    throw first.followed_by({errors.begin() + 1, errors.end()});
  }
}

namespace {

/// A suite text of the command line's pieces: one `vars` line per `;`-separated group of `vars` (or the `let` or
/// `vars` line the group is), then `tail`.
/// Each group is an argument of the text (lang::source_argument): a message about it shows the user's own words.
/// So is `statement`, the identity, when the tail ends with it and a newline.
std::shared_ptr<const lang::source_file> command_line_suite(const std::string& vars, const std::string& tail,
                                                            const std::string& statement = {}) {
  std::string text = "suite prove\n";
  std::vector<lang::source_argument> arguments;
  std::size_t begin = 0;
  while (begin <= vars.size()) {
    std::size_t end = vars.find(';', begin);
    if (end == std::string::npos) end = vars.size();
    std::string group = vars.substr(begin, end - begin);
    std::size_t const blank = std::min(group.find_first_not_of(" \t"), group.size());
    group.erase(0, blank);
    bool const directive = group.rfind("let ", 0) == 0 || group.rfind("vars ", 0) == 0;
    if (!group.empty()) {
      text += directive ? "" : "vars ";
      arguments.push_back({"<--vars>", text.size(), group.size(), vars, begin + blank});
      text += group + "\n";
    }
    begin = end + 1;
  }
  text += tail;
  if (!statement.empty())
    arguments.push_back({"<identity>", text.size() - statement.size() - 1, statement.size(), statement, 0});
  return std::make_shared<lang::source_file>("<prove>", std::move(text), std::move(arguments));
}

/// Whether `e` is a syntax error in the text parsed here: placed by a span, in no file yet (an error in a file
/// that text loads is in that file).
bool syntax_here(const error& e) { return e.kind() == error_kind::syntax && e.span() && !e.file(); }

}  // namespace

bindings parse_declarations(const std::string& vars) {
  auto const file = command_line_suite(vars, "");
  try {
    return parse_suite(file).scope;
  } catch (error& e) {
    if (syntax_here(e)) e.in(file);
    throw;
  }
}

std::string with_vars_hint(const std::string& message, const std::string& vars) {
  std::string const undefined = "undefined name '";
  if (message.rfind(undefined, 0) != 0 || vars.find_first_not_of(" \t") != std::string::npos) return message;
  std::string const name = message.substr(undefined.size(), message.find('\'', undefined.size()) - undefined.size());
  return message + ": declare the inputs with --vars, as in --vars '" + name +
         " : quat' (the kinds are real, complex, quat and cquat)";
}

suite single_identity(const std::string& statement, const std::string& vars, quat_mode mode,
                      const std::shared_ptr<const lang::definitions>& extra) {
  // The same parser reads a suite made of the command line's pieces.
  auto const file =
      command_line_suite(vars, std::string("mode ") + to_string(mode) + "\nholds identity: " + statement + "\n", statement);
  try {
    suite s = parse_suite(file);
    add_definitions(s, extra);
    check_names(s);
    return s;
  } catch (const error& e) {
    if (!syntax_here(e)) throw;
    throw error(with_vars_hint(e.what(), vars), *e.span(), error_kind::syntax).in(file);
  }
}

std::string qualified_name(const identity& id) { return id.suite + "." + id.name; }

}  // namespace mathc::proofs
