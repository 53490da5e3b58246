// SPDX-License-Identifier: MIT
// The on-the-fly product of a map graph and a TGBA, and the shortest-lasso search over it.
// Product state (v, q): the robot is at node v and the automaton is in q *before* reading the
// letter of v's position (raw) or of v's block (entering). Raw: (v,q) -> (w,q') for w a
// neighbour of v or v itself and q -L(v)-> q'. Entering: (v,q) -> (w,q) when w has v's label
// set, else (w,q') with q -L(v)-> q' (the block of v is read when it is left); a walk that
// stays in its last block for ever reads that block's letter for ever, which is decided per
// (q, letter) by `stay_accepting`.
#include "lang2ltl/planning/product.hh"

#include <algorithm>
#include <bit>
#include <limits>
#include <map>
#include <unordered_map>

#include "lang2ltl/core/error.hh"

namespace lang2ltl::planning {
namespace {

using mask = std::uint64_t;
constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint32_t infinite = std::numeric_limits<std::uint32_t>::max();

struct transition {
  std::uint32_t dst;
  mask marks;
};

// Iterative Tarjan over ids 0..n-1 reachable from `roots`; `first(id)` makes a successor
// cursor, `next(cursor, succ)` yields successor ids (none = skip). SCC numbers are in
// completion order (every edge leaves towards an equal or smaller number).
template <class Cursor, class First, class Next>
std::vector<std::uint32_t> tarjan(std::uint32_t n, First first, Next next,
                                  std::uint32_t& num_sccs) {
  std::vector<std::uint32_t> index(n, none), low(n, 0), scc(n, none);
  std::vector<std::uint32_t> stack;
  struct frame {
    std::uint32_t id;
    Cursor cur;
  };
  std::vector<frame> calls;
  std::uint32_t counter = 0;
  num_sccs = 0;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (index[root] != none) continue;
    index[root] = low[root] = counter++;
    stack.push_back(root);
    calls.push_back({root, first(root)});
    while (!calls.empty()) {
      frame& f = calls.back();
      std::uint32_t w;
      bool descended = false;
      while (next(f.cur, w)) {
        if (w == none) continue;
        if (index[w] == none) {
          index[w] = low[w] = counter++;
          stack.push_back(w);
          calls.push_back({w, first(w)});  // invalidates f
          descended = true;
          break;
        }
        if (scc[w] == none) low[f.id] = std::min(low[f.id], index[w]);
      }
      if (descended) continue;
      const std::uint32_t v = f.id;
      calls.pop_back();
      if (low[v] == index[v]) {
        std::uint32_t w2;
        do {
          w2 = stack.back();
          stack.pop_back();
          scc[w2] = num_sccs;
        } while (w2 != v);
        ++num_sccs;
      }
      if (!calls.empty()) {
        auto& parent = calls.back();
        low[parent.id] = std::min(low[parent.id], low[v]);
      }
    }
  }
  return scc;
}

// Open addressing is not needed: a flat table when |V|·|Q| is moderate, a hash map beyond.
class state_index {
 public:
  explicit state_index(std::uint64_t universe) {
    if (universe <= (std::uint64_t{1} << 26)) dense_.assign(universe, none);
  }
  std::uint32_t find(std::uint64_t key) const {
    if (!dense_.empty()) return dense_[key];
    auto it = sparse_.find(key);
    return it == sparse_.end() ? none : it->second;
  }
  void insert(std::uint64_t key, std::uint32_t id) {
    if (!dense_.empty()) {
      dense_[key] = id;
    } else {
      sparse_.emplace(key, id);
    }
  }

