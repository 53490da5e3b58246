// SPDX-License-Identifier: MIT
// LTL -> TGBA by tableau expansion of the NNF (Couvreur FM'99 style), then post-processing.
//
// A state is a set of NNF obligations (their conjunction). Its expansion is a list of terms
// (cube, next obligations, postponed eventualities): the product over its obligations of
// the per-formula expansions. An edge carries the mark of eventuality u unless its term
// postpones u (takes the branch that keeps u pending). Unlisted eventualities are marked.
#include "lang2ltl/automata/translate.hh"

#include <algorithm>
#include <array>
#include <bit>
#include <map>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "lang2ltl/automata/scc.hh"
#include "lang2ltl/core/error.hh"
#include "lang2ltl/ltl/simplify.hh"

namespace lang2ltl::automata {

using ltl::formula;
using ltl::op;

namespace {

// ---- negation normal form --------------------------------------------------------------

class nnf_builder {
 public:
  formula pos(formula f) { return get(f, false); }
  formula neg(formula f) { return get(f, true); }

 private:
  formula get(formula f, bool negated) {
    auto& memo = negated ? neg_ : pos_;
    if (auto it = memo.find(f.id()); it != memo.end()) return it->second;
    formula r = build(f, negated);
    memo.emplace(f.id(), r);
    return r;
  }

  formula build(formula f, bool n) {
    switch (f.kind()) {
      case op::ff: return formula::constant(n);
      case op::tt: return formula::constant(!n);
      case op::ap: return n ? formula::Not(f) : f;
      case op::Not: return get(f[0], !n);
      case op::X: return formula::X(get(f[0], n));
      case op::F: return n ? formula::G(get(f[0], true)) : formula::F(get(f[0], false));
      case op::G: return n ? formula::F(get(f[0], true)) : formula::G(get(f[0], false));
      case op::U:
        return n ? formula::R(get(f[0], true), get(f[1], true))
                 : formula::U(get(f[0], false), get(f[1], false));
      case op::R:
        return n ? formula::U(get(f[0], true), get(f[1], true))
                 : formula::R(get(f[0], false), get(f[1], false));
      case op::W:
        return n ? formula::M(get(f[0], true), get(f[1], true))
                 : formula::W(get(f[0], false), get(f[1], false));
      case op::M:
        return n ? formula::W(get(f[0], true), get(f[1], true))
                 : formula::M(get(f[0], false), get(f[1], false));
      case op::Implies:  // a -> b = !a | b
        return n ? formula::And(get(f[0], false), get(f[1], true))
                 : formula::Or(get(f[0], true), get(f[1], false));
      case op::Xor:
      case op::Equiv: {
        // a <-> b = (a & b) | (!a & !b); a xor b = (a & !b) | (!a & b)
        const bool equiv = (f.kind() == op::Equiv) != n;
        formula a = get(f[0], false), na = get(f[0], true);
        formula b = get(f[1], false), nb = get(f[1], true);
        return equiv ? formula::Or(formula::And(a, b), formula::And(na, nb))
                     : formula::Or(formula::And(a, nb), formula::And(na, b));
      }
      case op::And:
      case op::Or: {
        std::vector<formula> cs;
        cs.reserve(f.num_children());
        for (formula c : f.children()) cs.push_back(get(c, n));
        return (f.kind() == op::And) != n ? formula::And(std::move(cs))
                                          : formula::Or(std::move(cs));
      }
    }
    return f;
  }

