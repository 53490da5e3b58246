// SPDX-License-Identifier: MIT
// Hand-written, reentrant readers for the LBT prefix and Spot infix syntaxes. The lexers follow
// the token rules of Spot's flex scanner (longest match, earlier rule wins on ties, the
// "after a proposition" state of the infix lexer); the infix grammar is precedence climbing
// with Spot's precedences. The first error stops a reader (one located diagnostic).
#include "lang2ltl/ltl/parse.hh"

#include "ascii.hh"

#include <algorithm>
#include <array>
#include <cstring>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lang2ltl/core/utf8.hh"

namespace lang2ltl::ltl {
namespace {

// Thrown internally to unwind to the entry point on the first error.
struct parse_failure {
  diagnostic diag;
};

[[noreturn]] void fail(std::size_t begin, std::size_t end, std::string message) {
  if (end < begin)
    end = begin;
  throw parse_failure{diagnostic{text_span{begin, end, 0}, std::move(message)}};
}

std::string depth_message(std::size_t limit) {
  return "formula nested too deeply (the limit is " + std::to_string(limit)
         + " levels, to keep recursive algorithms safe from stack overflow)";
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

bool is_alpha(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

bool is_word_char(char c) {
  return is_alpha(c) || is_digit(c) || c == '_' || c == '.';
}

// Length in bytes of the UTF-8 sequence starting at s[i] (the text is valid UTF-8).
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : 4;
  return std::min(n, s.size() - i);
}

std::string quote_for_message(std::string_view s) {
  std::string out = "`";
  out.append(s.substr(0, 40));
  if (s.size() > 40)
    out += "...";
  out += "'";
  return out;
}

// Skips a comment body that starts at `i` (just after the opening `/` and stars), following
// the rules of Spot's scanner. Returns the index after the closing `*/`.
std::size_t skip_comment(std::string_view s, std::size_t start, std::size_t i) {
  std::size_t level = 1;
  const std::size_t n = s.size();
  auto not_in = [&](std::size_t k, const char* set) {
    return k < n && std::strchr(set, s[k]) == nullptr;
  };
  while (i < n) {
    const char c = s[i];
    if (c == '/' && i + 1 < n && s[i + 1] == '*') {  // nested opening: "/" "*"+
      ++i;
      while (i < n && s[i] == '*') ++i;
      ++level;
    } else if (c == '/') {  // "/"[^*\n\r]*
      ++i;
      while (not_in(i, "*\n\r")) ++i;
    } else if (c == '*') {  // "*"+"/" closes; "*"+[^*/\n\r]* does not
      while (i < n && s[i] == '*') ++i;
      if (i < n && s[i] == '/') {
        ++i;
        if (--level == 0)
          return i;
      } else {
        while (not_in(i, "*/\n\r")) ++i;
      }
    } else {
      ++i;
    }
  }
  fail(start, n, "unclosed comment");
}

// Reads a double-quoted name whose opening quote is at `i`; returns the index after the
// closing quote and stores the unescaped name.
std::size_t read_quoted(std::string_view s, std::size_t i, std::string& name) {
  const std::size_t start = i++;
  name.clear();
  while (i < s.size()) {
    const char c = s[i];
    if (c == '"')
      return i + 1;
    if (c == '\\' && i + 1 < s.size()) {
      name.push_back(s[i + 1]);
      i += 2;
      continue;
    }
    name.push_back(c);
    ++i;
  }
  fail(start, s.size(), "unclosed string");
}

// Skips white space and comments.
std::size_t skip_blanks(std::string_view s, std::size_t i) {
  for (;;) {
    while (i < s.size() && is_space(s[i])) ++i;
    if (i + 1 < s.size() && s[i] == '/' && s[i + 1] == '*') {
      const std::size_t start = i;
      ++i;
      while (i < s.size() && s[i] == '*') ++i;
      i = skip_comment(s, start, i);
      continue;
    }
    return i;
  }
}

void check_utf8(std::string_view text) {
  if (auto bad = find_invalid_utf8(text))
    fail(*bad, *bad + 1, "invalid UTF-8");
}

// A formula, or an n-ary operator whose operands are still being collected (building the
// n-ary node once avoids quadratic re-flattening on long chains).
struct pending {
  formula f;
  op nary = op::ff;  // op::And / op::Or while collecting
  std::vector<formula> items;
  std::size_t depth = 0;  // deepest item while collecting

  bool collecting() const { return nary == op::And || nary == op::Or; }

  formula build() {
    if (collecting()) {
      f = formula::make(nary, std::move(items));
      nary = op::ff;
      items.clear();
    }
    return f;
  }
};

// ============================== LBT ==========================================================

enum class lbt_kind { atom, op, end };

struct lbt_token {
  lbt_kind kind;
  std::size_t begin, end;
  char op = 0;               // operator character
  formula atom = formula();  // for atoms
};

class lbt_parser {
 public:
  lbt_parser(std::string_view text, const parse_options& o) : s_(text), opts_(o) {}

  formula run() {
    check_utf8(s_);

    struct frame {
      char op;
      std::size_t begin;
      std::size_t arity;
      std::vector<pending> args;
    };

    std::vector<frame> stack;
    bool first = true;
    for (;;) {
      lbt_token t = next();
      if (t.kind == lbt_kind::end) {
        if (first)
          fail(t.begin, t.end, "empty input");
        const frame& top = stack.back();
        fail(t.begin, t.end,
             std::string("missing operand for `") + top.op + "' (at col "
                 + std::to_string(top.begin + 1) + ")");
      }
      first = false;
      pending value;
      if (t.kind == lbt_kind::op) {
        const std::size_t arity = arity_of(t.op);
        if (arity > 0) {
          stack.push_back(frame{t.op, t.begin, arity, {}});
          stack.back().args.reserve(arity);
          continue;
        }
        value.f = t.op == 't' ? formula::tt() : formula::ff();
      } else {
        value.f = t.atom;
      }
      // Reduce as far as possible.
      for (;;) {
        if (stack.empty()) {
          lbt_token rest = next();
          if (rest.kind != lbt_kind::end) {
            fail(rest.begin, rest.end,
                 "unexpected " + quote_for_message(s_.substr(rest.begin, rest.end - rest.begin))
                     + " after a complete formula");
          }
          return value.build();
        }
        frame& top = stack.back();
        top.args.push_back(std::move(value));
        if (top.args.size() < top.arity)
          break;
        value = reduce(top.op, top.begin, top.args);
        stack.pop_back();
      }
    }
  }

 private:
  static std::size_t arity_of(char c) {
    switch (c) {
      case 't':
      case 'f':
        return 0;
      case '!':
      case 'X':
      case 'F':
      case 'G':
        return 1;
      default:
        return 2;
    }
  }

  pending reduce(char opc, std::size_t at, std::vector<pending>& args) {
    pending out;
    if (opc == '&' || opc == '|') {
      const op k = opc == '&' ? op::And : op::Or;
      // Reuse the largest collecting operand's vector (moves, no quadratic copying).
      std::size_t keep = args.size();
      for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i].nary == k
            && (keep == args.size() || args[i].items.size() > args[keep].items.size())) {
          keep = i;
        }
      }
      if (keep < args.size()) {
        out.items = std::move(args[keep].items);
        out.depth = args[keep].depth;
      }
      out.nary = k;
      for (std::size_t i = 0; i < args.size(); ++i) {
        if (i == keep)
          continue;
        auto& a = args[i];
        if (a.nary == k) {
          out.items.insert(out.items.end(), a.items.begin(), a.items.end());
          out.depth = std::max(out.depth, a.depth);
        } else {
          formula x = a.build();
          out.depth = std::max(out.depth, x.depth());
          out.items.push_back(x);
        }
      }
      // The depth of the n-ary node is 1 + the deepest operand.
      if (out.depth + 1 > opts_.max_depth)
        fail(at, at + 1, depth_message(opts_.max_depth));
      return out;
    }
    formula a = args[0].build();
    formula b = args.size() > 1 ? args[1].build() : formula();
    switch (opc) {
      case '!':
        out.f = formula::Not(a);
        break;
      case 'X':
        out.f = formula::X(a);
        break;
      case 'F':
        out.f = formula::F(a);
        break;
      case 'G':
        out.f = formula::G(a);
        break;
      case '^':
        out.f = formula::Xor(a, b);
        break;
      case 'i':
        out.f = formula::Implies(a, b);
        break;
      case 'e':
        out.f = formula::Equiv(a, b);
        break;
      case 'U':
        out.f = formula::U(a, b);
        break;
      case 'V':
      case 'R':
        out.f = formula::R(a, b);
        break;
      case 'W':
        out.f = formula::W(a, b);
        break;
      case 'M':
        out.f = formula::M(a, b);
        break;
      default:
        fail(at, at + 1, "internal error: unknown LBT operator");
    }
    if (out.f.depth() > opts_.max_depth)
      fail(at, at + 1, depth_message(opts_.max_depth));
    return out;
  }