 private:
  std::vector<std::uint32_t> dense_;
  std::unordered_map<std::uint64_t, std::uint32_t> sparse_;
};

class product {
 public:
  product(const maps::semantic_map& m, const automata::tgba& a, step_semantics steps)
      : g_(m.graph()), a_(a), steps_(steps) {
    n_ = g_.num_nodes();
    nq_ = a.num_states();
    const auto letters = node_letters(m, a);
    // Distinct letters -> letter ids.
    std::unordered_map<automata::letter, std::uint32_t> lid_of;
    lid_.resize(n_);
    for (std::uint32_t v = 0; v < n_; ++v) {
      auto [it, fresh] = lid_of.emplace(letters[v], static_cast<std::uint32_t>(letter_.size()));
      if (fresh) letter_.push_back(letters[v]);
      lid_[v] = it->second;
    }
    nl_ = static_cast<std::uint32_t>(letter_.size());
    // Label-set classes (all landmarks of the node, not only the formula's).
    cls_.resize(n_);
    std::map<std::vector<std::uint32_t>, std::uint32_t> cls_of;
    for (std::uint32_t v = 0; v < n_; ++v) {
      auto key = g_.at(v).landmarks;
      std::sort(key.begin(), key.end());
      key.erase(std::unique(key.begin(), key.end()), key.end());
      cls_[v] = cls_of.emplace(std::move(key), static_cast<std::uint32_t>(cls_of.size()))
                    .first->second;
    }
    // Entering semantics: a cycle must step the automaton at least once. With acceptance
    // sets that is implied (marks are only on steps); without, a "step" mark stands for it.
    const unsigned k = static_cast<unsigned>(std::popcount(a.all_marks()));
    const bool step_mark = steps == step_semantics::entering && k == 0;
    num_bits_ = k + (step_mark ? 1 : 0);
    step_bit_ = step_mark ? (mask{1} << k) : 0;
    need_ = num_bits_ >= 64 ? ~mask{0} : (mask{1} << num_bits_) - 1;
    build_table();
    build_stay_accepting();
  }

  std::uint32_t num_nodes() const { return n_; }
  std::uint32_t num_states() const { return nq_; }
  mask need() const { return need_; }
  unsigned num_bits() const { return num_bits_; }
  std::uint64_t universe() const { return std::uint64_t{n_} * nq_; }
  std::uint64_t key(std::uint32_t v, std::uint32_t q) const { return std::uint64_t{v} * nq_ + q; }
  std::uint32_t node_of(std::uint64_t key) const { return static_cast<std::uint32_t>(key / nq_); }
  std::uint32_t state_of(std::uint64_t key) const { return static_cast<std::uint32_t>(key % nq_); }
  std::uint64_t initial() const { return key(g_.start(), a_.initial()); }

  /// Staying at v for ever from automaton state q is accepting: the automaton accepts
  /// L(v)^ω from q (in both semantics, staying for ever reads v's letter for ever).
  bool stay_accepting(std::uint64_t k) const {
    return stay_ok_[std::size_t{state_of(k)} * nl_ + lid_[node_of(k)]];
  }

  struct cursor {
    std::uint32_t v, q;
    std::uint32_t j = 0, t = 0;
  };
  cursor first(std::uint64_t k) const { return cursor{node_of(k), state_of(k)}; }

  /// The next successor of the cursor's state: its key and marks.
  bool next(cursor& c, std::uint64_t& out, mask& marks) const {
    const auto succ = g_.successors(c.v);
    const auto deg = static_cast<std::uint32_t>(succ.size());
    const auto tr = trans(c.q, lid_[c.v]);
    const auto ntr = static_cast<std::uint32_t>(tr.size());
    if (steps_ == step_semantics::raw) {
      while (c.j <= deg) {  // j == deg: stay
        if (c.t < ntr) {
          const std::uint32_t w = c.j < deg ? succ[c.j] : c.v;
          out = key(w, tr[c.t].dst);
          marks = tr[c.t].marks;
          ++c.t;
          return true;
        }
        ++c.j;
        c.t = 0;
      }
      return false;
    }
    while (c.j < deg) {
      const std::uint32_t w = succ[c.j];
      if (cls_[w] == cls_[c.v]) {
        if (c.t == 0) {
          c.t = 1;
          out = key(w, c.q);
          marks = 0;
          return true;
        }
      } else if (c.t < ntr) {
        out = key(w, tr[c.t].dst);
        marks = tr[c.t].marks | step_bit_;
        ++c.t;
        return true;
      }
      ++c.j;
      c.t = 0;
    }
    return false;
  }