  std::unordered_map<std::uint32_t, formula> pos_, neg_;
};

// ---- expansion terms -------------------------------------------------------------------

using obligations = std::vector<formula>;  // sorted by id, distinct

struct term {
  cube c;
  obligations next;
  std::uint64_t postponed = 0;
};
using terms = std::vector<term>;

bool cube_implies(const cube& a, const cube& b) {
  return (b.pos & ~a.pos) == 0 && (b.neg & ~a.neg) == 0;
}

bool is_subset(const obligations& small, const obligations& big) {
  return std::includes(big.begin(), big.end(), small.begin(), small.end());
}

void add_obligation(obligations& v, formula f) {
  if (f.is(op::And)) {
    for (formula c : f.children()) add_obligation(v, c);
    return;
  }
  if (f.is_tt()) return;
  v.push_back(f);
}

void normalize(obligations& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// Cubes differing only in the polarity of one proposition: returns the merged cube.
bool merge_cubes(const cube& a, const cube& b, cube& out) {
  const letter dp = a.pos ^ b.pos, dn = a.neg ^ b.neg;
  if (dp == 0 || dp != dn || (dp & (dp - 1)) != 0) return false;
  if ((a.pos & dp) == (b.pos & dp)) return false;  // same polarity twice cannot happen
  out.pos = a.pos & ~dp;
  out.neg = a.neg & ~dp;
  return true;
}

// Terms that may merge: the same obligations and postponed eventualities.
struct term_key_hash {
  std::size_t operator()(const term* t) const noexcept {
    std::size_t h = 0x9e3779b97f4a7c15ull ^ t->postponed;
    for (formula f : t->next) h = (h ^ f.id()) * 0x100000001b3ull;
    return h;
  }
};
struct term_key_equal {
  bool operator()(const term* a, const term* b) const noexcept {
    return a->postponed == b->postponed && a->next == b->next;
  }
};

// Among the terms `group` (indices in order): repeatedly takes the first pair (i, j), i < j,
// with the same obligations and postponed eventualities whose cubes are equal or differ in
// one literal's polarity, keeps the merged cube at i and drops j, until no pair merges. Marks
// the dropped terms dead.
void merge_group(terms& ts, std::vector<std::size_t>& group, std::vector<bool>& dead) {
  const term_key_equal same_key;
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t x = 0; x < group.size() && !changed; ++x) {
      for (std::size_t y = x + 1; y < group.size(); ++y) {
        term& a = ts[group[x]];
        const term& b = ts[group[y]];
        if (!same_key(&a, &b)) continue;
        cube m;
        if (a.c == b.c || merge_cubes(a.c, b.c, m)) {
          if (!(a.c == b.c)) a.c = m;
          dead[group[y]] = true;
          group.erase(group.begin() + static_cast<std::ptrdiff_t>(y));
          changed = true;
          break;
        }
      }
    }
  }
}

// Removes the terms marked dead, keeping the others in order.
void erase_dead(terms& ts, const std::vector<bool>& dead) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (dead[i]) continue;
    if (i != k) ts[k] = std::move(ts[i]);
    ++k;
  }
  ts.resize(k);
}

