// SPDX-License-Identifier: MIT
// Couvreur's emptiness check (FM'99), iterative, over successor generators, so that the same
// code serves explicit automata, on-the-fly products and word membership.
#include "lang2ltl/automata/emptiness.hh"

#include <algorithm>
#include <bit>
#include <deque>
#include <stdexcept>
#include <unordered_map>

#include "lang2ltl/automata/translate.hh"

namespace lang2ltl::automata {

namespace {

struct succ {
  std::uint32_t dst;
  mark_set marks;
  letter l;
};

// Explicit automaton.
class explicit_graph {
 public:
  explicit explicit_graph(const tgba& a) : a_(a), cache_(a.num_states()), done_(a.num_states()) {}
  std::uint32_t initial() const { return a_.initial(); }
  mark_set all_marks() const { return a_.all_marks(); }
  const std::vector<succ>& succs(std::uint32_t s) {
    if (!done_[s]) {
      done_[s] = true;
      for (const edge& e : a_.out(s)) cache_[s].push_back({e.dst, e.marks, e.label.pos});
    }
    return cache_[s];
  }

 private:
  const tgba& a_;
  std::vector<std::vector<succ>> cache_;
  std::vector<bool> done_;
};

// Bit maps from each operand's propositions into the union.
struct ap_union {
  std::vector<ltl::formula> aps;
  std::vector<unsigned> bit_a, bit_b;
};

ap_union unite_aps(const tgba& a, const tgba& b) {
  ap_union u;
  u.aps.assign(a.aps().begin(), a.aps().end());
  for (unsigned i = 0; i < a.aps().size(); ++i) u.bit_a.push_back(i);
  for (ltl::formula p : b.aps()) {
    auto it = std::find(u.aps.begin(), u.aps.end(), p);
    if (it == u.aps.end()) {
      u.bit_b.push_back(static_cast<unsigned>(u.aps.size()));
      u.aps.push_back(p);
    } else {
      u.bit_b.push_back(static_cast<unsigned>(it - u.aps.begin()));
    }
  }
  if (u.aps.size() > 64) throw std::invalid_argument("product: more than 64 propositions");
  return u;
}

letter remap(letter l, const std::vector<unsigned>& bits) {
  letter r = 0;
  while (l) {
    const unsigned b = static_cast<unsigned>(std::countr_zero(l));
    l &= l - 1;
    r |= letter{1} << bits[b];
  }
  return r;
}

bool is_identity(const std::vector<unsigned>& bits) {
  for (unsigned i = 0; i < bits.size(); ++i) {
    if (bits[i] != i) return false;
  }
  return true;
}

// On-the-fly product of two explicit automata (states numbered on discovery).
class product_graph {
 public:
  product_graph(const tgba& a, const tgba& b) : a_(a), b_(b), u_(unite_aps(a, b)) {
    shift_ = a.num_acceptance_sets();
    all_ = a.all_marks() | (b.all_marks() << shift_);
    id_a_ = is_identity(u_.bit_a);
    id_b_ = is_identity(u_.bit_b);
    remapped_a_.resize(a.num_states());
    remapped_b_.resize(b.num_states());
    id_of(a.initial(), b.initial());
  }
  std::uint32_t initial() const { return 0; }
  mark_set all_marks() const { return all_; }
  const std::vector<ltl::formula>& aps() const { return u_.aps; }
  std::pair<std::uint32_t, std::uint32_t> pair_of(std::uint32_t s) const { return pairs_[s]; }
  std::uint32_t num_states() const { return static_cast<std::uint32_t>(pairs_.size()); }

  const std::vector<succ>& succs(std::uint32_t s) {
    if (done_[s]) return cache_[s];
    done_[s] = true;
    const auto [qa, qb] = pairs_[s];
    std::vector<succ> out;
    const auto& ea = edges_a(qa);
    const auto& eb = edges_b(qb);
    for (const edge& x : ea) {
      for (const edge& y : eb) {
        const cube c{x.label.pos | y.label.pos, x.label.neg | y.label.neg};
        if (c.pos & c.neg) continue;
        const std::uint32_t d = id_of(x.dst, y.dst);
        out.push_back({d, x.marks | (y.marks << shift_), c.pos});
      }
    }
    cache_[s] = std::move(out);
    return cache_[s];
  }