 private:
  std::span<const transition> trans(std::uint32_t q, std::uint32_t l) const {
    const std::size_t i = std::size_t{q} * nl_ + l;
    return {tr_.data() + off_[i], tr_.data() + off_[i + 1]};
  }

  void build_table() {
    off_.assign(std::size_t{nq_} * nl_ + 1, 0);
    std::vector<transition> row;
    for (std::uint32_t q = 0; q < nq_; ++q) {
      for (std::uint32_t l = 0; l < nl_; ++l) {
        row.clear();
        for (const auto& e : a_.out(q)) {
          if (e.label.matches(letter_[l])) row.push_back({e.dst, mask{e.marks} & need_});
        }
        // Keep, per destination, the mark sets not included in another one.
        std::sort(row.begin(), row.end(), [](const transition& x, const transition& y) {
          return x.dst != y.dst ? x.dst < y.dst
                                : std::popcount(x.marks) > std::popcount(y.marks);
        });
        std::size_t kept_begin = tr_.size();
        for (const auto& t : row) {
          bool dominated = false;
          for (std::size_t i = kept_begin; i < tr_.size(); ++i) {
            if (tr_[i].dst == t.dst && (t.marks & ~tr_[i].marks) == 0) dominated = true;
          }
          if (!dominated) tr_.push_back(t);
        }
        off_[std::size_t{q} * nl_ + l + 1] = tr_.size();
      }
    }
  }

  // stay_ok_[q][l]: the automaton accepts letter_[l]^ω from q.
  void build_stay_accepting() {
    stay_ok_.assign(std::size_t{nq_} * nl_, false);
    const mask need_marks = need_ & ~step_bit_;
    for (std::uint32_t l = 0; l < nl_; ++l) {
      struct cur {
        std::uint32_t q, t;
      };
      std::uint32_t nscc = 0;
      auto scc = tarjan<cur>(
          nq_, [](std::uint32_t q) { return cur{q, 0}; },
          [&](cur& c, std::uint32_t& w) {
            auto tr = trans(c.q, l);
            if (c.t >= tr.size()) return false;
            w = tr[c.t++].dst;
            return true;
          },
          nscc);
      std::vector<mask> marks(nscc, 0);
      std::vector<char> cyc(nscc, 0), useful(nscc, 0);
      std::vector<std::vector<std::uint32_t>> members(nscc);
      for (std::uint32_t q = 0; q < nq_; ++q) {
        members[scc[q]].push_back(q);
        for (const auto& t : trans(q, l)) {
          if (scc[t.dst] == scc[q]) {
            cyc[scc[q]] = 1;
            marks[scc[q]] |= t.marks;
          }
        }
      }
      for (std::uint32_t c = 0; c < nscc; ++c) {
        bool u = cyc[c] && (marks[c] & need_marks) == need_marks;
        for (auto q : members[c]) {
          for (const auto& t : trans(q, l)) u = u || useful[scc[t.dst]];
        }
        useful[c] = u;
        for (auto q : members[c]) stay_ok_[std::size_t{q} * nl_ + l] = u;
      }
    }
  }

  const maps::map_graph& g_;
  const automata::tgba& a_;
  step_semantics steps_;
  std::uint32_t n_ = 0, nq_ = 0, nl_ = 0;
  std::vector<automata::letter> letter_;
  std::vector<std::uint32_t> lid_, cls_;
  unsigned num_bits_ = 0;
  mask step_bit_ = 0, need_ = 0;
  std::vector<std::size_t> off_;
  std::vector<transition> tr_;
  std::vector<bool> stay_ok_;
};

// Removes repetitions: the cycle becomes primitive and the prefix does not end with the
// cycle's last node (rotating it), which keeps the infinite walk.
void reduce(lasso_walk& w) {
  auto& c = w.cycle;
  const std::size_t n = c.size();
  for (std::size_t p = 1; p < n; ++p) {
    if (n % p) continue;
    bool periodic = true;
    for (std::size_t i = p; i < n && periodic; ++i) periodic = c[i] == c[i - p];
    if (periodic) {
      c.resize(p);
      break;
    }
  }
  while (!w.prefix.empty() && w.prefix.back() == c.back()) {
    w.prefix.pop_back();
    std::rotate(c.rbegin(), c.rbegin() + 1, c.rend());
  }
}

class searcher {
 public:
  searcher(const product& p, const search_options& o) : p_(p), o_(o), index_(p.universe()) {}