void prune(terms& ts, bool subsumption) {
  // Exact duplicates and single-literal merges first (only terms with the same obligations
  // and postponed eventualities merge, so many terms are split into such groups, each merged
  // on its own: the same result as one scan, without its cubic cost), then subsumption.
  std::vector<bool> dead(ts.size(), false);
  if (ts.size() >= 2 && ts.size() <= 32) {
    // Few terms: one scan over all of them is cheaper than grouping.
    std::vector<std::size_t> all(ts.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    merge_group(ts, all, dead);
  } else if (ts.size() > 32) {
    std::unordered_map<const term*, std::size_t, term_key_hash, term_key_equal> group_of;
    std::vector<std::vector<std::size_t>> groups;
    group_of.reserve(ts.size());
    for (std::size_t i = 0; i < ts.size(); ++i) {
      auto [it, inserted] = group_of.try_emplace(&ts[i], groups.size());
      if (inserted) groups.emplace_back();
      groups[it->second].push_back(i);
    }
    for (auto& g : groups) {
      if (g.size() >= 2) merge_group(ts, g, dead);
    }
  }
  erase_dead(ts, dead);
  if (!subsumption || ts.size() < 2) return;
  dead.assign(ts.size(), false);
  for (std::size_t i = 0; i < ts.size(); ++i) {
    for (std::size_t j = 0; j < ts.size(); ++j) {
      if (i == j || dead[j]) continue;
      // j subsumes i: weaker label, fewer obligations, fewer postponed eventualities.
      if (cube_implies(ts[i].c, ts[j].c) && is_subset(ts[j].next, ts[i].next)
          && (ts[j].postponed & ~ts[i].postponed) == 0) {
        dead[i] = true;
        break;
      }
    }
  }
  erase_dead(ts, dead);
}

terms product(const terms& a, const terms& b, bool subsumption) {
  terms out;
  out.reserve(a.size() * b.size());
  for (const term& x : a) {
    for (const term& y : b) {
      cube c{x.c.pos | y.c.pos, x.c.neg | y.c.neg};
      if (c.pos & c.neg) continue;
      term t;
      t.c = c;
      t.next.reserve(x.next.size() + y.next.size());
      std::set_union(x.next.begin(), x.next.end(), y.next.begin(), y.next.end(),
                     std::back_inserter(t.next));
      t.postponed = x.postponed | y.postponed;
      out.push_back(std::move(t));
    }
  }
  prune(out, subsumption);
  return out;
}

struct obligations_hash {
  std::size_t operator()(const obligations& v) const noexcept {
    std::size_t h = 0x9e3779b97f4a7c15ull;
    for (formula f : v) h = (h ^ f.id()) * 0x100000001b3ull;
    return h;
  }
};

// ---- the translator --------------------------------------------------------------------

class translator {
 public:
  // `aps`: the automaton's propositions (f's, or more), sorted by name.
  translator(formula f, std::span<const formula> aps, const translate_options& o) : opt_(o) {
    root_ = nnf_.pos(f);
    if (aps.size() > 64) report_limit_error("more than 64 atomic propositions");
    aps_.assign(aps.begin(), aps.end());
    for (std::size_t i = 0; i < aps_.size(); ++i) ap_bit_[aps_[i].id()] = static_cast<unsigned>(i);
  }

  tgba run() {
    struct raw_edge {
      std::uint32_t src, dst;
      cube c;
      std::uint64_t postponed;
    };
    std::vector<raw_edge> edges;
    obligations init;
    add_obligation(init, root_);
    normalize(init);
    if (root_.is_ff()) {
      tgba empty(aps_, 0);
      empty.add_state();
      return empty;
    }
    state_of(init);
    for (std::uint32_t s = 0; s < states_.size(); ++s) {
      terms ts{term{}};
      for (formula f : states_[s]) {
        ts = product(ts, expand(f), opt_.prune_subsumed);
        if (ts.empty()) break;
      }
      for (term& t : ts) {
        if (!simplify_next(t.next)) continue;
        const std::uint32_t d = state_of(t.next);
        edges.push_back({s, d, t.c, t.postponed});
      }
    }
    // Eventualities never postponed are on every edge: drop them; compact the rest.
    std::uint64_t used = 0;
    for (const auto& e : edges) used |= e.postponed;
    const unsigned k = static_cast<unsigned>(std::popcount(used));
    if (k > 32) report_limit_error("more than 32 acceptance sets");
    std::vector<unsigned> slot(64, 0);
    unsigned next_slot = 0;
    for (unsigned b = 0; b < 64; ++b) {
      if (used >> b & 1) slot[b] = next_slot++;
    }
    tgba a(aps_, k);
    for (std::size_t s = 0; s < states_.size(); ++s) {
      a.add_state();
      // A short tag (no allocation): replaced by the obligations once post-processing has
      // decided which states survive.
      if (opt_.name_states) a.set_state_name(static_cast<std::uint32_t>(s), std::to_string(s));
    }
    a.set_initial(0);
    const std::uint64_t all = used;
    for (const auto& e : edges) {
      std::uint64_t m64 = all & ~e.postponed;
      mark_set m = 0;
      while (m64) {
        const unsigned b = static_cast<unsigned>(std::countr_zero(m64));
        m64 &= m64 - 1;
        m |= mark_set{1} << slot[b];
      }
      a.add_edge(e.src, e.dst, e.c, m);
    }
    return a;
  }

 private:
  std::uint32_t state_of(const obligations& v) {
    auto [it, inserted] = index_.try_emplace(v, static_cast<std::uint32_t>(states_.size()));
    if (inserted) {
      if (states_.size() >= opt_.max_states) {
        report_limit_error("automaton exceeds " + std::to_string(opt_.max_states) + " states");
      }
      states_.push_back(v);
    }
    return it->second;
  }

  std::uint64_t eventuality_bit(formula f) {
    auto [it, inserted] = ev_bit_.try_emplace(f.id(), num_ev_);
    if (inserted) {
      if (num_ev_ >= 64) report_limit_error("more than 64 eventualities");
      ++num_ev_;
    }
    return std::uint64_t{1} << it->second;
  }

  static terms next_term(formula f, std::uint64_t postponed = 0) {
    term t;
    add_obligation(t.next, f);
    normalize(t.next);
    t.postponed = postponed;
    return {std::move(t)};
  }

  static terms unite(terms a, const terms& b, bool subsumption) {
    a.insert(a.end(), b.begin(), b.end());
    prune(a, subsumption);
    return a;
  }

  const terms& expand(formula f) {
    if (auto it = exp_.find(f.id()); it != exp_.end()) return it->second;
    terms r = build_expansion(f);
    return exp_.emplace(f.id(), std::move(r)).first->second;
  }

  terms build_expansion(formula f) {
    const bool sub = opt_.prune_subsumed;
    switch (f.kind()) {
      case op::ff: return {};
      case op::tt: return {term{}};
      case op::ap: {
        term t;
        t.c.pos = letter{1} << ap_bit_.at(f.id());
        return {t};
      }
      case op::Not: {
        term t;
        t.c.neg = letter{1} << ap_bit_.at(f[0].id());
        return {t};
      }
      case op::And: {
        terms ts{term{}};
        for (formula c : f.children()) {
          ts = product(ts, expand(c), sub);
          if (ts.empty()) break;
        }
        return ts;
      }
      case op::Or: {
        terms ts;
        for (formula c : f.children()) {
          const terms& e = expand(c);
          ts.insert(ts.end(), e.begin(), e.end());
        }
        prune(ts, sub);
        return ts;
      }
      case op::X: return next_term(f[0]);
      case op::F: return unite(expand(f[0]), next_term(f, eventuality_bit(f)), sub);
      case op::G: return product(expand(f[0]), next_term(f), sub);
      case op::U:
        return unite(expand(f[1]), product(expand(f[0]), next_term(f, eventuality_bit(f)), sub),
                     sub);
      case op::W: return unite(expand(f[1]), product(expand(f[0]), next_term(f), sub), sub);
      case op::R: return product(expand(f[1]), unite(expand(f[0]), next_term(f), sub), sub);
      case op::M:
        return product(expand(f[1]), unite(expand(f[0]), next_term(f, eventuality_bit(f)), sub),
                       sub);
      default: break;
    }
    throw std::logic_error("translate: formula not in negation normal form");
  }

  // The obligations a formula re-expands at every step it is present (so they may be dropped
  // from a successor set that contains it).
  const std::vector<std::uint32_t>& implied(formula f) {
    if (auto it = implied_.find(f.id()); it != implied_.end()) return it->second;
    std::vector<std::uint32_t> r;
    auto add = [&](formula g) {
      r.push_back(g.id());
      const auto& sub = implied(g);
      r.insert(r.end(), sub.begin(), sub.end());
    };
    switch (f.kind()) {
      case op::G: add(f[0]); break;
      case op::R:
      case op::M: add(f[1]); break;
      case op::And:
        for (formula c : f.children()) add(c);
        break;
      default: break;
    }
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    return implied_.emplace(f.id(), std::move(r)).first->second;
  }

  // Returns false when the successor set is unsatisfiable.
  bool simplify_next(obligations& n) {
    for (formula f : n) {
      if (f.is_ff()) return false;
    }
    if (!opt_.simplify_successors || n.size() < 2) return true;
    auto contains = [&](formula g) { return std::binary_search(n.begin(), n.end(), g); };
    std::vector<bool> drop(n.size(), false);
    imp_scratch_.clear();
    for (formula g : n) imp_scratch_.push_back(&implied(g));
    for (std::size_t i = 0; i < n.size(); ++i) {
      const formula f = n[i];
      if ((f.is(op::U) || f.is(op::W)) && contains(f[1])) drop[i] = true;
      if (f.is(op::F) && contains(f[0])) drop[i] = true;
      const std::uint32_t id = f.id();
      for (std::size_t j = 0; j < n.size() && !drop[i]; ++j) {
        if (i == j || imp_scratch_[j]->empty()) continue;
        if (std::binary_search(imp_scratch_[j]->begin(), imp_scratch_[j]->end(), id)) drop[i] = true;
      }
    }
    std::size_t k = 0;
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!drop[i]) n[k++] = n[i];
    }
    n.resize(k);
    return true;
  }

 public:
  /// Replaces the tags set by run() with the obligations of the raw states.
  void name_states(tgba& a) const {
    for (std::uint32_t q = 0; q < a.num_states(); ++q) {
      const std::string& tag = a.state_name(q);
      if (tag.empty()) continue;
      a.set_state_name(q, describe(states_[std::stoul(tag)]));
    }
  }

 private:
  std::string describe(const obligations& v) const {
    if (v.empty()) return "t";
    std::string s;
    for (formula f : v) {
      if (!s.empty()) s += " & ";
      s += to_text(f);
    }
    return s;
  }

  // A small infix printer for state names (the ltl stage's printer is not a dependency here).
  static std::string to_text(formula f) {
    auto paren = [](formula g) {
      std::string s = to_text(g);
      return (g.num_children() >= 2) ? "(" + s + ")" : s;
    };
    switch (f.kind()) {
      case op::ff: return "0";
      case op::tt: return "1";
      case op::ap: return f.ap_name();
      case op::Not: return "!" + paren(f[0]);
      case op::X: return "X" + paren(f[0]);
      case op::F: return "F" + paren(f[0]);
      case op::G: return "G" + paren(f[0]);
      case op::And:
      case op::Or: {
        std::string s;
        for (formula c : f.children()) {
          if (!s.empty()) s += f.is(op::And) ? " & " : " | ";
          s += paren(c);
        }
        return s;
      }
      default:
        if (f.num_children() == 2) {
          return paren(f[0]) + " " + std::string(ltl::op_name(f.kind())) + " " + paren(f[1]);
        }
        return "?";
    }
  }

  const translate_options& opt_;
  nnf_builder nnf_;
  formula root_;
  std::vector<formula> aps_;
  std::unordered_map<std::uint32_t, unsigned> ap_bit_;
  std::unordered_map<std::uint32_t, unsigned> ev_bit_;
  unsigned num_ev_ = 0;
  std::unordered_map<std::uint32_t, terms> exp_;
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> implied_;
  std::vector<const std::vector<std::uint32_t>*> imp_scratch_;
  std::vector<obligations> states_;
  std::unordered_map<obligations, std::uint32_t, obligations_hash> index_;
};

