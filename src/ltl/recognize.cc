// SPDX-License-Identifier: MIT
// Pattern recognition by instantiate-and-compare. Candidate argument orders come from cheap
// structural hints (depth of first occurrence, chains of two-proposition "link" conjuncts,
// all permutations for up to three props); every candidate is verified by building the
// instance and comparing ids, so hints may be wrong but never produce a false reading.
#include "lang2ltl/ltl/recognize.hh"

#include <algorithm>
#include <array>
#include <deque>
#include <map>
#include <memory>
#include <set>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "lang2ltl/ltl/simplify.hh"

namespace lang2ltl::ltl {

namespace {

constexpr std::size_t max_solutions = 64;
constexpr std::size_t max_readings = 64;

bool mergeable(pattern p) {
  return p == pattern::visit || p == pattern::patrolling || p == pattern::global_avoidance;
}

bool by_name(formula a, formula b) {
  return a.ap_name() < b.ap_name();
}

std::vector<formula> operands(formula f, op o) {
  if (f.is(o))
    return {f.children().begin(), f.children().end()};
  return {f};
}

class recognizer {
 public:
  explicit recognizer(const recognize_options& options) : opt_(options) {
    const std::array<formula, 2> xy{formula::ap("x"), formula::ap("y")};
    for (pattern p : all_patterns()) {
      if (!allowed(p) || arity(p).kind != arity_kind::list || mergeable(p))
        continue;
      const formula x = instance(p, xy);
      if (!x.is(op::And))
        continue;
      rigid_.push_back(p);
      for (formula c : x.children()) link_sigs_.insert(sig_of(c));
    }
  }

  // What an instance looks like whatever its (distinct) proposition names are: renaming
  // props injectively changes neither the top operator, nor the length, nor the depth.
  struct shape_sig {
    op kind;
    std::size_t length;
    std::size_t depth;
    std::size_t width;  // number of children
    auto operator<=>(const shape_sig&) const = default;
  };

  static shape_sig sig_of(formula f) { return {f.kind(), f.length(), f.depth(), f.num_children()}; }

  shape_sig signature(pattern p, std::size_t k, int n) {
    const auto key = std::make_tuple(static_cast<int>(p), k, n);
    auto it = sigs_.find(key);
    if (it != sigs_.end())
      return it->second;
    std::vector<formula> props;
    for (std::size_t i = 0; i < k; ++i) props.push_back(formula::ap(placeholder(i)));
    const shape_sig s = sig_of(instance(p, props, n));
    sigs_.emplace(key, s);
    return s;
  }

  bool truncated() const { return truncated_; }

  void reset_truncated() { truncated_ = false; }

  const recognize_options& options() const { return opt_; }

  formula normalize(formula f) const { return opt_.nnf ? to_nnf(f) : f; }

  formula instance(pattern p, std::span<const formula> props, int n = 0) const {
    return normalize(instantiate_formula(p, props, n));
  }

  // Every reading of the normalized `g` as one instance; `with_mergeable` includes visit,
  // patrolling and global avoidance of one proposition (F a, G F a, G !a).
  std::vector<pattern_instance> singles(formula g, bool with_mergeable) {
    std::vector<pattern_instance> out;
    auto aps = g.atomic_propositions();
    const std::vector<formula> sorted(aps.begin(), aps.end());
    const std::size_t k = sorted.size();
    if (k == 0)
      return out;
    const shape_sig gs = sig_of(g);
    auto try_order = [&](pattern p, const std::vector<formula>& order, int n) {
      if (instance(p, order, n) != g)
        return false;
      out.push_back({p, order, n == 0 ? static_cast<int>(order.size()) : n});
      return true;
    };
    for (pattern p : all_patterns()) {
      if (!allowed(p) || (mergeable(p) && !with_mergeable))
        continue;
      const auto ar = arity(p);
      if (ar.kind == arity_kind::counted) {
        if (k != 1)
          continue;
        for (int n = 1; n <= static_cast<int>(g.length()) + 1; ++n) {
          const shape_sig s = signature(p, 1, n);
          if (s == gs && instance(p, sorted, n) == g) {
            out.push_back({p, sorted, n});
            break;
          }
          if (s.length > gs.length)
            break;
        }
        continue;
      }
      if (k < ar.min_props || (ar.max_props != 0 && k > ar.max_props))
        continue;
      if (signature(p, k, 0) != gs)
        continue;
      if (mergeable(p)) {
        try_order(p, sorted, 0);
        continue;
      }
      std::vector<std::vector<formula>> orders{depth_order(g)};
      if (k <= 3) {
        std::vector<formula> perm = sorted;
        do {
          orders.push_back(perm);
        } while (std::next_permutation(perm.begin(), perm.end(), by_name));
      }
      for (const auto& order : orders) {
        if (try_order(p, order, 0))
          break;
      }
    }
    return out;
  }