  // Label cubes of the product edges (for explicit construction).
  void edges_with_cubes(std::uint32_t s, std::vector<edge>& out) {
    const auto [qa, qb] = pairs_[s];
    for (const edge& x : edges_a(qa)) {
      for (const edge& y : edges_b(qb)) {
        const cube c{x.label.pos | y.label.pos, x.label.neg | y.label.neg};
        if (c.pos & c.neg) continue;
        out.push_back(edge{s, id_of(x.dst, y.dst), c, x.marks | (y.marks << shift_)});
      }
    }
  }

 private:
  const std::vector<edge>& edges_a(std::uint32_t q) { return remapped(a_, q, u_.bit_a, id_a_, remapped_a_); }
  const std::vector<edge>& edges_b(std::uint32_t q) { return remapped(b_, q, u_.bit_b, id_b_, remapped_b_); }

  static const std::vector<edge>& remapped(const tgba& t, std::uint32_t q,
                                           const std::vector<unsigned>& bits, bool identity,
                                           std::vector<std::vector<edge>>& cache) {
    auto& v = cache[q];
    if (v.empty() && !t.out(q).empty()) {
      for (const edge& e : t.out(q)) {
        edge r = e;
        if (!identity) r.label = cube{remap(e.label.pos, bits), remap(e.label.neg, bits)};
        v.push_back(r);
      }
    }
    return v;
  }

  std::uint32_t id_of(std::uint32_t qa, std::uint32_t qb) {
    const std::uint64_t key = (std::uint64_t{qa} << 32) | qb;
    auto [it, inserted] = index_.try_emplace(key, static_cast<std::uint32_t>(pairs_.size()));
    if (inserted) {
      pairs_.emplace_back(qa, qb);
      cache_.emplace_back();
      done_.push_back(false);
    }
    return it->second;
  }

  const tgba& a_;
  const tgba& b_;
  ap_union u_;
  unsigned shift_ = 0;
  mark_set all_ = 0;
  bool id_a_ = true, id_b_ = true;
  std::vector<std::vector<edge>> remapped_a_, remapped_b_;
  std::unordered_map<std::uint64_t, std::uint32_t> index_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs_;
  std::vector<std::vector<succ>> cache_;
  std::vector<bool> done_;
};

// Product of an automaton with the lasso word prefix · cycle^ω: state q*L + position.
class word_graph {
 public:
  word_graph(const tgba& a, std::span<const letter> prefix, std::span<const letter> cycle)
      : a_(a), prefix_(prefix), cycle_(cycle), len_(prefix.size() + cycle.size()) {
    cache_.resize(static_cast<std::size_t>(a.num_states()) * len_);
    done_.resize(cache_.size(), false);
  }
  std::uint32_t initial() const { return static_cast<std::uint32_t>(a_.initial() * len_); }
  mark_set all_marks() const { return a_.all_marks(); }
  const std::vector<succ>& succs(std::uint32_t s) {
    if (done_[s]) return cache_[s];
    done_[s] = true;
    const std::size_t q = s / len_, i = s % len_;
    const letter l = i < prefix_.size() ? prefix_[i] : cycle_[i - prefix_.size()];
    const std::size_t j = i + 1 < len_ ? i + 1 : prefix_.size();
    for (const edge& e : a_.out(static_cast<std::uint32_t>(q))) {
      if (e.label.matches(l)) {
        cache_[s].push_back({static_cast<std::uint32_t>(e.dst * len_ + j), e.marks, l});
      }
    }
    return cache_[s];
  }