// ---- post-processing -------------------------------------------------------------------

// Copies `a` keeping the states with keep[q], renumbered; edges to dropped states vanish.
tgba restrict_states(const tgba& a, const std::vector<bool>& keep) {
  std::vector<std::uint32_t> map(a.num_states(), UINT32_MAX);
  tgba r(std::vector<formula>(a.aps().begin(), a.aps().end()), a.num_acceptance_sets());
  if (!keep[a.initial()]) {
    r.add_state();  // empty language: one state, no edge
    return r;
  }
  // Initial state first, then the others in order.
  map[a.initial()] = r.add_state();
  r.set_state_name(0, a.state_name(a.initial()));
  for (std::uint32_t q = 0; q < a.num_states(); ++q) {
    if (keep[q] && map[q] == UINT32_MAX) {
      map[q] = r.add_state();
      r.set_state_name(map[q], a.state_name(q));
    }
  }
  for (std::uint32_t q = 0; q < a.num_states(); ++q) {
    if (!keep[q]) continue;
    for (const edge& e : a.out(q)) {
      if (keep[e.dst]) r.add_edge(map[q], map[e.dst], e.label, e.marks);
    }
  }
  r.set_initial(0);
  return r;
}

tgba trim(const tgba& a) {
  const scc_info si = compute_sccs(a);
  std::vector<bool> keep(a.num_states(), false);
  for (std::uint32_t q = 0; q < a.num_states(); ++q) {
    keep[q] = si.scc_of[q] != scc_info::unreachable && si.useful[si.scc_of[q]];
  }
  return restrict_states(a, keep);
}

