// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/program.hh"

#include <algorithm>
#include <array>
#include <bit>
#include <map>
#include <stdexcept>

namespace lang2ltl::nlp {

namespace {

constexpr std::array<std::string_view, 15> patterns_{
    "visit",
    "sequenced_visit",
    "ordered_visit",
    "strictly_ordered_visit",
    "patrolling",
    "global_avoidance",
    "past_avoidance",
    "future_avoidance",
    "delayed_reaction",
    "bound_delay",
    "wait",
    "prompt_reaction",
    "upper_restricted_avoidance",
    "lower_restricted_avoidance",
    "exact_restricted_avoidance",
};

enum class macro_kind { list, pair, count };

macro_kind kind_of(std::size_t pattern_index) {
  if (pattern_index < 6) return macro_kind::list;
  if (pattern_index < 12) return macro_kind::pair;
  return macro_kind::count;
}

struct token_table {
  std::vector<std::string> storage;
  std::vector<std::string_view> views;
  std::map<std::string, std::int32_t, std::less<>> ids;
  std::int32_t first_op = 0, first_binary = 0, first_slot = 0, first_count = 0,
               first_literal = 0, list_end = 0, first_macro = 0, reversed = 0;

  token_table() {
    storage = {"<pad>", "<s>", "</s>"};
    first_op = static_cast<std::int32_t>(storage.size());
    for (auto t : {"!", "X", "F", "G"}) storage.emplace_back(t);
    first_binary = static_cast<std::int32_t>(storage.size());
    for (auto t : {"&", "|", "i", "e", "U", "W", "M", "R"}) storage.emplace_back(t);
    first_slot = static_cast<std::int32_t>(storage.size());
    for (int i = 0; i < max_slots; ++i) storage.push_back("@" + std::to_string(i));
    first_count = static_cast<std::int32_t>(storage.size());
    for (int i = 1; i <= max_counts; ++i) storage.push_back("#" + std::to_string(i));
    first_literal = static_cast<std::int32_t>(storage.size());
    for (int i = 1; i <= 5; ++i) storage.push_back("=" + std::to_string(i));
    list_end = static_cast<std::int32_t>(storage.size());
    storage.emplace_back(";");
    first_macro = static_cast<std::int32_t>(storage.size());
    for (auto p : patterns_) storage.emplace_back(p);
    reversed = static_cast<std::int32_t>(storage.size());  // appended: older models stay valid
    storage.emplace_back(reversed_token);
    for (std::size_t i = 0; i < storage.size(); ++i) {
      ids.emplace(storage[i], static_cast<std::int32_t>(i));
    }
    for (auto& s : storage) views.emplace_back(s);
  }
};

const token_table& table() {
  static const token_table t;  // immutable after construction
  return t;
}

std::string join(const std::vector<std::string>& toks) {
  std::string out;
  for (const auto& t : toks) {
    if (!out.empty()) out += ' ';
    out += t;
  }
  return out;
}

// L(k): "visit p at least k times" in the dataset's shape.
void at_least(std::vector<std::string>& out, const std::string& p, int k) {
  for (int i = 1; i < k; ++i) {
    out.insert(out.end(), {"F", "&", p, "U", p, "&", "!", p, "U", "!", p});
  }
  out.insert(out.end(), {"F", p});
}

std::vector<std::string> pattern_tokens(std::size_t pi, std::span<const std::string> ps, int count) {
  std::vector<std::string> o;
  const std::size_t n = ps.size();
  auto ordered = [&](std::vector<std::string>& out) {
    if (n == 1) {
      out.insert(out.end(), {"F", ps[0]});
      return;
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      out.insert(out.end(), {"&", "U", "!", ps[i + 1], ps[i]});
    }
    out.insert(out.end(), {"F", ps[n - 1]});
  };
  switch (pi) {
    case 0:  // visit
      for (std::size_t i = 0; i + 1 < n; ++i) o.insert(o.end(), {"&", "F", ps[i]});
      o.insert(o.end(), {"F", ps[n - 1]});
      break;
    case 1:  // sequenced_visit
      for (std::size_t i = 0; i + 1 < n; ++i) o.insert(o.end(), {"F", "&", ps[i]});
      o.insert(o.end(), {"F", ps[n - 1]});
      break;
    case 2:  // ordered_visit
      ordered(o);
      break;
    case 3:  // strictly_ordered_visit
      if (n == 1) {
        ordered(o);
        break;
      }
      o.emplace_back("&");
      ordered(o);
      for (std::size_t i = 0; i + 1 < n; ++i) {
        if (i + 2 < n) o.emplace_back("&");
        o.insert(o.end(), {"U", "!", ps[i], "U", ps[i], "U", "!", ps[i], ps[i + 1]});
      }
      break;
    case 4:  // patrolling
      for (std::size_t i = 0; i + 1 < n; ++i) o.insert(o.end(), {"&", "G", "F", ps[i]});
      o.insert(o.end(), {"G", "F", ps[n - 1]});
      break;
    case 5:  // global_avoidance
      for (std::size_t i = 0; i + 1 < n; ++i) o.insert(o.end(), {"&", "G", "!", ps[i]});
      o.insert(o.end(), {"G", "!", ps[n - 1]});
      break;
    case 6: o = {"U", "!", ps[0], ps[1]}; break;                    // past_avoidance
    case 7: o = {"G", "i", ps[0], "X", "G", "!", ps[1]}; break;     // future_avoidance
    case 8: o = {"G", "i", ps[0], "F", ps[1]}; break;               // delayed_reaction
    case 9: o = {"G", "e", ps[0], "X", ps[1]}; break;               // bound_delay
    case 10: o = {"U", ps[0], ps[1]}; break;                        // wait
    case 11: o = {"G", "i", ps[0], "X", ps[1]}; break;              // prompt_reaction
    case 12:                                                        // upper
      if (count <= 0) {
        o = {"G", "!", ps[0]};
      } else {
        o.emplace_back("!");
        at_least(o, ps[0], count + 1);
      }
      break;
    case 13:  // lower
      if (count <= 0) o = {"t"};
      else at_least(o, ps[0], count);
      break;
    case 14: {  // exact
      const std::string& p = ps[0];
      if (count <= 0) {
        o = {"G", "!", p};
        break;
      }
      o.emplace_back("M");
      for (int i = 1; i < count; ++i) o.insert(o.end(), {"&", p, "F", "&", "!", p, "F"});
      o.push_back(p);
      for (int i = 0; i < count; ++i) o.insert(o.end(), {"|", "!", p, "G", "|", p, "G"});
      o.insert(o.end(), {"!", p});
      break;
    }
    default: throw std::invalid_argument("expand_pattern: unknown pattern");
  }
  return o;
}

std::size_t pattern_index(std::string_view name) {
  for (std::size_t i = 0; i < patterns_.size(); ++i)
    if (patterns_[i] == name) return i;
  throw std::invalid_argument("unknown pattern: " + std::string(name));
}

bool is_unary(std::string_view t) { return t == "!" || t == "X" || t == "F" || t == "G"; }
bool is_binary(std::string_view t) {
  return t == "&" || t == "|" || t == "i" || t == "e" || t == "U" || t == "W" || t == "M" ||
         t == "R" || t == "V" || t == "^";
}

}  // namespace

std::span<const std::string_view> program_tokens() noexcept { return table().views; }

std::int32_t program_token_id(std::string_view token) noexcept {
  const auto& t = table();
  auto it = t.ids.find(token);
  return it == t.ids.end() ? -1 : it->second;
}

std::span<const std::string_view> pattern_names() noexcept { return patterns_; }

std::string expand_pattern(std::string_view pattern, std::span<const std::string> props,
                           int count) {
  auto pi = pattern_index(pattern);
  auto k = kind_of(pi);
  if (props.empty() || (k == macro_kind::pair && props.size() != 2) ||
      (k == macro_kind::count && props.size() != 1))
    throw std::invalid_argument("expand_pattern: wrong number of places for " +
                                std::string(pattern));
  return join(pattern_tokens(pi, props, count));
}

// ---- grammar ---------------------------------------------------------------------------------

program_grammar::program_grammar(int n_slots, int n_counts, int max_length, bool cover_slots)
    : n_slots_(std::clamp(n_slots, 1, max_slots)),
      n_counts_(std::clamp(n_counts, 0, max_counts)),
      max_length_(max_length),
      cover_slots_(cover_slots) {
  stack_.push_back({need::expr});
  // too many slots for the length bound: constrain types only
  if (cover_slots_ && !can_cover_unused_slots()) cover_slots_ = false;
}

int program_grammar::min_completion(const std::vector<frame>& st) const {
  int n = 0;
  for (const auto& f : st) n += f.what == need::list ? std::max(0, f.min - f.have) + 1 : 1;
  return n;
}

bool program_grammar::allows(std::int32_t tok) const {
  if (!allowed_by_types(tok)) return false;
  if (!cover_slots_ || tok == program_eos) return true;
  program_grammar next = *this;
  next.advance(tok);
  return next.can_cover_unused_slots();
}

// Whether the slots the program has not used yet can still all be placed: each pending slot,
// expression or missing list place takes one at no extra length; beyond those, an open list
// takes one more per token, an open expression one more per two (`& @i ...`) or all of them
// for two more (a list macro in its place).
bool program_grammar::can_cover_unused_slots() const {
  const int unused = n_slots_ - std::popcount(used_slots_);
  if (unused <= 0) return true;
  int free = 0;
  bool open_list = false, open_expr = false;
  for (const auto& f : stack_) {
    if (f.what == need::slot) ++free;
    if (f.what == need::expr) ++free, open_expr = true;
    if (f.what == need::list) free += std::max(0, f.min - f.have), open_list = true;
  }
  if (unused <= free) return true;
  const int extra = unused - free;
  if (!open_list && !open_expr) return false;
  // an open expression can also become a list macro: `visit`, its places, `;`
  const int cost = open_list ? extra : std::min(2 * extra, extra + 2);
  return length_ + min_completion(stack_) + cost <= max_length_;
}

bool program_grammar::allowed_by_types(std::int32_t tok) const {
  if (finished_) return false;
  if (stack_.empty()) return tok == program_eos;
  const auto& t = table();
  if (tok < t.first_op || tok >= static_cast<std::int32_t>(t.storage.size())) return false;
  const frame top = stack_.back();
  const bool is_slot = tok >= t.first_slot && tok < t.first_slot + n_slots_;
  int delta = 0;  // change of min_completion, the token itself excluded
  switch (top.what) {
    case need::slot: return is_slot;
    case need::count:
      return (tok >= t.first_count && tok < t.first_count + n_counts_) ||
             (tok >= t.first_literal && tok < t.list_end);
    case need::list:
      // a place the list still needs never lengthens the completion; an extra one does
      if (is_slot) return top.have < top.min || length_ + 1 + min_completion(stack_) <= max_length_;
      // `reversed` opens a list and makes it need two places
      if (tok == t.reversed)
        return top.have == 0 && !top.reversed
               && length_ + 2 + min_completion(stack_) <= max_length_;
      return tok == t.list_end && top.have >= top.min;
    case need::expr:
      if (is_slot) return true;
      if (tok < t.first_binary) delta = 0;                         // unary: expr -> expr
      else if (tok < t.first_slot) delta = 1;                      // binary: expr -> expr expr
      else if (tok >= t.first_macro && tok < t.reversed) {
        delta = 1;  // every macro needs at least two more tokens (list: place + ';')
      } else {
        return false;
      }
      return length_ + 1 + min_completion(stack_) + delta <= max_length_;
  }
  return false;
}

void program_grammar::push(std::int32_t tok) {
  if (!allows(tok)) throw std::invalid_argument("program_grammar: token not allowed");
  advance(tok);
}

void program_grammar::advance(std::int32_t tok) {
  ++length_;
  if (stack_.empty()) {
    finished_ = true;
    return;
  }
  const auto& t = table();
  if (tok >= t.first_slot && tok < t.first_slot + max_slots)
    used_slots_ |= std::uint32_t{1} << (tok - t.first_slot);
  frame top = stack_.back();
  stack_.pop_back();
  switch (top.what) {
    case need::slot:
    case need::count: return;
    case need::list:
      if (tok == t.reversed) {
        top.reversed = true;
        top.min = 2;
        stack_.push_back(top);
      } else if (tok != t.list_end) {
        ++top.have;
        stack_.push_back(top);
      }
      return;
    case need::expr:
      if (tok >= t.first_slot && tok < t.first_slot + max_slots) return;
      if (tok < t.first_binary) {
        stack_.push_back({need::expr});
      } else if (tok < t.first_slot) {
        stack_.push_back({need::expr});
        stack_.push_back({need::expr});
      } else {
        auto k = kind_of(static_cast<std::size_t>(tok - t.first_macro));
        if (k == macro_kind::list) {
          stack_.push_back({need::list, 0, 1});
        } else if (k == macro_kind::pair) {
          stack_.push_back({need::slot});
          stack_.push_back({need::slot});
        } else {
          stack_.push_back({need::count});
          stack_.push_back({need::slot});
        }
      }
      return;
  }
}

// ---- expansion -------------------------------------------------------------------------------

namespace {

struct expander {
  std::span<const std::string> prog;
  const tokenized_command& cmd;
  std::size_t pos = 0;
  std::string fail;