  search_result run() {
    search_result res;
    explore();
    res.stats.product_states = keys_.size();
    // States that can be on a lasso shorter than the best terminal one.
    std::uint32_t n_in = 0;
    if (best_ == infinite) {
      n_in = static_cast<std::uint32_t>(keys_.size());
    } else if (best_ >= 2) {
      while (n_in < keys_.size() && depth_[n_in] <= best_ - 2) ++n_in;
    }
    if (!(o_.existence_only && best_ != infinite) && (seen_marks_ & p_.need()) == p_.need() &&
        n_in > 0) {
      find_cycles(n_in, res);
    }
    if (best_ == infinite) {
      res.optimal = true;  // proven empty
      return res;
    }
    lasso_walk w;
    for (std::uint32_t s = parent_[best_state_]; s != none; s = parent_[s]) {
      w.prefix.push_back(p_.node_of(keys_[s]));
    }
    std::reverse(w.prefix.begin(), w.prefix.end());
    if (best_cycle_.empty()) {
      w.cycle.push_back(p_.node_of(keys_[best_state_]));
    } else {
      for (auto s : best_cycle_) w.cycle.push_back(p_.node_of(keys_[s]));
    }
    reduce(w);
    res.walk = std::move(w);
    res.optimal = optimal_ && !o_.existence_only;
    res.stats.cycle_work = work_;
    res.stats.cycle_searches = searches_;
    return res;
  }

 private:
  std::uint32_t add(std::uint64_t key, std::uint32_t parent, std::uint32_t depth) {
    const auto id = static_cast<std::uint32_t>(keys_.size());
    if (keys_.size() >= o_.max_product_states) {
      report_limit_error("planning: the product of the map and the automaton exceeds " +
                         std::to_string(o_.max_product_states) + " states");
    }
    index_.insert(key, id);
    keys_.push_back(key);
    parent_.push_back(parent);
    depth_.push_back(depth);
    if (best_ == infinite && p_.stay_accepting(key)) {
      best_ = depth + 1;
      best_state_ = id;
    }
    return id;
  }

  void explore() {
    add(p_.initial(), none, 0);
    for (std::uint32_t head = 0; head < keys_.size(); ++head) {
      if (best_ != infinite && (o_.existence_only || depth_[head] + 2 > best_)) break;
      auto c = p_.first(keys_[head]);
      std::uint64_t k;
      mask m;
      while (p_.next(c, k, m)) {
        seen_marks_ |= m;
        if (index_.find(k) == none) add(k, head, depth_[head] + 1);
      }
    }
  }