// Rebuilds `a` with edge marks mapped through `f` and the given number of sets.
template <class Fn>
tgba remap_marks(const tgba& a, unsigned num_sets, Fn f) {
  tgba r(std::vector<formula>(a.aps().begin(), a.aps().end()), num_sets);
  for (std::uint32_t q = 0; q < a.num_states(); ++q) {
    r.add_state();
    r.set_state_name(q, a.state_name(q));
  }
  r.set_initial(a.initial());
  for (std::uint32_t q = 0; q < a.num_states(); ++q) {
    for (const edge& e : a.out(q)) r.add_edge(q, e.dst, e.label, f(e));
  }
  return r;
}

tgba reduce_marks(const tgba& a) {
  const scc_info si = compute_sccs(a);
  const unsigned k = a.num_acceptance_sets();
  // Marks only matter on edges inside accepting SCCs.
  auto inside = [&](const edge& e) {
    const std::uint32_t c = si.scc_of[e.src];
    return c != scc_info::unreachable && c == si.scc_of[e.dst] && si.accepting[c];
  };
  bool has_rejecting_cycle = false;
  for (std::uint32_t c = 0; c < si.num_sccs(); ++c) {
    if (si.has_cycle[c] && !si.accepting[c]) has_rejecting_cycle = true;
  }
  // A mark is needed when some accepting SCC has an internal edge without it.
  // Marks present on exactly the same internal edges are duplicates.
  std::vector<std::vector<bool>> on_edges(k);
  std::vector<bool> needed(k, false);
  for (std::uint32_t q = 0; q < a.num_states(); ++q) {
    for (const edge& e : a.out(q)) {
      if (!inside(e)) continue;
      for (unsigned m = 0; m < k; ++m) {
        const bool has = e.marks >> m & 1;
        on_edges[m].push_back(has);
        if (!has) needed[m] = true;
      }
    }
  }
  std::vector<int> slot(k, -1);
  std::vector<unsigned> kept;
  for (unsigned m = 0; m < k; ++m) {
    if (!needed[m]) continue;
    bool dup = false;
    for (unsigned j : kept) {
      if (on_edges[j] == on_edges[m]) {
        slot[m] = slot[j];
        dup = true;
        break;
      }
    }
    if (!dup) {
      slot[m] = static_cast<int>(kept.size());
      kept.push_back(m);
    }
  }
  unsigned nk = static_cast<unsigned>(kept.size());
  if (nk == 0 && has_rejecting_cycle) {
    // One mark on every edge inside accepting SCCs keeps the rejecting cycles rejecting.
    return remap_marks(a, 1, [&](const edge& e) -> mark_set { return inside(e) ? 1u : 0u; });
  }
  return remap_marks(a, nk, [&](const edge& e) -> mark_set {
    if (!inside(e)) return 0;
    mark_set r = 0;
    for (unsigned m = 0; m < k; ++m) {
      if ((e.marks >> m & 1) && slot[m] >= 0) r |= mark_set{1} << slot[m];
    }
    return r;
  });
}