 private:
  const tgba& a_;
  std::span<const letter> prefix_, cycle_;
  std::size_t len_;
  std::vector<std::vector<succ>> cache_;
  std::vector<bool> done_;
};

// A growable per-state table.
template <class T>
struct state_table {
  std::vector<T> v;
  T init{};
  T& operator[](std::uint32_t s) {
    if (s >= v.size()) v.resize(std::max<std::size_t>(s + 1, v.size() * 2), init);
    return v[s];
  }
};

template <class G>
std::optional<lasso_run> witness(G& g, const std::vector<std::uint32_t>& scc_states) {
  const mark_set all = g.all_marks();
  state_table<char> in_scc;
  for (std::uint32_t s : scc_states) in_scc[s] = 1;

  struct step {
    std::uint32_t from;
    letter l;
    mark_set marks;
  };
  // BFS from `start` (within the SCC when `inside`) to the first state satisfying `goal`,
  // taking at least one edge when `nonempty`. Returns the edges on the path.
  auto bfs = [&](std::uint32_t start, bool inside, auto goal, bool nonempty,
                 std::vector<step>& path, std::uint32_t& reached) {
    // s -> (predecessor, index of the edge in its successor list)
    std::unordered_map<std::uint32_t, std::pair<std::uint32_t, std::size_t>> parent;
    std::deque<std::uint32_t> queue;
    path.clear();
    if (!nonempty && goal(start, nullptr)) {
      reached = start;
      return true;
    }
    queue.push_back(start);
    std::unordered_map<std::uint32_t, bool> seen{{start, true}};
    while (!queue.empty()) {
      const std::uint32_t s = queue.front();
      queue.pop_front();
      const auto& ss = g.succs(s);
      for (std::size_t k = 0; k < ss.size(); ++k) {
        const succ& e = ss[k];
        if (inside && !in_scc[e.dst]) continue;
        if (goal(e.dst, &e)) {
          // Rebuild the path start -> s, then the edge.
          std::vector<step> rev{{s, e.l, e.marks}};
          std::uint32_t cur = s;
          while (cur != start) {
            const auto [p, idx] = parent.at(cur);
            const succ& pe = g.succs(p)[idx];
            rev.push_back({p, pe.l, pe.marks});
            cur = p;
          }
          path.assign(rev.rbegin(), rev.rend());
          reached = e.dst;
          return true;
        }
        if (!seen.count(e.dst)) {
          seen[e.dst] = true;
          parent[e.dst] = {s, k};
          queue.push_back(e.dst);
        }
      }
    }
    return false;
  };

  lasso_run run;
  std::vector<step> path;
  std::uint32_t entry = g.initial();
  // Prefix: shortest path to the SCC.
  if (!in_scc[g.initial()]) {
    bfs(g.initial(), false, [&](std::uint32_t s, const succ*) { return in_scc[s] != 0; }, false,
        path, entry);
    for (const step& st : path) {
      run.prefix_states.push_back(st.from);
      run.prefix.push_back(st.l);
    }
  }
  // Cycle: greedily collect the missing marks, then return to the entry.
  mark_set missing = all;
  std::uint32_t cur = entry;
  auto append = [&](const std::vector<step>& p) {
    for (const step& st : p) {
      run.cycle_states.push_back(st.from);
      run.cycle.push_back(st.l);
      missing &= ~st.marks;
    }
  };
  while (missing) {
    std::uint32_t reached = cur;
    const mark_set want = missing;
    // The goal is an edge carrying a missing mark: test the edge, not the state.
    bool ok = bfs(cur, true, [&](std::uint32_t, const succ* e) { return e && (e->marks & want); },
                  true, path, reached);
    if (!ok) return std::nullopt;  // cannot happen for an accepting SCC
    append(path);
    cur = reached;
  }
  if (cur != entry || run.cycle.empty()) {
    std::uint32_t reached = entry;
    bool ok = bfs(cur, true, [&](std::uint32_t s, const succ*) { return s == entry; }, true, path,
                  reached);
    if (!ok) return std::nullopt;
    append(path);
  }
  return run;
}

// Couvreur's check. Returns the states of an accepting SCC fragment (strongly connected and
// covering every mark), or an empty vector when the language is empty.
template <class G>
std::vector<std::uint32_t> couvreur(G& g) {
  constexpr std::uint32_t dead = UINT32_MAX;
  const mark_set all = g.all_marks();
  state_table<std::uint32_t> h;  // 0: unvisited, dead: finished, otherwise DFS number
  struct root {
    std::uint32_t num;
    mark_set acc;
    mark_set entry;  // marks of the edge that entered this root
    std::size_t live_pos;
  };
  std::vector<root> roots;
  std::vector<std::uint32_t> live;
  struct frame {
    std::uint32_t s;
    std::size_t next;
  };
  std::vector<frame> dfs;
  std::uint32_t counter = 0;
  auto push = [&](std::uint32_t s, mark_set entry) {
    h[s] = ++counter;
    roots.push_back({counter, 0, entry, live.size()});
    live.push_back(s);
    dfs.push_back({s, 0});
  };
  push(g.initial(), 0);
  while (!dfs.empty()) {
    const std::uint32_t s = dfs.back().s;
    const auto& ss = g.succs(s);
    if (dfs.back().next < ss.size()) {
      const succ e = ss[dfs.back().next++];
      const std::uint32_t hd = h[e.dst];
      if (hd == 0) {
        push(e.dst, e.marks);
        continue;
      }
      if (hd == dead) continue;
      // e.dst is live: merge every root above it into its SCC.
      mark_set m = e.marks;
      while (roots.back().num > hd) {
        m |= roots.back().acc | roots.back().entry;
        roots.pop_back();
      }
      roots.back().acc |= m;
      if ((roots.back().acc & all) == all) {
        return std::vector<std::uint32_t>(live.begin() + static_cast<std::ptrdiff_t>(roots.back().live_pos),
                                          live.end());
      }
      continue;
    }
    dfs.pop_back();
    if (roots.back().num == h[s]) {
      const std::size_t pos = roots.back().live_pos;
      for (std::size_t i = pos; i < live.size(); ++i) h[live[i]] = dead;
      live.resize(pos);
      roots.pop_back();
    }
  }
  return {};
}

}  // namespace

std::optional<lasso_run> find_accepting_run(const tgba& a) {
  if (a.num_states() == 0) return std::nullopt;
  explicit_graph g(a);
  const auto scc = couvreur(g);
  if (scc.empty()) return std::nullopt;
  return witness(g, scc);
}

bool is_empty(const tgba& a) {
  if (a.num_states() == 0) return true;
  explicit_graph g(a);
  return couvreur(g).empty();
}

std::vector<ltl::formula> product_aps(const tgba& a, const tgba& b) { return unite_aps(a, b).aps; }

namespace {
// Degeneralizes an operand when the product would need more than 32 sets.
template <class Fn>
auto with_fitting_sets(const tgba& a, const tgba& b, Fn fn) {
  if (a.num_acceptance_sets() + b.num_acceptance_sets() <= 32) return fn(a, b);
  if (a.num_acceptance_sets() >= b.num_acceptance_sets()) {
    const tgba da = degeneralize(a);
    return with_fitting_sets(da, b, fn);
  }
  const tgba db = degeneralize(b);
  return with_fitting_sets(a, db, fn);
}
}  // namespace

tgba product(const tgba& a0, const tgba& b0) {
  return with_fitting_sets(a0, b0, [](const tgba& a, const tgba& b) {
    product_graph g(a, b);
    tgba r(g.aps(), a.num_acceptance_sets() + b.num_acceptance_sets());
    std::vector<edge> es;
    for (std::uint32_t s = 0; s < g.num_states(); ++s) {
      es.clear();
      g.edges_with_cubes(s, es);  // may discover new states
      while (r.num_states() < g.num_states()) r.add_state();
      for (const edge& e : es) r.add_edge(s, e.dst, e.label, e.marks);
    }
    if (r.num_states() == 0) r.add_state();
    for (std::uint32_t s = 0; s < r.num_states(); ++s) {
      const auto [qa, qb] = g.pair_of(s);
      const std::string& na = a.state_name(qa);
      const std::string& nb = b.state_name(qb);
      if (!na.empty() || !nb.empty()) r.set_state_name(s, "(" + na + ") x (" + nb + ")");
    }
    r.set_initial(0);
    return r;
  });
}

std::optional<lasso_run> intersection_run(const tgba& a0, const tgba& b0) {
  return with_fitting_sets(a0, b0, [](const tgba& a, const tgba& b) -> std::optional<lasso_run> {
    if (a.num_states() == 0 || b.num_states() == 0) return std::nullopt;
    product_graph g(a, b);
    const auto scc = couvreur(g);
    if (scc.empty()) return std::nullopt;
    return witness(g, scc);
  });
}

bool intersects(const tgba& a0, const tgba& b0) {
  return with_fitting_sets(a0, b0, [](const tgba& a, const tgba& b) {
    if (a.num_states() == 0 || b.num_states() == 0) return false;
    product_graph g(a, b);
    return !couvreur(g).empty();
  });
}

bool accepts(const tgba& a, std::span<const letter> prefix, std::span<const letter> cycle) {
  if (cycle.empty()) throw std::invalid_argument("accepts: the cycle must not be empty");
  if (a.num_states() == 0) return false;
  word_graph g(a, prefix, cycle);
  return !couvreur(g).empty();
}

}  // namespace lang2ltl::automata