  struct reading {
    std::vector<pattern_instance> parts;
    std::vector<std::size_t> sizes;  // conjuncts per part, same order as parts
    std::vector<formula> unmatched;
  };

  // Partitions the conjuncts `cs` (normalized, none an And) into instances; returns the
  // readings of least cost, best first, and that cost's number of unmatched conjuncts.
  std::vector<reading> partition(const std::vector<formula>& cs) {
    conj_ = cs;
    index_.clear();
    for (std::size_t i = 0; i < cs.size(); ++i) index_[cs[i].id()] = i;
    singles_.assign(cs.size(), {});
    group_.assign(cs.size(), -1);
    for (std::size_t i = 0; i < cs.size(); ++i) {
      singles_[i] = singles(cs[i], false);
      group_[i] = group_of(cs[i]);
    }
    find_rigid_candidates();
    covering_.assign(cs.size(), {});
    for (std::size_t r = 0; r < cands_.size(); ++r) {
      for (std::size_t m : cands_[r].members) covering_[m].push_back(r);
    }
    covered_.assign(cs.size(), 0);
    group_used_ = {0, 0, 0};
    stack_.clear();
    solutions_.clear();
    best_ = {cs.size() + 1, cs.size() + 1};
    cost_ = {0, 0};
    steps_ = 0;
    search(0);
    return expand_solutions();
  }

 private:
  bool allowed(pattern p) const { return opt_.include_menghi || in_paper_dataset(p); }

  // APs ordered by the depth where they first occur (then by name): the argument order of
  // sequenced visit / patrolling, F(p1 & F(p2 & ...)).
  static std::vector<formula> depth_order(formula g) {
    std::unordered_map<std::uint32_t, std::size_t> depth;
    std::deque<std::pair<formula, std::size_t>> queue{{g, 0}};
    std::vector<std::pair<std::size_t, formula>> found;
    while (!queue.empty()) {
      auto [f, d] = queue.front();
      queue.pop_front();
      if (!depth.emplace(f.id(), d).second)
        continue;
      if (f.is_ap())
        found.emplace_back(d, f);
      for (formula c : f.children()) queue.emplace_back(c, d + 1);
    }
    std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : by_name(a.second, b.second);
    });
    std::vector<formula> out;
    for (auto& [d, f] : found) out.push_back(f);
    return out;
  }

  static int group_of(formula c) {
    if (c.is(op::F) && c[0].is_ap())
      return 0;
    if (c.is(op::G) && c[0].is(op::F) && c[0][0].is_ap())
      return 1;
    if (c.is(op::G) && c[0].is(op::Not) && c[0][0].is_ap())
      return 2;
    return -1;
  }

  static constexpr std::array<pattern, 3> group_patterns{pattern::visit, pattern::patrolling,
                                                         pattern::global_avoidance};

  struct candidate {
    pattern_instance inst;
    std::vector<std::size_t> members;  // sorted conjunct indices
  };