  lbt_token next() {
    pos_ = skip_blanks(s_, pos_);
    const std::size_t b = pos_;
    if (b >= s_.size())
      return {lbt_kind::end, b, b};
    const char c = s_[b];
    if (c == '!' || c == '&' || c == '|' || c == '^') {
      ++pos_;
      return {lbt_kind::op, b, pos_, c};
    }
    if (c == '"') {
      std::string name;
      pos_ = read_quoted(s_, b, name);
      if (name.empty())
        fail(b, pos_, "empty atomic proposition name");
      return {lbt_kind::atom, b, pos_, 0, formula::ap(name)};
    }
    if (is_alpha(c) || c == '_' || c == '.') {
      std::size_t e = b + 1;
      while (e < s_.size() && is_word_char(s_[e])) ++e;
      pos_ = e;
      if (e == b + 1 && std::strchr("eitfXFGUVRWM", c) != nullptr) {
        return {lbt_kind::op, b, e, c};
      }
      return {lbt_kind::atom, b, e, 0, formula::ap(s_.substr(b, e - b))};
    }
    const std::size_t len = utf8_length(s_, b);
    fail(b, b + len,
         "unexpected character " + quote_for_message(s_.substr(b, len)) + " in an LBT formula");
  }

  std::string_view s_;
  const parse_options& opts_;
  std::size_t pos_ = 0;
};