// Per state: merge edges differing in one literal, drop edges subsumed by another edge to the
// same state (weaker label, more marks). Output is sorted, so equal sets compare equal.
void normalize_edges(std::vector<edge>& es) {
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t i = 0; i < es.size() && !changed; ++i) {
      for (std::size_t j = 0; j < es.size(); ++j) {
        if (i == j || es[i].dst != es[j].dst) continue;
        const bool same_marks = es[i].marks == es[j].marks;
        // j subsumes i
        if (cube_implies(es[i].label, es[j].label) && (es[i].marks & ~es[j].marks) == 0) {
          es.erase(es.begin() + static_cast<std::ptrdiff_t>(i));
          changed = true;
          break;
        }
        cube m;
        if (same_marks && merge_cubes(es[i].label, es[j].label, m)) {
          es[i].label = m;
          es.erase(es.begin() + static_cast<std::ptrdiff_t>(j));
          changed = true;
          break;
        }
      }
    }
  }
  std::sort(es.begin(), es.end(), [](const edge& x, const edge& y) {
    return std::tie(x.dst, x.marks, x.label.pos, x.label.neg)
           < std::tie(y.dst, y.marks, y.label.pos, y.label.neg);
  });
}

tgba merge_edges(const tgba& a) {
  tgba r(std::vector<formula>(a.aps().begin(), a.aps().end()), a.num_acceptance_sets());
  for (std::uint32_t q = 0; q < a.num_states(); ++q) {
    r.add_state();
    r.set_state_name(q, a.state_name(q));
  }
  r.set_initial(a.initial());
  for (std::uint32_t q = 0; q < a.num_states(); ++q) {
    std::vector<edge> es(a.out(q).begin(), a.out(q).end());
    normalize_edges(es);
    for (const edge& e : es) r.add_edge(q, e.dst, e.label, e.marks);
  }
  return r;
}

// Quotient by a state partition; `cls` numbers classes densely. Edges of the first member.
tgba quotient(const tgba& a, const std::vector<std::uint32_t>& cls, std::uint32_t num_classes,
              bool normalize) {
  tgba r(std::vector<formula>(a.aps().begin(), a.aps().end()), a.num_acceptance_sets());
  std::vector<std::uint32_t> rep(num_classes, UINT32_MAX);
  for (std::uint32_t q = 0; q < a.num_states(); ++q) {
    if (rep[cls[q]] == UINT32_MAX) rep[cls[q]] = q;
  }
  for (std::uint32_t c = 0; c < num_classes; ++c) {
    r.add_state();
    r.set_state_name(c, a.state_name(rep[c]));
  }
  r.set_initial(cls[a.initial()]);
  for (std::uint32_t c = 0; c < num_classes; ++c) {
    std::vector<edge> es;
    for (const edge& e : a.out(rep[c])) es.push_back(edge{c, cls[e.dst], e.label, e.marks});
    if (normalize) normalize_edges(es);
    for (const edge& e : es) r.add_edge(c, e.dst, e.label, e.marks);
  }
  return r;
}