  // Multi-conjunct instances of the rigid (And-shaped, order-sensitive) patterns whose
  // conjuncts all occur in conj_. Orders: simple paths in the graph of "link" edges x -> y,
  // one per two-proposition conjunct that occurs in some rigid pattern's instance on (x, y).
  void find_rigid_candidates() {
    cands_.clear();
    std::map<std::string, std::vector<formula>> succ;  // by name, for a deterministic order
    std::map<std::string, formula> nodes;
    std::unordered_map<std::uint64_t, std::vector<formula>> pair_conjuncts;
    for (formula c : conj_) {
      auto aps = c.atomic_propositions();
      if (aps.size() != 2 || !link_sigs_.count(sig_of(c)))
        continue;
      for (int dir = 0; dir < 2; ++dir) {
        const formula x = aps[dir], y = aps[1 - dir];
        const std::uint64_t key = (std::uint64_t{x.id()} << 32) | y.id();
        auto it = pair_conjuncts.find(key);
        if (it == pair_conjuncts.end()) {
          std::vector<formula> all;
          const std::array<formula, 2> xy{x, y};
          for (pattern p : rigid_) {
            auto ops = operands(instance(p, xy), op::And);
            all.insert(all.end(), ops.begin(), ops.end());
          }
          it = pair_conjuncts.emplace(key, std::move(all)).first;
        }
        if (std::find(it->second.begin(), it->second.end(), c) != it->second.end()) {
          auto& s = succ[x.ap_name()];
          if (std::find(s.begin(), s.end(), y) == s.end())
            s.push_back(y);
          nodes.emplace(x.ap_name(), x);
          nodes.emplace(y.ap_name(), y);
        }
      }
    }
    for (auto& [name, s] : succ) std::sort(s.begin(), s.end(), by_name);

    std::vector<std::vector<formula>> orders;
    std::vector<formula> path;
    std::unordered_set<std::uint32_t> on_path;
    auto dfs = [&](auto&& self, formula x) -> void {
      if (orders.size() >= opt_.max_orders) {
        truncated_ = true;
        return;
      }
      path.push_back(x);
      on_path.insert(x.id());
      if (path.size() >= 2)
        orders.push_back(path);
      auto it = succ.find(x.ap_name());
      if (it != succ.end()) {
        for (formula y : it->second) {
          if (!on_path.count(y.id()))
            self(self, y);
        }
      }
      on_path.erase(x.id());
      path.pop_back();
    };
    for (auto& [name, x] : nodes) dfs(dfs, x);

    seen_.clear();
    for (const auto& order : orders) {
      for (pattern p : rigid_) {
        if (order.size() < arity(p).min_props)
          continue;
        const shape_sig ps = signature(p, order.size(), 0);
        if (ps.kind != op::And || ps.width > conj_.size())
          continue;
        const formula x = instance(p, order);
        if (!x.is(op::And))
          continue;
        candidate cand{{p, order, static_cast<int>(order.size())}, {}};
        bool ok = true;
        for (formula c : x.children()) {
          auto it = index_.find(c.id());
          if (it == index_.end()) {
            ok = false;
            break;
          }
          cand.members.push_back(it->second);
        }
        if (!ok)
          continue;
        std::sort(cand.members.begin(), cand.members.end());
        std::vector<std::size_t> key = cand.members;
        key.push_back(static_cast<std::size_t>(p));
        if (!seen_.insert(key).second)
          continue;  // another rotation of a cycle
        cands_.push_back(std::move(cand));
      }
    }
  }

  enum class choice_kind { rigid, single, merge, unmatched };

  struct choice {
    choice_kind kind;
    std::size_t index;  // candidate index for rigid, else conjunct index
  };

  using cost = std::pair<std::size_t, std::size_t>;  // (unmatched, parts)