  std::string letter(std::string_view slot) {
    int i = std::stoi(std::string(slot.substr(1)));
    if (i < static_cast<int>(cmd.letters.size())) return cmd.letters[i];
    // a slot the command does not offer: the first letters it does not use
    int skip = i - static_cast<int>(cmd.letters.size());
    for (char c : placeholder_letters()) {
      std::string s(1, c);
      if (std::find(cmd.letters.begin(), cmd.letters.end(), s) != cmd.letters.end()) continue;
      if (skip-- == 0) return s;
    }
    return "a";
  }
  bool is_slot(std::string_view t) const { return t.size() >= 2 && t[0] == '@'; }

  bool expr(std::vector<std::string>& out) {
    if (pos >= prog.size()) return fail = "program ends early", false;
    const std::string& t = prog[pos++];
    if (is_slot(t)) {
      out.push_back(letter(t));
      return true;
    }
    if (is_unary(t)) {
      out.push_back(t);
      return expr(out);
    }
    if (is_binary(t)) {
      out.push_back(t);
      return expr(out) && expr(out);
    }
    std::size_t pi = 0;
    try {
      pi = pattern_index(t);
    } catch (const std::invalid_argument&) {
      return fail = "unexpected token '" + t + "'", false;
    }
    std::vector<std::string> props;
    int count = 0;
    auto k = kind_of(pi);
    if (k == macro_kind::list) {
      const bool reversed = pos < prog.size() && prog[pos] == reversed_token;
      if (reversed) ++pos;
      while (pos < prog.size() && is_slot(prog[pos])) props.push_back(letter(prog[pos++]));
      if (pos >= prog.size() || prog[pos] != ";") return fail = "macro list without ';'", false;
      ++pos;
      if (props.empty()) return fail = "macro without places", false;
      if (reversed && props.size() < 2) return fail = "a reversed list of one place", false;
      if (reversed) std::reverse(props.begin(), props.end());
    } else {
      int want = k == macro_kind::pair ? 2 : 1;
      for (int i = 0; i < want; ++i) {
        if (pos >= prog.size() || !is_slot(prog[pos])) return fail = "macro needs a place", false;
        props.push_back(letter(prog[pos++]));
      }
      if (k == macro_kind::count) {
        if (pos >= prog.size()) return fail = "macro needs a count", false;
        const std::string& c = prog[pos++];
        if (c.size() >= 2 && c[0] == '#') {
          int i = std::stoi(c.substr(1));
          if (i < 1 || i > static_cast<int>(cmd.counts.size()))
            return fail = "count token " + c + " not offered", false;
          count = cmd.counts[i - 1];
        } else if (c.size() >= 2 && c[0] == '=') {
          count = std::stoi(c.substr(1));
        } else {
          return fail = "macro needs a count", false;
        }
      }
    }
    auto toks = pattern_tokens(pi, props, count);
    out.insert(out.end(), toks.begin(), toks.end());
    return true;
  }
};

}  // namespace

parsed<std::string> expand_program(std::span<const std::string> program,
                                   const tokenized_command& cmd) {
  parsed<std::string> r;
  expander ex{program, cmd, 0, {}};
  std::vector<std::string> out;
  if (!ex.expr(out)) {
    r.errors.push_back({{}, ex.fail});
  } else if (ex.pos != program.size()) {
    r.errors.push_back({{}, "tokens after a complete program"});
  } else {
    r.value = join(out);
  }
  return r;
}

// ---- gold formula -> program --------------------------------------------------------------

namespace {

struct formula_matcher {
  std::vector<std::string> toks;
  const tokenized_command& cmd;
  target_style style;
  std::vector<std::size_t> order;  // pattern indices, hint first