// ============================== infix ========================================================

enum class tk {
  end,
  lpar,
  rpar,
  atom,  // proposition (bare or quoted)
  tt,
  ff,
  Not,
  And,   // & && /\ ...
  Star,  // * (an And one level tighter)
  Or,
  Xor,
  Implies,
  Equiv,
  U,
  R,
  W,
  M,
  F,
  G,
  X,
  post_neg,  // =0
  post_pos,  // =1
  unsupported,
};

struct infix_token {
  tk kind = tk::end;
  std::size_t begin = 0, end = 0;
  std::string name;  // atom name, or description for unsupported
};

struct keyword {
  const char* text;
  tk kind;
  const char* what;  // for unsupported constructs
};

// Spot's scanner tokens that the LTL grammar uses, plus the PSL/SVA ones we reject.
constexpr keyword keywords[] = {
    {"(", tk::lpar, nullptr},
    {")", tk::rpar, nullptr},
    {"()", tk::X, nullptr},
    {"1", tk::tt, nullptr},
    {"0", tk::ff, nullptr},
    {"!", tk::Not, nullptr},
    {"~", tk::Not, nullptr},
    {"\xC2\xAC", tk::Not, nullptr},  // ¬
    {"||", tk::Or, nullptr},
    {"|", tk::Or, nullptr},
    {"+", tk::Or, nullptr},
    {"\\/", tk::Or, nullptr},
    {"\xE2\x88\xA8", tk::Or, nullptr},  // ∨
    {"\xE2\x88\xAA", tk::Or, nullptr},  // ∪
    {"&&", tk::And, nullptr},
    {"/\\", tk::And, nullptr},
    {"\xE2\x88\xA7", tk::And, nullptr},  // ∧
    {"\xE2\x88\xA9", tk::And, nullptr},  // ∩
    {"&", tk::And, nullptr},
    {"*", tk::Star, nullptr},
    {"^", tk::Xor, nullptr},
    {"xor", tk::Xor, nullptr},
    {"\xE2\x8A\x95", tk::Xor, nullptr},  // ⊕
    {"->", tk::Implies, nullptr},
    {"-->", tk::Implies, nullptr},
    {"\xE2\x86\x92", tk::Implies, nullptr},  // →
    {"\xE2\x9F\xB6", tk::Implies, nullptr},  // ⟶
    {"=>", tk::Implies, nullptr},
    {"\xE2\x87\x92", tk::Implies, nullptr},  // ⇒
    {"\xE2\x9F\xB9", tk::Implies, nullptr},  // ⟹
    {"<->", tk::Equiv, nullptr},
    {"<-->", tk::Equiv, nullptr},
    {"\xE2\x86\x94", tk::Equiv, nullptr},  // ↔
    {"<=>", tk::Equiv, nullptr},
    {"\xE2\x87\x94", tk::Equiv, nullptr},  // ⇔
    {"F", tk::F, nullptr},
    {"<>", tk::F, nullptr},
    {"\xE2\x97\x87", tk::F, nullptr},  // ◇
    {"\xE2\x8B\x84", tk::F, nullptr},  // ⋄
    {"\xE2\x99\xA2", tk::F, nullptr},  // ♢
    {"G", tk::G, nullptr},
    {"[]", tk::G, nullptr},
    {"\xE2\x96\xA1", tk::G, nullptr},  // □
    {"\xE2\xAC\x9C", tk::G, nullptr},  // ⬜
    {"\xE2\x97\xBB", tk::G, nullptr},  // ◻
    {"X", tk::X, nullptr},
    {"\xE2\x97\x8B", tk::X, nullptr},  // ○
    {"\xE2\x97\xAF", tk::X, nullptr},  // ◯
    {"U", tk::U, nullptr},
    {"R", tk::R, nullptr},
    {"V", tk::R, nullptr},
    {"W", tk::W, nullptr},
    {"M", tk::M, nullptr},
    {"=0", tk::post_neg, nullptr},
    {"\xCC\x85", tk::post_neg, nullptr},  // combining overline
    {"\xCC\x84", tk::post_neg, nullptr},  // combining macron
    {"=1", tk::post_pos, nullptr},
    // Rejected: past, PSL, SVA.
    {"S", tk::unsupported, "the past operator S (since)"},
    {"\xE2\x93\x8D", tk::unsupported, "the strong next operator"},  // Ⓧ
    {"first_match", tk::unsupported, "the PSL operator first_match"},
    {"{", tk::unsupported, "PSL braces (SERE)"},
    {"}", tk::unsupported, "PSL braces (SERE)"},
    {";", tk::unsupported, "the SERE concatenation"},
    {":", tk::unsupported, "the SERE fusion"},
    {"##", tk::unsupported, "SVA delays"},
    {"[*", tk::unsupported, "SERE repetitions"},
    {"[+]", tk::unsupported, "SERE repetitions"},
    {"[:*", tk::unsupported, "SERE repetitions"},
    {"[:+]", tk::unsupported, "SERE repetitions"},
    {"[=", tk::unsupported, "SERE repetitions"},
    {"[->", tk::unsupported, "SERE repetitions"},
    {"[-->", tk::unsupported, "SERE repetitions"},
    {"[]->", tk::unsupported, "PSL suffix implication"},
    {"[]-->", tk::unsupported, "PSL suffix implication"},
    {"[]=>", tk::unsupported, "PSL suffix implication"},
    {"<>->", tk::unsupported, "PSL suffix implication"},
    {"<>-->", tk::unsupported, "PSL suffix implication"},
    {"<>=>", tk::unsupported, "PSL suffix implication"},
    {"|->", tk::unsupported, "PSL suffix implication"},
    {"|-->", tk::unsupported, "PSL suffix implication"},
    {"|=>", tk::unsupported, "PSL suffix implication"},
    {"\xE2\x86\xA6", tk::unsupported, "PSL suffix implication"},  // ↦
    {"\xE2\xA4\x87", tk::unsupported, "PSL suffix implication"},  // ⤇
};

