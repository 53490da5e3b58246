// SPDX-License-Identifier: MIT
// The pattern catalogue: each pattern is built once as a small binary syntax tree over
// proposition indices, in the dataset's operand order; that tree is then rendered as LBT,
// as infix, or as a canonical formula, so the three always agree.
#include "lang2ltl/ltl/patterns.hh"

#include <array>
#include <memory>
#include <stdexcept>
#include <utility>

#include "lang2ltl/ltl/print.hh"

namespace lang2ltl::ltl {

namespace {

// ---- the pattern table ---------------------------------------------------------------------

struct pattern_info {
  pattern p;
  std::string_view name;
  bool in_paper;
  pattern_arity ar;
  std::string_view description;
};

constexpr pattern_arity list1{arity_kind::list, 1, 0};
constexpr pattern_arity list2{arity_kind::list, 2, 0};
constexpr pattern_arity pair2{arity_kind::pair, 2, 2};
constexpr pattern_arity counted{arity_kind::counted, 1, 1};

constexpr std::array<pattern_info, num_patterns> infos{{
    {pattern::visit, "visit", true, list1, "visit every listed place, in any order"},
    {pattern::sequenced_visit, "sequenced_visit", true, list2,
     "visit the places in sequence: each one at least once after the previous one"},
    {pattern::ordered_visit, "ordered_visit", true, list2,
     "visit the places in order, never reaching a place before its predecessor"},
    {pattern::strictly_ordered_visit, "strictly_ordered_visit", true, list2,
     "ordered visit where each place is visited once (one visit) before the next one"},
    {pattern::patrolling, "patrolling", true, list1, "visit every listed place infinitely often"},
    {pattern::past_avoidance, "past_avoidance", true, pair2,
     "avoid the first place until the second one is reached"},
    {pattern::future_avoidance, "future_avoidance", true, pair2,
     "once the first place is reached, never visit the second one afterwards"},
    {pattern::global_avoidance, "global_avoidance", true, list1, "never visit any listed place"},
    {pattern::upper_restricted_avoidance, "upper_restricted_avoidance", true, counted,
     "visit the place on at most n separate visits"},
    {pattern::lower_restricted_avoidance, "lower_restricted_avoidance", true, counted,
     "visit the place on at least n separate visits"},
    {pattern::exact_restricted_avoidance, "exact_restricted_avoidance", true, counted,
     "visit the place on exactly n separate visits"},
    {pattern::delayed_reaction, "delayed_reaction", true, pair2,
     "whenever the first holds, the second must hold at some later point"},
    {pattern::prompt_reaction, "prompt_reaction", true, pair2,
     "whenever the first holds, the second must hold at the next step"},
    {pattern::bound_delay, "bound_delay", true, pair2,
     "the second holds at the next step exactly when the first holds now"},
    {pattern::wait, "wait", true, pair2, "stay at the first place until the second holds"},
    {pattern::fair_visit, "fair_visit", false, list2,
     "visit every place, none again before the next one in the cycle (Menghi et al.)"},
    {pattern::sequenced_patrolling, "sequenced_patrolling", false, list2,
     "repeat the sequenced visit of the places forever (Menghi et al.)"},
    {pattern::ordered_patrolling, "ordered_patrolling", false, list2,
     "patrol the places in order, never one before its predecessor (Menghi et al.)"},
    {pattern::strictly_ordered_patrolling, "strictly_ordered_patrolling", false, list2,
     "ordered patrolling with one visit per place per round (Menghi et al.)"},
    {pattern::fair_patrolling, "fair_patrolling", false, list2,
     "patrol every place infinitely often, none twice before the next one (Menghi et al.)"},
    {pattern::instantaneous_reaction, "instantaneous_reaction", false, pair2,
     "whenever the first holds, the second holds at the same step (Menghi et al.)"},
    {pattern::bound_reaction, "bound_reaction", false, pair2,
     "the second holds exactly when the first holds (Menghi et al.)"},
}};

constexpr std::array<pattern, num_patterns> all_patterns_array = [] {
  std::array<pattern, num_patterns> a{};
  for (std::size_t i = 0; i < num_patterns; ++i) a[i] = infos[i].p;
  return a;
}();

const pattern_info& info(pattern p) noexcept {
  return infos[static_cast<std::size_t>(p)];
}

// ---- the template tree -----------------------------------------------------------------------

// A node of a pattern's syntax tree, binary like LBT; leaves are proposition indices.
struct tnode;
using tree = std::shared_ptr<const tnode>;

struct tnode {
  op o;
  std::size_t prop = 0;  // for op::ap: index into the argument list
  tree l, r;
};

tree leaf(std::size_t i) {
  return std::make_shared<const tnode>(tnode{op::ap, i, {}, {}});
}

tree un(op o, tree a) {
  return std::make_shared<const tnode>(tnode{o, 0, std::move(a), {}});
}

tree bin(op o, tree a, tree b) {
  return std::make_shared<const tnode>(tnode{o, 0, std::move(a), std::move(b)});
}

tree Not(tree a) {
  return un(op::Not, std::move(a));
}

tree F(tree a) {
  return un(op::F, std::move(a));
}

tree G(tree a) {
  return un(op::G, std::move(a));
}

tree X(tree a) {
  return un(op::X, std::move(a));
}

tree U(tree a, tree b) {
  return bin(op::U, std::move(a), std::move(b));
}

tree W(tree a, tree b) {
  return bin(op::W, std::move(a), std::move(b));
}

tree M(tree a, tree b) {
  return bin(op::M, std::move(a), std::move(b));
}

tree And(tree a, tree b) {
  return bin(op::And, std::move(a), std::move(b));
}

tree Or(tree a, tree b) {
  return bin(op::Or, std::move(a), std::move(b));
}

tree Implies(tree a, tree b) {
  return bin(op::Implies, std::move(a), std::move(b));
}

tree Equiv(tree a, tree b) {
  return bin(op::Equiv, std::move(a), std::move(b));
}

// Right-nested conjunction `& t1 & t2 ... tk`, the dataset's way of writing a big AND.
tree chain_and(const std::vector<tree>& ts) {
  tree out = ts.back();
  for (std::size_t i = ts.size() - 1; i-- > 0;) out = And(ts[i], out);
  return out;
}

// F(p1 & F(p2 & ... F pk)).
tree sequence(std::size_t k) {
  tree out = F(leaf(k - 1));
  for (std::size_t i = k - 1; i-- > 0;) out = F(And(leaf(i), out));
  return out;
}

// (!p2 U p1), ..., (!pk U p(k-1)): the "not before its predecessor" chain.
std::vector<tree> order_chain(std::size_t k) {
  std::vector<tree> ts;
  for (std::size_t i = 0; i + 1 < k; ++i) ts.push_back(U(Not(leaf(i + 1)), leaf(i)));
  return ts;
}

// G(pi -> X(!pi W p(succ i))) for every i, cyclically: Menghi's fairness constraints.
std::vector<tree> fairness(std::size_t k) {
  std::vector<tree> ts;
  for (std::size_t i = 0; i < k; ++i) {
    ts.push_back(G(Implies(leaf(i), X(W(Not(leaf(i)), leaf((i + 1) % k))))));
  }
  return ts;
}

tree lower_restricted(std::size_t n) {
  tree out = F(leaf(0));
  for (std::size_t i = 1; i < n; ++i) {
    out = F(And(leaf(0), U(leaf(0), And(Not(leaf(0)), U(Not(leaf(0)), out)))));
  }
  return out;
}

tree exact_restricted(std::size_t n) {
  tree visits = leaf(0);
  for (std::size_t i = 1; i < n; ++i) visits = And(leaf(0), F(And(Not(leaf(0)), F(visits))));
  tree rest = Not(leaf(0));
  for (std::size_t i = 0; i < n; ++i) rest = Or(Not(leaf(0)), G(Or(leaf(0), G(rest))));
  return M(visits, rest);
}

tree build(pattern p, std::size_t k, std::size_t n) {
  auto each = [k](auto make) {
    std::vector<tree> ts;
    for (std::size_t i = 0; i < k; ++i) ts.push_back(make(leaf(i)));
    return ts;
  };
  auto concat = [](std::vector<tree> a, const std::vector<tree>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  const tree a = leaf(0);
  const tree b = leaf(1);
  switch (p) {
    case pattern::visit:
      return chain_and(each([](tree x) { return F(x); }));
    case pattern::sequenced_visit:
      return sequence(k);
    case pattern::ordered_visit:
      return chain_and(concat(order_chain(k), {F(leaf(k - 1))}));
    case pattern::strictly_ordered_visit: {
      std::vector<tree> strict;
      for (std::size_t i = 0; i + 1 < k; ++i) {
        strict.push_back(U(Not(leaf(i)), U(leaf(i), U(Not(leaf(i)), leaf(i + 1)))));
      }
      return And(build(pattern::ordered_visit, k, n), chain_and(strict));
    }
    case pattern::patrolling:
      return chain_and(each([](tree x) { return G(F(x)); }));
    case pattern::past_avoidance:
      return U(Not(a), b);
    case pattern::future_avoidance:
      return G(Implies(a, X(G(Not(b)))));
    case pattern::global_avoidance:
      return chain_and(each([](tree x) { return G(Not(x)); }));
    case pattern::upper_restricted_avoidance:
      return Not(lower_restricted(n + 1));
    case pattern::lower_restricted_avoidance:
      return lower_restricted(n);
    case pattern::exact_restricted_avoidance:
      return exact_restricted(n);
    case pattern::delayed_reaction:
      return G(Implies(a, F(b)));
    case pattern::prompt_reaction:
      return G(Implies(a, X(b)));
    case pattern::bound_delay:
      return G(Equiv(a, X(b)));
    case pattern::wait:
      return U(a, b);
    case pattern::fair_visit:
      return chain_and(concat(each([](tree x) { return F(x); }), fairness(k)));
    case pattern::sequenced_patrolling:
      return G(sequence(k));
    case pattern::ordered_patrolling: {
      std::vector<tree> ts{G(sequence(k))};
      ts = concat(std::move(ts), order_chain(k));
      for (std::size_t i = 0; i < k; ++i) {
        const std::size_t s = (i + 1) % k;
        ts.push_back(G(Implies(leaf(s), X(U(Not(leaf(s)), leaf(i))))));
      }
      return chain_and(ts);
    }
    case pattern::strictly_ordered_patrolling: {
      std::vector<tree> ts;
      for (std::size_t i = 0; i + 1 < k; ++i) {
        ts.push_back(G(Implies(leaf(i), X(U(Not(leaf(i)), leaf(i + 1))))));
      }
      return And(build(pattern::ordered_patrolling, k, n), chain_and(ts));
    }
    case pattern::fair_patrolling:
      return chain_and(concat(each([](tree x) { return G(F(x)); }), fairness(k)));
    case pattern::instantaneous_reaction:
      return G(Implies(a, b));
    case pattern::bound_reaction:
      return G(Equiv(a, b));
  }
  throw std::logic_error("unknown pattern");
}

// ---- rendering ---------------------------------------------------------------------------------

std::string quoted(std::string_view name) {
  std::string out = "\"";
  for (char c : name) {
    if (c == '"' || c == '\\')
      out += '\\';
    out += c;
  }
  out += '"';
  return out;
}

// Quoting follows the printers' rules (print.hh), so the readers accept every instance.
std::string lbt_prop(std::string_view name) {
  return is_bare_lbt_name(name) ? std::string(name) : quoted(name);
}

std::string infix_prop(std::string_view name) {
  return is_bare_infix_name(name) ? std::string(name) : quoted(name);
}

std::string_view lbt_token(op o) {
  switch (o) {
    case op::Not:
      return "!";
    case op::X:
      return "X";
    case op::F:
      return "F";
    case op::G:
      return "G";
    case op::U:
      return "U";
    case op::W:
      return "W";
    case op::M:
      return "M";
    case op::R:
      return "R";
    case op::And:
      return "&";
    case op::Or:
      return "|";
    case op::Implies:
      return "i";
    case op::Equiv:
      return "e";
    case op::Xor:
      return "^";
    case op::tt:
      return "t";
    case op::ff:
      return "f";
    default:
      return "?";
  }
}

void render_lbt(const tnode& t, const std::vector<std::string>& names, std::string& out) {
  if (!out.empty())
    out += ' ';
  if (t.o == op::ap) {
    out += names[t.prop];
    return;
  }
  out += lbt_token(t.o);
  if (t.l)
    render_lbt(*t.l, names, out);
  if (t.r)
    render_lbt(*t.r, names, out);
}

std::string_view infix_token(op o) {
  switch (o) {
    case op::And:
      return "&";
    case op::Or:
      return "|";
    case op::Implies:
      return "->";
    case op::Equiv:
      return "<->";
    case op::Xor:
      return "xor";
    default:
      return lbt_token(o);
  }
}

bool is_binary(op o) {
  return o != op::ap && o != op::Not && o != op::X && o != op::F && o != op::G;
}

void render_infix(const tnode& t, const std::vector<std::string>& names, std::string& out);

void render_operand(const tnode& t, op parent, const std::vector<std::string>& names,
                    std::string& out) {
  // Binary operands are parenthesized, except a chain of the same associative & or |.
  const bool same_chain = t.o == parent && (parent == op::And || parent == op::Or);
  const bool parens = is_binary(t.o) && !same_chain;
  if (parens)
    out += '(';
  render_infix(t, names, out);
  if (parens)
    out += ')';
}

void render_infix(const tnode& t, const std::vector<std::string>& names, std::string& out) {
  switch (t.o) {
    case op::ap:
      out += names[t.prop];
      return;
    case op::Not:
      out += '!';
      render_operand(*t.l, t.o, names, out);
      return;
    case op::X:
    case op::F:
    case op::G:
      out += infix_token(t.o);
      if (!is_binary(t.l->o))
        out += ' ';
      render_operand(*t.l, t.o, names, out);
      return;
    default:
      render_operand(*t.l, t.o, names, out);
      out += ' ';
      out += infix_token(t.o);
      out += ' ';
      render_operand(*t.r, t.o, names, out);
  }
}

formula to_formula(const tnode& t, std::span<const formula> props) {
  if (t.o == op::ap)
    return props[t.prop];
  if (!t.r)
    return formula::make(t.o, {to_formula(*t.l, props)});
  return formula::make(t.o, {to_formula(*t.l, props), to_formula(*t.r, props)});
}

// Validates and returns (number of leaves, n) for building.
std::pair<std::size_t, std::size_t> shape_of(pattern p, std::size_t num_props, int n) {
  if (auto why = check_arguments(p, num_props, n))
    throw std::invalid_argument(*why);
  return {num_props, info(p).ar.kind == arity_kind::counted ? static_cast<std::size_t>(n) : 0};
}

}  // namespace

std::span<const pattern> all_patterns() noexcept {
  return all_patterns_array;
}

std::string_view pattern_name(pattern p) noexcept {
  return info(p).name;
}

std::optional<pattern> pattern_from_name(std::string_view name) noexcept {
  for (const auto& i : infos) {
    if (i.name == name)
      return i.p;
  }
  return std::nullopt;
}

bool in_paper_dataset(pattern p) noexcept {
  return info(p).in_paper;
}

std::string_view pattern_description(pattern p) noexcept {
  return info(p).description;
}

pattern_arity arity(pattern p) noexcept {
  return info(p).ar;
}

std::optional<std::string> check_arguments(pattern p, std::size_t num_props, int n) {
  const auto ar = arity(p);
  const std::string name(pattern_name(p));
  if (ar.kind == arity_kind::counted) {
    if (num_props != 1)
      return name + " takes exactly one proposition";
    if (n < 1)
      return name + " needs a visit count n >= 1";
    return std::nullopt;
  }
  if (num_props < ar.min_props) {
    return name + " needs at least " + std::to_string(ar.min_props) + " proposition"
           + (ar.min_props == 1 ? "" : "s");
  }
  if (ar.max_props != 0 && num_props > ar.max_props) {
    return name + " takes exactly " + std::to_string(ar.max_props) + " propositions";
  }
  if (n != 0 && static_cast<std::size_t>(n) != num_props) {
    return name + ": n must equal the number of propositions";
  }
  return std::nullopt;
}

pattern_formula instantiate(pattern p, std::span<const std::string> props, int n) {
  const auto [k, count] = shape_of(p, props.size(), n);
  const tree t = build(p, k, count);
  std::vector<std::string> lbt_names, infix_names;
  std::vector<formula> aps;
  for (const auto& name : props) {
    if (name.empty())
      throw std::invalid_argument("empty proposition name");
    lbt_names.push_back(lbt_prop(name));
    infix_names.push_back(infix_prop(name));
    aps.push_back(formula::ap(name));
  }
  pattern_formula out;
  render_lbt(*t, lbt_names, out.lbt);
  render_infix(*t, infix_names, out.infix);
  out.f = to_formula(*t, aps);
  return out;
}

formula instantiate_formula(pattern p, std::span<const formula> props, int n) {
  const auto [k, count] = shape_of(p, props.size(), n);
  return to_formula(*build(p, k, count), props);
}

std::string placeholder(std::size_t i) {
  static constexpr std::string_view letters = "abcdhjklnopqrsyz";
  std::string out(1, letters[i % letters.size()]);
  if (i >= letters.size())
    out += std::to_string(i / letters.size());
  return out;
}

std::vector<catalogue_entry> catalogue(int max_n, bool include_menghi) {
  if (max_n < 1)
    throw std::invalid_argument("catalogue: max_n must be >= 1");
  std::vector<catalogue_entry> out;
  for (pattern p : all_patterns()) {
    if (!include_menghi && !in_paper_dataset(p))
      continue;
    const auto ar = arity(p);
    auto add = [&](int n, std::size_t k) {
      catalogue_entry e{p, n, {}, {}};
      for (std::size_t i = 0; i < k; ++i) e.props.push_back(placeholder(i));
      e.formula = instantiate(p, e.props, ar.kind == arity_kind::counted ? n : 0);
      out.push_back(std::move(e));
    };
    switch (ar.kind) {
      case arity_kind::pair:
        add(2, 2);
        break;
      case arity_kind::counted:
        for (int n = 1; n <= max_n; ++n) add(n, 1);
        break;
      case arity_kind::list:
        for (int n = static_cast<int>(ar.min_props); n <= max_n; ++n) {
          add(n, static_cast<std::size_t>(n));
        }
        break;
    }
  }
  return out;
}

}  // namespace lang2ltl::ltl