  std::size_t subtree_end(std::size_t s) const {
    std::size_t need = 1, i = s;
    while (need > 0 && i < toks.size()) {
      const auto& t = toks[i++];
      --need;
      if (is_unary(t)) need += 1;
      else if (is_binary(t)) need += 2;
    }
    return need == 0 ? i : std::string::npos;
  }

  std::optional<std::string> slot_of(const std::string& letter) const {
    for (std::size_t i = 0; i < cmd.letters.size(); ++i)
      if (cmd.letters[i] == letter) return "@" + std::to_string(i);
    return std::nullopt;
  }

  // The command's count token for c.
  std::optional<std::string> offered(int c) const {
    for (std::size_t i = 0; i < cmd.counts.size(); ++i)
      if (cmd.counts[i] == c) return "#" + std::to_string(i + 1);
    return std::nullopt;
  }
  // The command's count token for c, else a literal.
  std::optional<std::string> count_token(int c) const {
    if (auto t = offered(c)) return t;
    if (c >= 1 && c <= 5) return "=" + std::to_string(c);
    return std::nullopt;
  }

  // A count one off the command's number, written with that number's token so that the program
  // holds for any number ("not N or more times" is at most N - 1: `! lower @0 #1`; "more than N
  // times" is at least N + 1: one more visit before `lower @0 #1`), where the count itself is
  // not offered.
  std::optional<std::vector<std::string>> off_by_one(std::size_t pi, const std::string& slot,
                                                     int c) const {
    if (offered(c)) return std::nullopt;
    const std::string lower{patterns_[13]};
    if (pi == 12) {  // upper_restricted_avoidance c = ! lower_restricted_avoidance c + 1
      if (auto t = offered(c + 1)) return std::vector<std::string>{"!", lower, slot, *t};
    } else if (pi == 13 && c >= 2) {
      if (auto t = offered(c - 1))
        return std::vector<std::string>{"F", "&", slot, "U", slot, "&", "!", slot, "U", "!",
                                        slot, lower, slot, *t};
    }
    return std::nullopt;
  }