using detail::iequal;

// Length of the bare proposition starting at s[i] under Spot's two lexer states (0 if none).
std::size_t ap_length(std::string_view s, std::size_t i, bool after_prop) {
  const std::size_t n = s.size();
  const char c = s[i];
  auto word_end = [&](std::size_t k) {
    while (k < n && is_word_char(s[k])) ++k;
    return k;
  };
  if (!after_prop) {
    // [a-zA-EH-WYZ_.][a-zA-Z0-9_.]*  |  [FGX][0-9][a-zA-Z0-9_.]*
    if (c == 'F' || c == 'G' || c == 'X') {
      if (i + 1 < n && is_digit(s[i + 1]))
        return word_end(i + 2) - i;
      return 0;
    }
    if (is_alpha(c) || c == '_' || c == '.')
      return word_end(i + 1) - i;
    return 0;
  }
  // [a-zA-EH-LN-QSTYZ_.] followed by nothing, or by a char other than F G X and then anything.
  if (!(is_alpha(c) || c == '_' || c == '.') || std::strchr("FGMRUVWX", c) != nullptr)
    return 0;
  if (i + 1 < n && is_word_char(s[i + 1]) && std::strchr("FGX", s[i + 1]) == nullptr) {
    return word_end(i + 2) - i;
  }
  return 1;
}