  void find_cycles(std::uint32_t n_in, search_result& res) {
    auto first = [&](std::uint32_t id) { return p_.first(keys_[id]); };
    auto next = [&](product::cursor& c, std::uint32_t& w) {
      std::uint64_t k;
      mask m;
      if (!p_.next(c, k, m)) return false;
      const std::uint32_t id = index_.find(k);
      w = id < n_in ? id : none;
      return true;
    };
    std::uint32_t nscc = 0;
    scc_ = tarjan<product::cursor>(n_in, first, next, nscc);
    std::vector<mask> marks(nscc, 0);
    std::vector<char> cyc(nscc, 0);
    std::vector<std::uint32_t> size(nscc, 0);
    for (std::uint32_t id = 0; id < n_in; ++id) {
      ++size[scc_[id]];
      auto c = p_.first(keys_[id]);
      std::uint64_t k;
      mask m;
      while (p_.next(c, k, m)) {
        const std::uint32_t w = index_.find(k);
        if (w < n_in && scc_[w] == scc_[id]) {
          cyc[scc_[id]] = 1;
          marks[scc_[id]] |= m;
        }
      }
    }
    accepting_.assign(nscc, 0);
    bool any = false;
    for (std::uint32_t c = 0; c < nscc; ++c) {
      accepting_[c] = cyc[c] && (marks[c] & p_.need()) == p_.need();
      any = any || accepting_[c];
    }
    if (!any) return;
    // Members of each SCC with a local index (for the (state, marks) search tables).
    local_.assign(n_in, 0);
    member_off_.assign(nscc + 1, 0);
    for (std::uint32_t c = 0; c < nscc; ++c) member_off_[c + 1] = member_off_[c] + size[c];
    members_.assign(n_in, 0);
    {
      std::vector<std::uint32_t> count(nscc, 0);
      for (std::uint32_t id = 0; id < n_in; ++id) {
        local_[id] = count[scc_[id]]++;
        members_[member_off_[scc_[id]] + local_[id]] = id;
      }
    }
    n_in_ = n_in;
    for (std::uint32_t id = 0; id < n_in; ++id) {
      if (!accepting_[scc_[id]]) continue;
      if (best_ != infinite && depth_[id] + 1 >= best_) break;
      const bool must = best_ == infinite;
      if (!must && work_ >= o_.max_cycle_work) {
        optimal_ = false;
        break;
      }
      const std::uint32_t max_len = must ? infinite : best_ - depth_[id] - 1;
      ++searches_;
      std::vector<std::uint32_t> cycle;
      const bool exact = p_.num_bits() <= 16 &&
                         (std::uint64_t{size[scc_[id]]} << p_.num_bits()) <= o_.max_cycle_table;
      const bool found = exact ? cycle_exact(id, size[scc_[id]], max_len, must, cycle)
                               : cycle_greedy(id, cycle);
      if (!exact) optimal_ = false;
      if (found && (best_ == infinite || depth_[id] + cycle.size() < best_)) {
        best_ = depth_[id] + static_cast<std::uint32_t>(cycle.size());
        best_state_ = id;
        best_cycle_ = std::move(cycle);
      }
      if (o_.existence_only && best_ != infinite) break;
    }
    (void)res;
  }

  // BFS over (state, marks collected) inside s's SCC for the shortest cycle through s that
  // collects every needed mark, of at most max_len edges.
  bool cycle_exact(std::uint32_t s, std::uint32_t scc_size, std::uint32_t max_len, bool must,
                   std::vector<std::uint32_t>& cycle) {
    const unsigned bits = p_.num_bits();
    const std::uint64_t slots = std::uint64_t{scc_size} << bits;
    if (table_scc_ != scc_[s] || stamp_.size() != slots) {
      stamp_.assign(slots, 0);
      from_.assign(slots, 0);
      table_scc_ = scc_[s];
      gen_ = 0;
    }
    if (++gen_ == 0) {
      std::fill(stamp_.begin(), stamp_.end(), 0);
      gen_ = 1;
    }
    struct item {
      std::uint32_t id;
      mask got;
    };
    std::vector<item> q{{s, 0}}, nextq;
    const mask need = p_.need();
    const std::uint32_t* members = members_.data() + member_off_[scc_[s]];
    auto slot = [&](std::uint32_t id, mask got) {
      return (std::uint64_t{local_[id]} << bits) | got;
    };
    stamp_[slot(s, 0)] = gen_;
    for (std::uint32_t len = 1; len <= max_len && !q.empty(); ++len) {
      nextq.clear();
      for (const auto& it : q) {
        ++work_;
        if (!must && work_ > o_.max_cycle_work) {
          optimal_ = false;
          return false;
        }
        auto c = p_.first(keys_[it.id]);
        std::uint64_t k;
        mask m;
        while (p_.next(c, k, m)) {
          const std::uint32_t w = index_.find(k);
          if (w >= n_in_ || scc_[w] != scc_[s]) continue;
          const mask got = it.got | (m & need);
          if (w == s && got == need) {
            // Reconstruct: walk back from (it.id, it.got).
            cycle.clear();
            std::uint64_t sl = slot(it.id, it.got);
            while (true) {
              const std::uint32_t id = members[sl >> bits];
              cycle.push_back(id);
              if (sl == slot(s, 0)) break;
              sl = from_[sl];
            }
            std::reverse(cycle.begin(), cycle.end());
            return true;
          }
          const std::uint64_t ns = slot(w, got);
          if (stamp_[ns] == gen_) continue;
          stamp_[ns] = gen_;
          from_[ns] = slot(it.id, it.got);
          nextq.push_back({w, got});
        }
      }
      std::swap(q, nextq);
    }
    return false;
  }