  void search(std::size_t from) {
    if (++steps_ > opt_.max_search_steps) {
      truncated_ = true;
      return;
    }
    if (cost_ > best_)
      return;
    std::size_t i = from;
    while (i < conj_.size() && covered_[i]) ++i;
    if (i == conj_.size()) {
      if (cost_ < best_) {
        best_ = cost_;
        solutions_.clear();
      }
      if (solutions_.size() < max_solutions)
        solutions_.push_back(stack_);
      return;
    }
    auto step = [&](choice c, std::size_t add_parts, std::size_t add_unmatched, auto&& apply,
                    auto&& undo) {
      apply();
      cost_.first += add_unmatched;
      cost_.second += add_parts;
      stack_.push_back(c);
      search(i + 1);
      stack_.pop_back();
      cost_.first -= add_unmatched;
      cost_.second -= add_parts;
      undo();
    };
    for (std::size_t r : covering_[i]) {
      const auto& m = cands_[r].members;
      if (std::any_of(m.begin(), m.end(), [&](std::size_t j) { return covered_[j] != 0; }))
        continue;
      step(
          {choice_kind::rigid, r}, 1, 0,
          [&] {
            for (std::size_t j : m) covered_[j] = 1;
          },
          [&] {
            for (std::size_t j : m) covered_[j] = 0;
          });
    }
    if (group_[i] >= 0) {
      const int g = group_[i];
      const bool first = group_used_[g] == 0;
      step(
          {choice_kind::merge, i}, first ? 1 : 0, 0,
          [&] {
            covered_[i] = 1;
            ++group_used_[g];
          },
          [&] {
            covered_[i] = 0;
            --group_used_[g];
          });
    }
    if (!singles_[i].empty()) {
      step(
          {choice_kind::single, i}, 1, 0, [&] { covered_[i] = 1; }, [&] { covered_[i] = 0; });
    }
    if (singles_[i].empty() && group_[i] < 0) {
      step(
          {choice_kind::unmatched, i}, 0, 1, [&] { covered_[i] = 1; }, [&] { covered_[i] = 0; });
    }
  }

  // One reading per combination of single readings, ranked by the documented rule.
  std::vector<reading> expand_solutions() {
    struct slot {
      std::size_t first;
      std::size_t size;
      std::vector<pattern_instance> options;
    };

    std::vector<reading> out;
    for (const auto& sol : solutions_) {
      std::vector<slot> slots;
      std::array<std::vector<std::size_t>, 3> groups;
      std::vector<formula> unmatched;
      for (const choice& c : sol) {
        switch (c.kind) {
          case choice_kind::rigid: {
            const auto& cand = cands_[c.index];
            slots.push_back({cand.members.front(), cand.members.size(), {cand.inst}});
            break;
          }
          case choice_kind::single:
            slots.push_back({c.index, 1, singles_[c.index]});
            break;
          case choice_kind::merge:
            groups[group_[c.index]].push_back(c.index);
            break;
          case choice_kind::unmatched:
            unmatched.push_back(conj_[c.index]);
            break;
        }
      }
      for (std::size_t g = 0; g < 3; ++g) {
        if (groups[g].empty())
          continue;
        std::vector<formula> props;
        for (std::size_t j : groups[g]) {
          formula c = conj_[j];
          props.push_back(g == 0 ? c[0] : c[0][0]);
        }
        std::sort(props.begin(), props.end(), by_name);
        const int n = static_cast<int>(props.size());
        slots.push_back({groups[g].front(), groups[g].size(), {{group_patterns[g], props, n}}});
      }
      std::sort(slots.begin(), slots.end(),
                [](const slot& a, const slot& b) { return a.first < b.first; });
      // Cartesian product of the slots' options.
      std::vector<std::size_t> pick(slots.size(), 0);
      while (out.size() < max_readings) {
        reading r;
        for (std::size_t s = 0; s < slots.size(); ++s) {
          r.parts.push_back(slots[s].options[pick[s]]);
          r.sizes.push_back(slots[s].size);
        }
        r.unmatched = unmatched;
        out.push_back(std::move(r));
        std::size_t s = 0;
        while (s < slots.size() && ++pick[s] == slots[s].options.size()) pick[s++] = 0;
        if (s == slots.size())
          break;
      }
    }
    rank(out);
    return out;
  }