tgba merge_bisimilar(const tgba& a, bool normalize) {
  const std::uint32_t n = a.num_states();
  std::vector<std::uint32_t> cls(n, 0);
  std::uint32_t num = 1;
  using sig_t = std::vector<std::uint64_t>;
  struct sig_hash {
    std::size_t operator()(const sig_t& v) const noexcept {
      std::size_t h = 0xcbf29ce484222325ull;
      for (std::uint64_t x : v) h = (h ^ x) * 0x100000001b3ull;
      return h;
    }
  };
  for (;;) {
    std::unordered_map<sig_t, std::uint32_t, sig_hash> ids;
    std::vector<std::uint32_t> next(n);
    // Visit the initial state first so that it keeps class 0.
    std::vector<std::uint32_t> order;
    order.push_back(a.initial());
    for (std::uint32_t q = 0; q < n; ++q) {
      if (q != a.initial()) order.push_back(q);
    }
    for (std::uint32_t q : order) {
      std::vector<std::array<std::uint64_t, 4>> es;
      for (const edge& e : a.out(q)) es.push_back({cls[e.dst], e.marks, e.label.pos, e.label.neg});
      std::sort(es.begin(), es.end());
      es.erase(std::unique(es.begin(), es.end()), es.end());
      sig_t sig{cls[q]};
      for (const auto& x : es) sig.insert(sig.end(), x.begin(), x.end());
      next[q] = ids.try_emplace(std::move(sig), static_cast<std::uint32_t>(ids.size())).first->second;
    }
    const auto new_num = static_cast<std::uint32_t>(ids.size());
    cls = std::move(next);
    if (new_num == num) break;
    num = new_num;
  }
  if (num == n) return a;
  return quotient(a, cls, num, normalize);
}

// Direct simulation (sufficient edge-by-edge check): sim[p*n+q] means q simulates p.
std::vector<char> direct_simulation(const tgba& a) {
  const std::uint32_t n = a.num_states();
  std::vector<char> sim(static_cast<std::size_t>(n) * n, 1);
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::uint32_t p = 0; p < n; ++p) {
      for (std::uint32_t q = 0; q < n; ++q) {
        if (p == q || !sim[p * n + q]) continue;
        for (const edge& ep : a.out(p)) {
          bool matched = false;
          for (const edge& eq : a.out(q)) {
            if (cube_implies(ep.label, eq.label) && (ep.marks & ~eq.marks) == 0
                && sim[static_cast<std::size_t>(ep.dst) * n + eq.dst]) {
              matched = true;
              break;
            }
          }
          if (!matched) {
            sim[p * n + q] = 0;
            changed = true;
            break;
          }
        }
      }
    }
  }
  return sim;
}

tgba reduce_by_simulation(const tgba& a) {
  const std::uint32_t n = a.num_states();
  if (n < 2 || n > 300) return a;
  const auto sim = direct_simulation(a);
  // Quotient by mutual simulation.
  std::vector<std::uint32_t> cls(n, UINT32_MAX);
  std::uint32_t num = 0;
  std::vector<std::uint32_t> order{a.initial()};
  for (std::uint32_t q = 0; q < n; ++q) {
    if (q != a.initial()) order.push_back(q);
  }
  for (std::uint32_t q : order) {
    if (cls[q] != UINT32_MAX) continue;
    cls[q] = num;
    for (std::uint32_t p = 0; p < n; ++p) {
      if (cls[p] == UINT32_MAX && sim[p * n + q] && sim[q * n + p]) cls[p] = num;
    }
    ++num;
  }
  std::vector<std::uint32_t> rep(num, UINT32_MAX);
  for (std::uint32_t q = 0; q < n; ++q) {
    if (rep[cls[q]] == UINT32_MAX) rep[cls[q]] = q;
  }
  // Prune little brothers: an edge dominated by another edge of the same state (label
  // implies, marks included, target simulated); ties keep the first edge.
  auto simulated = [&](std::uint32_t x, std::uint32_t y) {  // y simulates x (classes)
    return sim[static_cast<std::size_t>(rep[x]) * n + rep[y]] != 0;
  };
  tgba r(std::vector<formula>(a.aps().begin(), a.aps().end()), a.num_acceptance_sets());
  for (std::uint32_t c = 0; c < num; ++c) {
    r.add_state();
    r.set_state_name(c, a.state_name(rep[c]));
  }
  r.set_initial(cls[a.initial()]);
  for (std::uint32_t c = 0; c < num; ++c) {
    std::vector<edge> es;
    for (const edge& e : a.out(rep[c])) es.push_back(edge{c, cls[e.dst], e.label, e.marks});
    auto dominates = [&](const edge& big, const edge& small) {
      return cube_implies(small.label, big.label) && (small.marks & ~big.marks) == 0
             && simulated(small.dst, big.dst);
    };
    std::vector<bool> dead(es.size(), false);
    for (std::size_t i = 0; i < es.size(); ++i) {
      for (std::size_t j = 0; j < es.size(); ++j) {
        if (i == j || dead[j]) continue;
        if (dominates(es[j], es[i]) && (!dominates(es[i], es[j]) || j < i)) {
          dead[i] = true;
          break;
        }
      }
    }
    for (std::size_t i = 0; i < es.size(); ++i) {
      if (!dead[i]) r.add_edge(c, es[i].dst, es[i].label, es[i].marks);
    }
  }
  return r;
}

}  // namespace