class infix_lexer {
 public:
  explicit infix_lexer(std::string_view s) : s_(s) {}

  infix_token next() {
    pos_ = skip_blanks(s_, pos_);
    infix_token t;
    t.begin = pos_;
    if (pos_ >= s_.size()) {
      t.kind = tk::end;
      t.end = pos_;
      return t;
    }
    if (s_[pos_] == '"') {
      pos_ = read_quoted(s_, pos_, t.name);
      if (t.name.empty())
        fail(t.begin, pos_, "empty atomic proposition name");
      t.kind = tk::atom;
      t.end = pos_;
      after_prop_ = true;
      return t;
    }
    // Longest keyword match; true/false are case-insensitive keywords.
    std::size_t best = 0;
    const keyword* best_kw = nullptr;
    const std::string_view rest = s_.substr(pos_);
    for (const auto& kw : keywords) {
      if (kw.text[0] != rest[0])
        continue;  // cheap first-byte filter
      const std::size_t len = std::strlen(kw.text);
      if (len > best && rest.substr(0, len) == kw.text) {
        best = len;
        best_kw = &kw;
      }
    }
    tk kind = best_kw ? best_kw->kind : tk::end;
    if (rest.size() >= 4 && iequal(rest.substr(0, 4), "true") && 4 > best) {
      best = 4;
      kind = tk::tt;
      best_kw = nullptr;
    }
    if (rest.size() >= 5 && iequal(rest.substr(0, 5), "false") && 5 > best) {
      best = 5;
      kind = tk::ff;
      best_kw = nullptr;
    }
    const std::size_t ap = ap_length(s_, pos_, after_prop_);
    if (ap > best) {  // keywords win ties, as earlier flex rules do
      t.kind = tk::atom;
      t.name = std::string(s_.substr(pos_, ap));
      pos_ += ap;
      t.end = pos_;
      after_prop_ = true;
      return t;
    }
    if (best == 0) {
      const std::size_t len = utf8_length(s_, pos_);
      fail(pos_, pos_ + len, "unexpected character " + quote_for_message(s_.substr(pos_, len)));
    }
    t.kind = kind;
    pos_ += best;
    t.end = pos_;
    if (kind == tk::unsupported) {
      fail(t.begin, t.end, std::string(best_kw->what) + " is not supported");
    }
    if (kind == tk::X || kind == tk::F || kind == tk::G) {
      // Spot reads X[n], F[n..m], G[n..m] (but X[] is X followed by G).
      if (s_[t.begin] == 'X' || s_[t.begin] == 'F' || s_[t.begin] == 'G') {
        const std::size_t k = skip_ws_only(pos_);
        if (k < s_.size() && s_[k] == '[' && !(k + 1 < s_.size() && s_[k + 1] == ']')) {
          fail(t.begin, k + 1, std::string(1, s_[t.begin]) + "[...] ranges are not supported");
        }
      }
    }
    // Lexer state: after a proposition or `)` we are "after a proposition"; the postfix
    // markers keep the state; everything else resets it.
    if (kind == tk::rpar) {
      after_prop_ = true;
    } else if (kind != tk::post_neg && kind != tk::post_pos) {
      after_prop_ = false;
    }
    return t;
  }