 public:
  static void rank(std::vector<reading>& rs) {
    auto key = [](const reading& r) {
      std::vector<std::size_t> sizes = r.sizes;
      std::sort(sizes.rbegin(), sizes.rend());
      std::size_t non_paper = 0;
      std::vector<int> kinds;
      for (const auto& p : r.parts) {
        non_paper += in_paper_dataset(p.p) ? 0 : 1;
        kinds.push_back(static_cast<int>(p.p));
      }
      std::sort(kinds.begin(), kinds.end());
      return std::make_tuple(r.unmatched.size(), r.parts.size(), std::move(sizes), non_paper,
                             std::move(kinds));
    };
    std::stable_sort(rs.begin(), rs.end(), [&](const reading& a, const reading& b) {
      auto ka = key(a), kb = key(b);
      if (std::get<0>(ka) != std::get<0>(kb))
        return std::get<0>(ka) < std::get<0>(kb);
      if (std::get<1>(ka) != std::get<1>(kb))
        return std::get<1>(ka) < std::get<1>(kb);
      if (std::get<2>(ka) != std::get<2>(kb))
        return std::get<2>(ka) > std::get<2>(kb);
      if (std::get<3>(ka) != std::get<3>(kb))
        return std::get<3>(ka) < std::get<3>(kb);
      return std::get<4>(ka) < std::get<4>(kb);
    });
    std::vector<reading> unique;
    for (auto& r : rs) {
      bool dup = std::any_of(unique.begin(), unique.end(),
                             [&](const reading& u) { return u.parts == r.parts; });
      if (!dup)
        unique.push_back(std::move(r));
    }
    rs = std::move(unique);
  }

 private:
  const recognize_options& opt_;
  std::vector<pattern> rigid_;
  std::set<shape_sig> link_sigs_;  // conjuncts of the rigid patterns' two-prop instances
  std::map<std::tuple<int, std::size_t, int>, shape_sig> sigs_;
  bool truncated_ = false;

  std::vector<formula> conj_;
  std::unordered_map<std::uint32_t, std::size_t> index_;
  std::vector<std::vector<pattern_instance>> singles_;
  std::vector<int> group_;
  std::vector<candidate> cands_;
  std::vector<std::vector<std::size_t>> covering_;
  std::set<std::vector<std::size_t>> seen_;
  std::vector<char> covered_;
  std::array<int, 3> group_used_{};
  std::vector<choice> stack_;
  std::vector<std::vector<choice>> solutions_;
  cost best_{0, 0}, cost_{0, 0};
  std::size_t steps_ = 0;
};

}  // namespace

std::string to_string(const pattern_instance& instance) {
  std::string out(pattern_name(instance.p));
  out += '(';
  for (std::size_t i = 0; i < instance.props.size(); ++i) {
    if (i)
      out += ", ";
    out += instance.props[i].ap_name();
  }
  if (arity(instance.p).kind == arity_kind::counted)
    out += ", n=" + std::to_string(instance.n);
  out += ')';
  return out;
}

std::string_view shape_name(recognition::shape_kind shape) noexcept {
  switch (shape) {
    case recognition::shape_kind::single:
      return "single";
    case recognition::shape_kind::conjunction:
      return "conjunction";
    case recognition::shape_kind::disjunction:
      return "disjunction";
    case recognition::shape_kind::unknown:
      return "unknown";
  }
  return "unknown";
}

namespace {

using reading = std::vector<pattern_instance>;

// Readings of a normalized formula that is not a disjunction: (readings best first, unmatched
// of the best reading).
std::pair<std::vector<reading>, std::vector<formula>> recognize_conjunctive(recognizer& rec,
                                                                            formula g) {
  std::vector<reading> readings;
  if (!g.is(op::And)) {
    for (auto& inst : rec.singles(g, true)) readings.push_back({std::move(inst)});
    if (readings.empty())
      return {{}, {g}};
    return {readings, {}};
  }
  auto rs = rec.partition({g.children().begin(), g.children().end()});
  if (rs.empty())
    return {{}, {g.children().begin(), g.children().end()}};
  std::vector<formula> unmatched = rs.front().unmatched;
  for (auto& r : rs) readings.push_back(std::move(r.parts));
  return {readings, unmatched};
}

}  // namespace