formula negation_normal_form(formula f) {
  nnf_builder b;
  return b.pos(f);
}

tgba postprocess(const tgba& in, const translate_options& o) {
  auto basic = [&](tgba a) {
    if (o.trim) a = trim(a);
    if (o.reduce_marks) a = reduce_marks(a);
    if (o.merge_edges) a = merge_edges(a);
    if (o.merge_states) a = merge_bisimilar(a, o.merge_edges);
    return a;
  };
  tgba a = basic(in);
  if (o.simulation) {
    tgba b = reduce_by_simulation(a);
    if (b.num_states() != a.num_states() || b.num_edges() != a.num_edges()) a = basic(std::move(b));
  }
  return a;
}

tgba translate(formula f, const translate_options& o) {
  const auto aps = f.atomic_propositions();  // all of them, even those simplification drops
  if (o.simplify_formula && f.depth() <= 100000) f = ltl::simplify(f);
  translator t(f, aps, o);
  tgba a = postprocess(t.run(), o);
  if (o.name_states) t.name_states(a);
  return a;
}

tgba degeneralize(const tgba& a) {
  const unsigned k = a.num_acceptance_sets();
  tgba r(std::vector<formula>(a.aps().begin(), a.aps().end()), 1);
  // State (q, level), level in [0, k]; level k is accepting: its edges carry mark 0.
  std::unordered_map<std::uint64_t, std::uint32_t> index;
  std::vector<std::pair<std::uint32_t, unsigned>> todo;
  auto get = [&](std::uint32_t q, unsigned lvl) {
    const std::uint64_t key = (std::uint64_t{q} << 8) | lvl;
    auto [it, inserted] = index.try_emplace(key, r.num_states());
    if (inserted) {
      const std::uint32_t s = r.add_state();
      const std::string& nm = a.state_name(q);
      if (!nm.empty()) r.set_state_name(s, nm + (lvl == k ? " [acc]" : ""));
      todo.emplace_back(q, lvl);
    }
    return it->second;
  };
  if (k == 0) {
    // Every cycle is accepting: one set on every edge.
    for (std::uint32_t q = 0; q < a.num_states(); ++q) {
      r.add_state();
      r.set_state_name(q, a.state_name(q));
    }
    r.set_initial(a.initial());
    for (std::uint32_t q = 0; q < a.num_states(); ++q) {
      for (const edge& e : a.out(q)) r.add_edge(q, e.dst, e.label, 1);
    }
    return r;
  }
  r.set_initial(get(a.initial(), 0));
  for (std::size_t i = 0; i < todo.size(); ++i) {
    const auto [q, lvl] = todo[i];
    const std::uint32_t src = index.at((std::uint64_t{q} << 8) | lvl);
    for (const edge& e : a.out(q)) {
      unsigned j = lvl == k ? 0 : lvl;
      while (j < k && (e.marks >> j & 1)) ++j;
      const std::uint32_t dst = get(e.dst, j);
      r.add_edge(src, dst, e.label, lvl == k ? 1u : 0u);
    }
  }
  tgba t = trim(r);
  return merge_bisimilar(t, false);
}

}  // namespace lang2ltl::automata