  // Unifies the template `tpl` (variables "?i") with toks[s, e); binds[i] gets the letter.
  bool unify(const std::vector<std::string>& tpl, std::size_t s, std::size_t e,
             std::vector<std::string>& binds) const {
    if (tpl.size() != e - s) return false;
    for (std::size_t k = 0; k < tpl.size(); ++k) {
      const auto& a = tpl[k];
      const auto& b = toks[s + k];
      if (a.size() >= 2 && a[0] == '?') {
        auto v = static_cast<std::size_t>(std::stoi(a.substr(1)));
        if (is_unary(b) || is_binary(b)) return false;
        if (binds[v].empty()) {
          if (std::find(binds.begin(), binds.end(), b) != binds.end()) return false;
          binds[v] = b;
        } else if (binds[v] != b) {
          return false;
        }
      } else if (a != b) {
        return false;
      }
    }
    return true;
  }

  std::optional<std::vector<std::string>> macro_at(std::size_t s, std::size_t e) const {
    std::vector<std::string> distinct;
    for (std::size_t i = s; i < e; ++i)
      if (!is_unary(toks[i]) && !is_binary(toks[i]) &&
          std::find(distinct.begin(), distinct.end(), toks[i]) == distinct.end())
        distinct.push_back(toks[i]);
    const std::size_t n = distinct.size();
    for (auto pi : order) {
      auto k = kind_of(pi);
      if ((k == macro_kind::pair && n != 2) || (k == macro_kind::count && n != 1)) continue;
      std::vector<std::string> vars;
      for (std::size_t i = 0; i < n; ++i) vars.push_back("?" + std::to_string(i));
      std::vector<int> counts{0};
      if (k == macro_kind::count) {
        counts.clear();
        for (int c = 1; c <= 64; ++c) counts.push_back(c);
      }
      for (int c : counts) {
        auto tpl = pattern_tokens(pi, vars, c);
        if (tpl.size() > e - s) break;
        std::vector<std::string> binds(n);
        if (!unify(tpl, s, e, binds)) continue;
        std::vector<std::string> prog{std::string(patterns_[pi])};
        for (const auto& b : binds) {
          auto sl = slot_of(b);
          if (!sl) return std::nullopt;
          prog.push_back(*sl);
        }
        if (k == macro_kind::list) prog.emplace_back(";");
        if (k == macro_kind::count) {
          if (auto shifted = off_by_one(pi, prog[1], c)) return shifted;
          auto ct = count_token(c);
          if (!ct) break;
          prog.push_back(*ct);
        }
        return prog;
      }
    }
    return std::nullopt;
  }