  std::size_t position() const { return pos_; }

 private:
  std::size_t skip_ws_only(std::size_t k) const {
    while (k < s_.size() && is_space(s_[k])) ++k;
    return k;
  }

  std::string_view s_;
  std::size_t pos_ = 0;
  bool after_prop_ = false;
};

const char* token_name(tk k) {
  switch (k) {
    case tk::end:
      return "end of formula";
    case tk::lpar:
      return "opening parenthesis";
    case tk::rpar:
      return "closing parenthesis";
    case tk::atom:
      return "atomic proposition";
    case tk::tt:
      return "constant true";
    case tk::ff:
      return "constant false";
    case tk::Not:
      return "not operator";
    case tk::And:
      return "and operator";
    case tk::Star:
      return "star (and) operator";
    case tk::Or:
      return "or operator";
    case tk::Xor:
      return "xor operator";
    case tk::Implies:
      return "implication operator";
    case tk::Equiv:
      return "equivalent operator";
    case tk::U:
      return "until operator";
    case tk::R:
      return "release operator";
    case tk::W:
      return "weak until operator";
    case tk::M:
      return "strong release operator";
    case tk::F:
      return "sometimes operator";
    case tk::G:
      return "always operator";
    case tk::X:
      return "next operator";
    case tk::post_neg:
      return "negative suffix";
    case tk::post_pos:
      return "positive suffix";
    case tk::unsupported:
      return "unsupported operator";
  }
  return "token";
}

struct binary_info {
  int prec;  // 0 = not a binary operator
  bool right;
};

binary_info binary_of(tk k) {
  switch (k) {
    case tk::Implies:
    case tk::Equiv:
      return {1, true};
    case tk::Or:
      return {2, false};
    case tk::Xor:
      return {3, false};
    case tk::And:
      return {4, false};
    case tk::Star:
      return {5, false};
    case tk::U:
    case tk::R:
    case tk::W:
    case tk::M:
      return {6, true};
    default:
      return {0, false};
  }
}

// Operator-precedence parsing with explicit stacks (no recursion at all, so no input can
// overflow the call stack; only the depth of the resulting formula is bounded).
class infix_parser {
 public:
  infix_parser(std::string_view text, const parse_options& o) : s_(text), lx_(text), opts_(o) {}