  // Greedy: from s, repeatedly walk to the nearest edge with a missing mark, then back to s.
  // Not minimal; used when the (state, marks) table would be too large.
  bool cycle_greedy(std::uint32_t s, std::vector<std::uint32_t>& cycle) {
    const mask need = p_.need();
    mask got = 0;
    cycle.clear();
    std::uint32_t cur = s;
    while (true) {
      const bool closing = got == need;
      // BFS from cur to an edge with a missing mark (or, when closing, an edge back to s);
      // each state remembers its parent and the marks of the edge it was reached by.
      struct via {
        std::uint32_t parent;
        mask marks;
      };
      std::unordered_map<std::uint32_t, via> from{{cur, via{none, 0}}};
      std::vector<std::uint32_t> q{cur};
      std::uint32_t hit_src = none, hit_dst = none;
      mask hit_marks = 0;
      for (std::size_t h = 0; h < q.size() && hit_src == none; ++h) {
        auto c = p_.first(keys_[q[h]]);
        std::uint64_t k;
        mask m;
        while (p_.next(c, k, m)) {
          const std::uint32_t w = index_.find(k);
          if (w >= n_in_ || scc_[w] != scc_[s]) continue;
          ++work_;
          const bool good = closing ? (w == s) : ((m & need & ~got) != 0);
          if (good) {
            hit_src = q[h];
            hit_dst = w;
            hit_marks = m;
            break;
          }
          if (!from.count(w)) {
            from.emplace(w, via{q[h], m});
            q.push_back(w);
          }
        }
      }
      if (hit_src == none) return false;
      std::vector<std::uint32_t> path;
      for (std::uint32_t x = hit_src; x != none; x = from.at(x).parent) {
        path.push_back(x);
        got |= from.at(x).marks & need;
      }
      std::reverse(path.begin(), path.end());
      got |= hit_marks & need;
      for (auto x : path) cycle.push_back(x);
      cur = hit_dst;
      if (closing) break;
    }
    return !cycle.empty();
  }

  const product& p_;
  const search_options& o_;
  state_index index_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> parent_, depth_;
  mask seen_marks_ = 0;
  std::uint32_t best_ = infinite, best_state_ = none;
  std::vector<std::uint32_t> best_cycle_;
  bool optimal_ = true;
  std::uint64_t work_ = 0;
  std::uint32_t searches_ = 0;
  std::vector<std::uint32_t> scc_, local_, members_, member_off_;
  std::vector<char> accepting_;
  std::uint32_t n_in_ = 0;
  std::uint32_t table_scc_ = none, gen_ = 0;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint64_t> from_;
};

}  // namespace

std::vector<automata::letter> node_letters(const maps::semantic_map& m, const automata::tgba& a) {
  const auto& g = m.graph();
  // Landmark -> bit mask of the automaton propositions it makes true.
  std::vector<automata::letter> of_landmark(m.num_landmarks(), 0);
  const auto aps = a.aps();
  for (std::size_t i = 0; i < aps.size(); ++i) {
    if (auto l = m.find_proposition(aps[i].ap_name())) of_landmark[*l] |= automata::letter{1} << i;
  }
  std::vector<automata::letter> out(g.num_nodes(), 0);
  for (std::uint32_t v = 0; v < g.num_nodes(); ++v) {
    for (auto l : g.at(v).landmarks) out[v] |= of_landmark[l];
  }
  return out;
}

search_result find_shortest_lasso(const maps::semantic_map& m, const automata::tgba& a,
                                  const search_options& options) {
  if (!m.has_graph()) report_input_error("planning: the map has no graph");
  if (a.num_states() == 0) {
    search_result r;
    r.optimal = true;
    return r;
  }
  product p(m, a, options.steps);
  return searcher(p, options).run();
}

}  // namespace lang2ltl::planning