  bool convert(std::size_t s, std::size_t e, std::vector<std::string>& out) const {
    if (style == target_style::macro) {
      if (auto m = macro_at(s, e)) {
        out.insert(out.end(), m->begin(), m->end());
        return true;
      }
    }
    const auto& t = toks[s];
    if (is_unary(t) || is_binary(t)) {
      if (t == "V" || t == "^") return false;
      out.push_back(t);
      std::size_t c1 = s + 1, c1e = subtree_end(c1);
      if (c1e == std::string::npos) return false;
      if (!convert(c1, c1e, out)) return false;
      if (is_binary(t)) {
        std::size_t c2e = subtree_end(c1e);
        if (c2e != e) return false;
        return convert(c1e, c2e, out);
      }
      return c1e == e;
    }
    if (e != s + 1) return false;
    auto sl = slot_of(t);
    if (!sl) return false;
    out.push_back(*sl);
    return true;
  }
};

}  // namespace

std::optional<std::vector<std::string>> program_for_formula(std::string_view ltl,
                                                            const tokenized_command& cmd,
                                                            target_style style,
                                                            std::string_view hint) {
  formula_matcher m{{}, cmd, style, {}};
  std::string cur;
  for (char c : ltl) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (!cur.empty()) m.toks.push_back(cur), cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) m.toks.push_back(cur);
  if (m.toks.empty()) return std::nullopt;
  for (std::size_t i = 0; i < patterns_.size(); ++i)
    if (patterns_[i] == hint) m.order.push_back(i);
  for (std::size_t i = 0; i < patterns_.size(); ++i)
    if (patterns_[i] != hint) m.order.push_back(i);
  if (m.subtree_end(0) != m.toks.size()) return std::nullopt;
  std::vector<std::string> out;
  if (!m.convert(0, m.toks.size(), out)) return std::nullopt;
  return out;
}

