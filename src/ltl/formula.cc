// SPDX-License-Identifier: MIT
#include "lang2ltl/ltl/formula.hh"

#include <algorithm>
#include <deque>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace lang2ltl::ltl {

struct node {
  op kind;
  std::uint32_t id;
  std::string name;
  std::vector<formula> children;
  std::vector<formula> aps;
  std::size_t length;
  std::size_t depth;
  bool boolean;
  bool no_x;
  bool safety;
  bool guarantee;
  bool nnf;
  bool eventual;
  bool universal;
};

struct detail_access {
  static formula wrap(const node* n) noexcept { return formula(n); }
};

namespace {

constexpr std::size_t saturate = std::numeric_limits<std::size_t>::max() / 4;

std::size_t add_sat(std::size_t a, std::size_t b) { return std::min(saturate, a + b); }

bool is_temporal(op o) {
  switch (o) {
    case op::X:
    case op::F:
    case op::G:
    case op::U:
    case op::R:
    case op::W:
    case op::M:
      return true;
    default:
      return false;
  }
}

std::vector<formula> merge_aps(const std::vector<formula>& children) {
  std::vector<formula> out;
  for (const auto& c : children) {
    auto cs = c.atomic_propositions();
    out.insert(out.end(), cs.begin(), cs.end());
  }
  std::sort(out.begin(), out.end(),
            [](formula a, formula b) { return a.ap_name() < b.ap_name(); });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Syntactic pure eventuality / universality (Etessami-Holzmann, as Spot's is_eventual and
// is_universal): eventual formulas are closed under adding a prefix to the word, universal
// ones under removing one.
void compute_eventual_universal(node& n) {
  const auto& ch = n.children;
  auto all = [&](auto pred) { return std::all_of(ch.begin(), ch.end(), pred); };
  auto ev = [](formula c) { return c.is_eventual(); };
  auto un = [](formula c) { return c.is_universal(); };
  switch (n.kind) {
    case op::ff:
    case op::tt:
      n.eventual = n.universal = true;
      break;
    case op::ap:
      n.eventual = n.universal = false;
      break;
    case op::Not:
      n.eventual = ch[0].is_universal();
      n.universal = ch[0].is_eventual();
      break;
    case op::X:
    case op::And:
    case op::Or:
      n.eventual = all(ev);
      n.universal = all(un);
      break;
    case op::F:
      n.eventual = true;
      n.universal = ch[0].is_universal();
      break;
    case op::G:
      n.eventual = ch[0].is_eventual();
      n.universal = true;
      break;
    case op::U:  // f U e = e, and a universal right side keeps it universal
      n.eventual = ch[1].is_eventual();
      n.universal = ch[1].is_universal();
      break;
    case op::M:  // g U (f & g)
      n.eventual = all(ev);
      n.universal = all(un);
      break;
    case op::W:  // (f U g) | G f
      n.eventual = all(ev);
      n.universal = ch[1].is_universal();
      break;
    case op::R:  // f R u = u
      n.eventual = all(ev);
      n.universal = ch[1].is_universal();
      break;
    case op::Implies:
      n.eventual = ch[0].is_universal() && ch[1].is_eventual();
      n.universal = ch[0].is_eventual() && ch[1].is_universal();
      break;
    case op::Xor:
    case op::Equiv:
      n.eventual = n.universal = false;
      break;
  }
}

// Computes the cached properties of a node whose kind, name and children are set.
void compute_properties(node& n) {
  const auto& ch = n.children;
  auto all = [&](auto pred) { return std::all_of(ch.begin(), ch.end(), pred); };
  n.length = 1;
  n.depth = 1;
  for (const auto& c : ch) {
    n.length = add_sat(n.length, c.length());
    n.depth = std::max(n.depth, c.depth() + 1);
  }
  if ((n.kind == op::And || n.kind == op::Or) && ch.size() > 2) {
    n.length = add_sat(n.length, ch.size() - 2);  // n-ary counts as n-1 binary nodes
  }
  n.boolean = !is_temporal(n.kind) && all([](formula c) { return c.is_boolean(); });
  n.no_x = n.kind != op::X && all([](formula c) { return c.is_syntactic_stutter_invariant(); });
  auto safe = [](formula c) { return c.is_syntactic_safety(); };
  auto guar = [](formula c) { return c.is_syntactic_guarantee(); };
  auto both = [&](formula c) { return safe(c) && guar(c); };
  switch (n.kind) {
    case op::ff:
    case op::tt:
    case op::ap:
      n.safety = n.guarantee = true;
      break;
    case op::Not:
      n.safety = guar(ch[0]);
      n.guarantee = safe(ch[0]);
      break;
    case op::And:
    case op::Or:
      n.safety = all(safe);
      n.guarantee = all(guar);
      break;
    case op::X:
      n.safety = safe(ch[0]);
      n.guarantee = guar(ch[0]);
      break;
    case op::F:
      n.safety = false;
      n.guarantee = guar(ch[0]);
      break;
    case op::G:
      n.safety = safe(ch[0]);
      n.guarantee = false;
      break;
    case op::U:
    case op::M:
      n.safety = false;
      n.guarantee = guar(ch[0]) && guar(ch[1]);
      break;
    case op::R:
    case op::W:
      n.safety = safe(ch[0]) && safe(ch[1]);
      n.guarantee = false;
      break;
    case op::Implies:
      n.safety = guar(ch[0]) && safe(ch[1]);
      n.guarantee = safe(ch[0]) && guar(ch[1]);
      break;
    case op::Xor:
    case op::Equiv:
      n.safety = n.guarantee = all(both);
      break;
  }
  if (n.boolean) n.safety = n.guarantee = true;
  switch (n.kind) {
    case op::Not:
      n.nnf = ch[0].is_ap();
      break;
    case op::Xor:
    case op::Implies:
    case op::Equiv:
      n.nnf = false;
      break;
    default:
      n.nnf = all([](formula c) { return c.is_nnf(); });
  }
  compute_eventual_universal(n);
  if (n.kind == op::ap) {
    n.aps.push_back(detail_access::wrap(&n));
  } else {
    n.aps = merge_aps(ch);
  }
}

class intern_table {
 public:
  intern_table() {
    ff_ = intern(op::ff, {}, {});
    tt_ = intern(op::tt, {}, {});
  }

  const node* intern(op kind, std::string_view name, std::vector<formula> children) {
    std::string key;
    key.reserve(1 + name.size() + 4 * children.size());
    key.push_back(static_cast<char>(kind));
    for (const auto& c : children) {
      const std::uint32_t id = c.id();
      key.append(reinterpret_cast<const char*>(&id), sizeof id);
    }
    key.append(name);
    std::lock_guard lock(mutex_);
    if (auto it = index_.find(key); it != index_.end()) return it->second;
    if (nodes_.size() >= std::numeric_limits<std::uint32_t>::max()) {
      throw std::length_error("too many distinct formulas");
    }
    node& n = nodes_.emplace_back();
    n.kind = kind;
    n.id = static_cast<std::uint32_t>(nodes_.size() - 1);
    n.name = std::string(name);
    n.children = std::move(children);
    compute_properties(n);
    index_.emplace(std::move(key), &n);
    return &n;
  }

  const node* ff() const { return ff_; }
  const node* tt() const { return tt_; }

  std::size_t size() {
    std::lock_guard lock(mutex_);
    return nodes_.size();
  }

 private:
  std::mutex mutex_;
  std::deque<node> nodes_;
  std::unordered_map<std::string, const node*> index_;
  const node* ff_ = nullptr;
  const node* tt_ = nullptr;
};

intern_table& table() {
  // Intentionally never destroyed: handles may outlive static destructors.
  static intern_table* t = new intern_table;
  return *t;
}

formula make_node(op kind, std::vector<formula> children) {
  return detail_access::wrap(table().intern(kind, {}, std::move(children)));
}

bool less_structural(formula a, formula b) { return structural_compare(a, b) < 0; }

formula make_nary(op kind, std::vector<formula> fs) {
  const op absorbing = kind == op::And ? op::ff : op::tt;
  const op neutral = kind == op::And ? op::tt : op::ff;
  std::vector<formula> flat;
  flat.reserve(fs.size());
  for (const auto& f : fs) {
    if (f.kind() == absorbing) return f;
    if (f.kind() == neutral) continue;
    if (f.kind() == kind) {
      auto cs = f.children();
      flat.insert(flat.end(), cs.begin(), cs.end());
    } else {
      flat.push_back(f);
    }
  }
  std::sort(flat.begin(), flat.end(), less_structural);
  flat.erase(std::unique(flat.begin(), flat.end()), flat.end());
  if (flat.empty()) return kind == op::And ? formula::tt() : formula::ff();
  if (flat.size() == 1) return flat.front();
  return make_node(kind, std::move(flat));
}

}  // namespace

std::string_view op_name(op o) noexcept {
  switch (o) {
    case op::ff: return "false";
    case op::tt: return "true";
    case op::ap: return "proposition";
    case op::Not: return "!";
    case op::X: return "X";
    case op::F: return "F";
    case op::G: return "G";
    case op::Xor: return "xor";
    case op::Implies: return "->";
    case op::Equiv: return "<->";
    case op::U: return "U";
    case op::R: return "R";
    case op::W: return "W";
    case op::M: return "M";
    case op::And: return "&";
    case op::Or: return "|";
  }
  return "?";
}

formula::formula() noexcept : n_(table().ff()) {}

formula formula::tt() { return formula(table().tt()); }
formula formula::ff() { return formula(table().ff()); }
formula formula::constant(bool value) { return value ? tt() : ff(); }

formula formula::ap(std::string_view name) {
  if (name.empty()) throw std::invalid_argument("empty atomic proposition name");
  return formula(table().intern(op::ap, name, {}));
}

formula formula::Not(formula f) {
  if (f.is_tt()) return ff();
  if (f.is_ff()) return tt();
  if (f.is(op::Not)) return f[0];
  return make_node(op::Not, {f});
}

formula formula::X(formula f) {
  if (f.is_constant()) return f;
  return make_node(op::X, {f});
}

formula formula::F(formula f) {
  if (f.is_constant() || f.is(op::F)) return f;
  return make_node(op::F, {f});
}

formula formula::G(formula f) {
  if (f.is_constant() || f.is(op::G)) return f;
  return make_node(op::G, {f});
}

formula formula::U(formula f, formula g) {
  if (g.is_constant() || f.is_ff() || f == g) return g;
  if (f.is_tt()) return F(g);
  return make_node(op::U, {f, g});
}

formula formula::W(formula f, formula g) {
  if (g.is_tt() || f.is_ff() || f == g) return g;
  if (f.is_tt()) return tt();
  if (g.is_ff()) return G(f);
  return make_node(op::W, {f, g});
}

formula formula::R(formula f, formula g) {
  if (g.is_constant() || f.is_tt() || f == g) return g;
  if (f.is_ff()) return G(g);
  return make_node(op::R, {f, g});
}

formula formula::M(formula f, formula g) {
  if (g.is_ff() || f.is_tt() || f == g) return g;
  if (f.is_ff()) return ff();
  if (g.is_tt()) return F(f);
  return make_node(op::M, {f, g});
}

formula formula::Xor(formula f, formula g) {
  if (f == g) return ff();
  if (f.is_ff()) return g;
  if (g.is_ff()) return f;
  if (f.is_tt()) return Not(g);
  if (g.is_tt()) return Not(f);
  if (less_structural(g, f)) std::swap(f, g);
  return make_node(op::Xor, {f, g});
}

formula formula::Equiv(formula f, formula g) {
  if (f == g) return tt();
  if (f.is_tt()) return g;
  if (g.is_tt()) return f;
  if (f.is_ff()) return Not(g);
  if (g.is_ff()) return Not(f);
  if (less_structural(g, f)) std::swap(f, g);
  return make_node(op::Equiv, {f, g});
}

formula formula::Implies(formula f, formula g) {
  if (f.is_tt()) return g;
  if (f.is_ff() || g.is_tt() || f == g) return tt();
  if (g.is_ff()) return Not(f);
  return make_node(op::Implies, {f, g});
}

formula formula::And(std::vector<formula> fs) { return make_nary(op::And, std::move(fs)); }
formula formula::Or(std::vector<formula> fs) { return make_nary(op::Or, std::move(fs)); }

formula formula::make(op o, std::vector<formula> c) {
  auto need = [&](std::size_t n) {
    if (c.size() != n) {
      throw std::invalid_argument(std::string("operator ") + std::string(op_name(o)) +
                                  " expects " + std::to_string(n) + " operands");
    }
  };
  switch (o) {
    case op::ff: need(0); return ff();
    case op::tt: need(0); return tt();
    case op::ap: throw std::invalid_argument("use formula::ap to build a proposition");
    case op::Not: need(1); return Not(c[0]);
    case op::X: need(1); return X(c[0]);
    case op::F: need(1); return F(c[0]);
    case op::G: need(1); return G(c[0]);
    case op::Xor: need(2); return Xor(c[0], c[1]);
    case op::Implies: need(2); return Implies(c[0], c[1]);
    case op::Equiv: need(2); return Equiv(c[0], c[1]);
    case op::U: need(2); return U(c[0], c[1]);
    case op::R: need(2); return R(c[0], c[1]);
    case op::W: need(2); return W(c[0], c[1]);
    case op::M: need(2); return M(c[0], c[1]);
    case op::And: return And(std::move(c));
    case op::Or: return Or(std::move(c));
  }
  throw std::invalid_argument("unknown operator");
}

op formula::kind() const noexcept { return n_->kind; }
std::uint32_t formula::id() const noexcept { return n_->id; }
std::size_t formula::num_children() const noexcept { return n_->children.size(); }
formula formula::operator[](std::size_t i) const noexcept { return n_->children[i]; }
std::span<const formula> formula::children() const noexcept { return n_->children; }
const std::string& formula::ap_name() const noexcept { return n_->name; }
std::size_t formula::length() const noexcept { return n_->length; }
std::size_t formula::depth() const noexcept { return n_->depth; }
std::span<const formula> formula::atomic_propositions() const noexcept { return n_->aps; }
bool formula::is_boolean() const noexcept { return n_->boolean; }
bool formula::is_syntactic_stutter_invariant() const noexcept { return n_->no_x; }
bool formula::is_syntactic_safety() const noexcept { return n_->safety; }
bool formula::is_syntactic_guarantee() const noexcept { return n_->guarantee; }
bool formula::is_nnf() const noexcept { return n_->nnf; }
bool formula::is_eventual() const noexcept { return n_->eventual; }
bool formula::is_universal() const noexcept { return n_->universal; }

int structural_compare(formula a, formula b) noexcept {
  // Iterative, so that deep formulas cannot overflow the stack.
  std::vector<std::pair<formula, formula>> todo{{a, b}};
  while (!todo.empty()) {
    auto [x, y] = todo.back();
    todo.pop_back();
    if (x == y) continue;
    const int rx = x.is_boolean() ? 0 : 1;
    const int ry = y.is_boolean() ? 0 : 1;
    if (rx != ry) return rx < ry ? -1 : 1;
    if (x.kind() != y.kind()) return x.kind() < y.kind() ? -1 : 1;
    if (x.is_ap()) {
      const int c = x.ap_name().compare(y.ap_name());
      return c < 0 ? -1 : 1;  // distinct nodes of kind ap have distinct names
    }
    const auto xs = x.children();
    const auto ys = y.children();
    if (xs.size() != ys.size()) return xs.size() < ys.size() ? -1 : 1;
    // Compare children left to right: push in reverse so the first is examined first.
    for (std::size_t i = xs.size(); i-- > 0;) todo.emplace_back(xs[i], ys[i]);
  }
  return 0;
}

std::size_t num_interned_formulas() { return table().size(); }

}  // namespace lang2ltl::ltl