  formula run() {
    check_utf8(s_);
    advance();
    if (tok_.kind == tk::end)
      fail(tok_.begin, tok_.end, "empty input");
    for (;;) {
      read_operand();
      // Expecting a binary operator, `)` or the end.
      for (;;) {
        if (tok_.kind == tk::rpar) {
          reduce_above_paren();
          if (ops_.empty())
            fail(tok_.begin, tok_.end, "unexpected closing parenthesis");
          ops_.pop_back();  // the `(`
          advance();
          apply_prefix();
          continue;
        }
        break;
      }
      const binary_info bi = binary_of(tok_.kind);
      if (bi.prec == 0)
        break;
      // Reduce the operators that bind at least as tightly (left assoc.) or tighter.
      while (!ops_.empty() && ops_.back().prec > 0
             && (ops_.back().prec > bi.prec || (ops_.back().prec == bi.prec && !bi.right))) {
        reduce_top();
      }
      ops_.push_back({tok_.kind, bi.prec, tok_.begin});
      advance();
    }
    if (tok_.kind != tk::end) {
      const bool open =
          std::any_of(ops_.begin(), ops_.end(), [](const entry& e) { return e.kind == tk::lpar; });
      fail(tok_.begin, tok_.end,
           std::string("unexpected ") + token_name(tok_.kind) + " "
               + quote_for_message(s_.substr(tok_.begin, tok_.end - tok_.begin))
               + (open ? ", expecting a binary operator or a closing parenthesis"
                       : " after a complete formula"));
    }
    reduce_above_paren();
    if (!ops_.empty())
      fail(ops_.back().at, ops_.back().at + 1, "missing closing parenthesis");
    return vals_.back().build();
  }

 private:
  struct entry {
    tk kind;   // binary operator, prefix operator, or lpar
    int prec;  // > 0 for binary operators
    std::size_t at;
  };

  void advance() { tok_ = lx_.next(); }

  void check_formula(formula f, std::size_t at) const {
    if (f.depth() > opts_.max_depth)
      fail(at, at + 1, depth_message(opts_.max_depth));
  }

  // Reads prefix operators and parentheses, then one atom, and applies the prefix operators
  // that directly precede it.
  void read_operand() {
    for (;;) {
      switch (tok_.kind) {
        case tk::Not:
        case tk::F:
        case tk::G:
        case tk::X:
        case tk::lpar:
          ops_.push_back({tok_.kind, 0, tok_.begin});
          advance();
          if (ops_.back().kind == tk::lpar && tok_.kind == tk::rpar) {
            fail(ops_.back().at, tok_.end, "unexpected empty parentheses");
          }
          continue;
        case tk::tt:
        case tk::ff:
        case tk::atom:
          break;
        default:
          missing_operand();
      }
      break;
    }
    pending v;
    if (tok_.kind == tk::atom) {
      v.f = formula::ap(tok_.name);
      advance();
      // Wring-style suffixes: a=0 is !a, a=1 is a.
      if (tok_.kind == tk::post_neg) {
        v.f = formula::Not(v.f);
        advance();
      } else if (tok_.kind == tk::post_pos) {
        advance();
      }
    } else {
      v.f = tok_.kind == tk::tt ? formula::tt() : formula::ff();
      advance();
    }
    vals_.push_back(std::move(v));
    apply_prefix();
  }

  [[noreturn]] void missing_operand() const {
    if (!ops_.empty() && ops_.back().kind != tk::lpar) {
      const entry& e = ops_.back();
      fail(tok_.begin, tok_.end,
           std::string("missing right operand for \"") + token_name(e.kind) + "\" (at col "
               + std::to_string(e.at + 1) + "), found " + token_name(tok_.kind));
    }
    if (tok_.kind == tk::end)
      fail(tok_.begin, tok_.end, "missing operand at end of formula");
    fail(tok_.begin, tok_.end, std::string("unexpected ") + token_name(tok_.kind));
  }

  // Applies the prefix operators on top of the operator stack to the top value.
  void apply_prefix() {
    while (!ops_.empty() && ops_.back().prec == 0 && ops_.back().kind != tk::lpar) {
      const entry e = ops_.back();
      ops_.pop_back();
      formula x = vals_.back().build();
      switch (e.kind) {
        case tk::Not:
          x = formula::Not(x);
          break;
        case tk::F:
          x = formula::F(x);
          break;
        case tk::G:
          x = formula::G(x);
          break;
        default:
          x = formula::X(x);
          break;
      }
      check_formula(x, e.at);
      vals_.back() = pending{x, op::ff, {}, 0};
    }
  }

  void reduce_above_paren() {
    while (!ops_.empty() && ops_.back().kind != tk::lpar) reduce_top();
  }