std::vector<std::string> mark_reversed_lists(std::span<const std::string> program) {
  std::vector<std::string> out;
  out.reserve(program.size() + 2);
  auto slot = [](const std::string& t) {
    return t.size() >= 2 && t[0] == '@' ? std::stoi(t.substr(1)) : -1;
  };
  for (std::size_t i = 0; i < program.size(); ++i) {
    out.push_back(program[i]);
    const auto pi = std::find(patterns_.begin(), patterns_.end(), program[i]) - patterns_.begin();
    if (pi >= static_cast<long>(patterns_.size())
        || kind_of(static_cast<std::size_t>(pi)) != macro_kind::list)
      continue;
    std::size_t end = i + 1;
    while (end < program.size() && slot(program[end]) >= 0) ++end;
    if (end >= program.size() || program[end] != ";" || end - i < 3)
      continue;  // two places at least
    bool falling = true;
    for (std::size_t k = i + 2; k < end; ++k)
      falling = falling && slot(program[k]) < slot(program[k - 1]);
    if (!falling)
      continue;
    out.emplace_back(reversed_token);
    for (std::size_t k = end; k-- > i + 1;) out.push_back(program[k]);
    out.emplace_back(";");
    i = end;
  }
  return out;
}

}  // namespace lang2ltl::nlp