namespace {

recognition run(recognizer& rec, formula f) {
  const recognize_options& options = rec.options();
  rec.reset_truncated();
  const formula g = rec.normalize(f);
  recognition out;
  std::vector<reading> readings;
  if (g.is(op::Or)) {
    for (auto& inst : rec.singles(g, true)) readings.push_back({std::move(inst)});
    if (!readings.empty()) {
      out.shape = recognition::shape_kind::single;
    } else {
      // Each disjunct must be one instance; combine their readings.
      std::vector<std::vector<pattern_instance>> options_per_disjunct;
      for (formula d : g.children()) {
        auto [rs, unmatched] = recognize_conjunctive(rec, d);
        std::vector<pattern_instance> singles;
        if (unmatched.empty()) {
          for (auto& r : rs) {
            if (r.size() == 1)
              singles.push_back(r.front());
          }
        }
        if (singles.empty()) {
          out.unmatched.push_back(d);
        } else {
          options_per_disjunct.push_back(std::move(singles));
        }
      }
      std::vector<std::size_t> pick(options_per_disjunct.size(), 0);
      while (!options_per_disjunct.empty() && readings.size() < max_readings) {
        reading r;
        for (std::size_t s = 0; s < pick.size(); ++s) r.push_back(options_per_disjunct[s][pick[s]]);
        readings.push_back(std::move(r));
        std::size_t s = 0;
        while (s < pick.size() && ++pick[s] == options_per_disjunct[s].size()) pick[s++] = 0;
        if (s == pick.size())
          break;
      }
      out.shape = out.unmatched.empty() ? recognition::shape_kind::disjunction
                                        : recognition::shape_kind::unknown;
    }
  } else {
    auto [rs, unmatched] = recognize_conjunctive(rec, g);
    readings = std::move(rs);
    out.unmatched = std::move(unmatched);
    if (!out.unmatched.empty() || readings.empty()) {
      out.shape = recognition::shape_kind::unknown;
    } else {
      out.shape = readings.front().size() == 1 ? recognition::shape_kind::single
                                               : recognition::shape_kind::conjunction;
    }
  }
  if (!readings.empty()) {
    out.parts = readings.front();
    for (std::size_t i = 1;
         i < readings.size() && out.alternatives.size() < options.max_alternatives; ++i) {
      out.alternatives.push_back(readings[i]);
    }
  }
  out.truncated = rec.truncated();
  return out;
}

}  // namespace

struct pattern_recognizer::impl {
  recognize_options options;
  recognizer rec;

  explicit impl(const recognize_options& o) : options(o), rec(options) {}
};

pattern_recognizer::pattern_recognizer(const recognize_options& options)
    : impl_(std::make_unique<impl>(options)) {}

pattern_recognizer::~pattern_recognizer() = default;
pattern_recognizer::pattern_recognizer(pattern_recognizer&&) noexcept = default;
pattern_recognizer& pattern_recognizer::operator=(pattern_recognizer&&) noexcept = default;

recognition pattern_recognizer::recognize(formula f) {
  return run(impl_->rec, f);
}

recognition recognize(formula f, const recognize_options& options) {
  return pattern_recognizer(options).recognize(f);
}

std::vector<pattern_instance> recognize_single(formula f, const recognize_options& options) {
  const recognition r = recognize(f, options);
  std::vector<pattern_instance> out;
  if (r.shape != recognition::shape_kind::single)
    return out;
  out.push_back(r.parts.front());
  for (const auto& alt : r.alternatives) {
    if (alt.size() == 1)
      out.push_back(alt.front());
  }
  return out;
}

}  // namespace lang2ltl::ltl