  // Pops one binary operator (prefix operators are always applied eagerly).
  void reduce_top() {
    const entry e = ops_.back();
    ops_.pop_back();
    pending rhs = std::move(vals_.back());
    vals_.pop_back();
    pending lhs = std::move(vals_.back());
    vals_.pop_back();
    pending out;
    if (e.kind == tk::And || e.kind == tk::Star || e.kind == tk::Or) {
      const op k = e.kind == tk::Or ? op::Or : op::And;
      // Keep the larger collecting vector, append the other side (no quadratic copies).
      pending* big = &lhs;
      pending* small = &rhs;
      if (rhs.nary == k && (lhs.nary != k || rhs.items.size() > lhs.items.size())) {
        std::swap(big, small);
      }
      if (big->nary == k) {
        out.items = std::move(big->items);
        out.depth = big->depth;
      } else {
        const formula x = big->build();
        out.items.push_back(x);
        out.depth = x.depth();
      }
      if (small->nary == k) {
        out.items.insert(out.items.end(), small->items.begin(), small->items.end());
        out.depth = std::max(out.depth, small->depth);
      } else {
        const formula x = small->build();
        out.items.push_back(x);
        out.depth = std::max(out.depth, x.depth());
      }
      out.nary = k;
      if (out.depth + 1 > opts_.max_depth)
        fail(e.at, e.at + 1, depth_message(opts_.max_depth));
      vals_.push_back(std::move(out));
      return;
    }
    const formula x = lhs.build();
    const formula y = rhs.build();
    switch (e.kind) {
      case tk::Xor:
        out.f = formula::Xor(x, y);
        break;
      case tk::Implies:
        out.f = formula::Implies(x, y);
        break;
      case tk::Equiv:
        out.f = formula::Equiv(x, y);
        break;
      case tk::U:
        out.f = formula::U(x, y);
        break;
      case tk::R:
        out.f = formula::R(x, y);
        break;
      case tk::W:
        out.f = formula::W(x, y);
        break;
      case tk::M:
        out.f = formula::M(x, y);
        break;
      default:
        fail(e.at, e.at + 1, "internal error: unknown binary operator");
    }
    check_formula(out.f, e.at);
    vals_.push_back(std::move(out));
  }

  std::string_view s_;
  infix_lexer lx_;
  const parse_options& opts_;
  infix_token tok_;
  std::vector<entry> ops_;
  std::vector<pending> vals_;
};

template <class Parser>
parsed<formula> run_parser(std::string_view text, const parse_options& options) {
  parsed<formula> out;
  try {
    Parser p(text, options);
    out.value = p.run();
  } catch (parse_failure& e) {
    out.value = formula();
    out.errors.push_back(std::move(e.diag));
  }
  return out;
}

}  // namespace

parsed<formula> parse_lbt(std::string_view text, const parse_options& options) {
  return run_parser<lbt_parser>(text, options);
}

parsed<formula> parse_lbt(std::string_view text) {
  return parse_lbt(text, parse_options{});
}

parsed<formula> parse_infix(std::string_view text, const parse_options& options) {
  return run_parser<infix_parser>(text, options);
}

parsed<formula> parse_infix(std::string_view text) {
  return parse_infix(text, parse_options{});
}

dispatched_formula parse_any(std::string_view text, const parse_options& options) {
  dispatched_formula out;
  out.result = parse_infix(text, options);
  out.used = syntax::infix;
  if (out.result.ok())
    return out;
  parsed<formula> lbt = parse_lbt(text, options);
  if (lbt.ok()) {
    out.result = std::move(lbt);
    out.used = syntax::lbt;
    return out;
  }
  // Both failed: keep the diagnostics of the reader that got further (infix on ties).
  if (lbt.errors.front().where.begin > out.result.errors.front().where.begin) {
    out.result = std::move(lbt);
    out.used = syntax::lbt;
  }
  return out;
}

parsed<formula> parse_formula(std::string_view text, const parse_options& options) {
  return parse_any(text, options).result;
}

parsed<formula> parse_formula(std::string_view text) {
  return parse_formula(text, parse_options{});
}

}  // namespace lang2ltl::ltl
