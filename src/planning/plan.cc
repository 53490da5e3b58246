// SPDX-License-Identifier: MIT
// plan(): translation, product search, and the diagnosis of a missing plan.
#include "lang2ltl/planning/plan.hh"

#include <algorithm>
#include <functional>
#include <set>
#include <unordered_map>

#include "lang2ltl/automata/emptiness.hh"
#include "lang2ltl/core/error.hh"
#include "lang2ltl/ltl/print.hh"
#include "lang2ltl/ltl/substitute.hh"

namespace lang2ltl::planning {
namespace {

using ltl::formula;
using ltl::op;

// `f` with every proposition in `names` replaced by false.
formula substitute_false(formula f, const std::set<std::string>& names) {
  std::unordered_map<std::string, formula> by_name;
  for (const auto& n : names) by_name.emplace(n, formula::ff());
  return ltl::substitute(f, by_name);
}

std::vector<formula> conjuncts_of(formula f) {
  if (f.is(op::And)) return {f.children().begin(), f.children().end()};
  return {f};
}

// Smallest subset (by size, then lexicographic) of `parts` for which `fails` holds; at most
// `cap` checks. Returns the indices and whether the search was complete.
std::pair<std::vector<std::size_t>, bool> smallest_failing_subset(
    std::size_t n, std::uint32_t cap, const std::function<bool(const std::vector<std::size_t>&)>& fails) {
  std::uint32_t checks = 0;
  for (std::size_t k = 1; k < n; ++k) {
    std::vector<std::size_t> idx(k);
    for (std::size_t i = 0; i < k; ++i) idx[i] = i;
    while (true) {
      if (checks++ >= cap) return {{}, false};
      if (fails(idx)) return {idx, true};
      // Next combination.
      std::size_t i = k;
      while (i > 0 && idx[i - 1] == n - k + i - 1) --i;
      if (i == 0) break;
      ++idx[i - 1];
      for (std::size_t j = i; j < k; ++j) idx[j] = idx[j - 1] + 1;
    }
  }
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  return {all, true};  // only the whole set fails
}

formula conjunction(const std::vector<formula>& parts, const std::vector<std::size_t>& idx) {
  std::vector<formula> fs;
  for (auto i : idx) fs.push_back(parts[i]);
  return fs.size() == 1 ? fs[0] : formula::And(std::move(fs));
}

std::string join(const std::vector<std::string>& xs, const char* last_sep) {
  std::string out;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (i) out += (i + 1 == xs.size()) ? last_sep : ", ";
    out += xs[i];
  }
  return out;
}

// ---- obstacle explanations -----------------------------------------------------------------

// Propositions p such that `f` is a conjunction of literals containing !p (G's body).
void negated_aps(formula f, std::vector<std::string>& out) {
  if (f.is(op::Not) && f[0].is_ap()) {
    out.push_back(f[0].ap_name());
  } else if (f.is(op::Not) && f[0].is(op::Or)) {
    for (auto c : f[0].children()) {
      if (c.is_ap()) out.push_back(c.ap_name());
    }
  } else if (f.is(op::And)) {
    for (auto c : f.children()) negated_aps(c, out);
  }
}

// Propositions that must hold at some position for `f` to hold: F p, F(p & ...), g U p.
void reached_aps(formula f, std::vector<std::string>& out) {
  if (f.is_ap()) {
    out.push_back(f.ap_name());
  } else if (f.is(op::And)) {
    for (auto c : f.children()) reached_aps(c, out);
  }
}

struct obstacle_finder {
  const maps::semantic_map& m;

  std::vector<char> nodes_with(const std::vector<std::string>& props) const {
    const auto& g = m.graph();
    std::vector<char> out(g.num_nodes(), 0);
    std::set<std::uint32_t> lms;
    for (const auto& p : props) {
      if (auto l = m.find_proposition(p)) lms.insert(*l);
    }
    for (std::uint32_t v = 0; v < g.num_nodes(); ++v) {
      for (auto l : g.at(v).landmarks) out[v] |= lms.count(l) ? 1 : 0;
    }
    return out;
  }

  // Whether a node in `target` is reachable from the start without entering `blocked`.
  bool reachable(const std::vector<char>& target, const std::vector<char>& blocked) const {
    const auto& g = m.graph();
    const auto s = g.start();
    if (!blocked.empty() && blocked[s]) return false;
    std::vector<char> seen(g.num_nodes(), 0);
    std::vector<std::uint32_t> q{s};
    seen[s] = 1;
    for (std::size_t h = 0; h < q.size(); ++h) {
      const auto v = q[h];
      if (target[v]) return true;
      for (auto w : g.successors(v)) {
        if (seen[w] || (!blocked.empty() && blocked[w])) continue;
        seen[w] = 1;
        q.push_back(w);
      }
    }
    return false;
  }

  void explain(const std::vector<formula>& conflict, std::vector<std::string>& out) const {
    const auto& g = m.graph();
    const std::string start = g.at(g.start()).id;
    std::vector<std::string> avoid;  // G !x
    struct goal {
      std::string prop;
      std::vector<std::string> local_avoid;  // !x U y
    };
    std::vector<goal> goals;
    for (auto c : conflict) {
      if (c.is(op::G)) {
        negated_aps(c[0], avoid);
      } else if (c.is(op::F)) {
        std::vector<std::string> r;
        reached_aps(c[0], r);
        for (auto& p : r) goals.push_back({p, {}});
      } else if (c.is(op::U)) {
        std::vector<std::string> r, a;
        reached_aps(c[1], r);
        negated_aps(c[0], a);
        for (auto& p : r) goals.push_back({p, a});
      }
    }
    std::sort(avoid.begin(), avoid.end());
    avoid.erase(std::unique(avoid.begin(), avoid.end()), avoid.end());
    const auto avoided_nodes = nodes_with(avoid);
    for (const auto& x : avoid) {
      if (nodes_with({x})[g.start()]) out.push_back("the robot starts at " + start + ", which is " + x);
    }
    std::set<std::string> done;
    for (const auto& gl : goals) {
      if (!done.insert(gl.prop).second) continue;
      const auto target = nodes_with({gl.prop});
      if (std::none_of(target.begin(), target.end(), [](char c) { return c != 0; })) continue;
      if (!reachable(target, {})) {
        out.push_back("no node with " + gl.prop + " can be reached from " + start);
        continue;
      }
      std::vector<std::string> blockers = avoid;
      blockers.insert(blockers.end(), gl.local_avoid.begin(), gl.local_avoid.end());
      std::sort(blockers.begin(), blockers.end());
      blockers.erase(std::unique(blockers.begin(), blockers.end()), blockers.end());
      if (blockers.empty()) continue;
      if (reachable(target, nodes_with(blockers))) continue;
      if (nodes_with(blockers)[g.start()]) continue;  // said above (or trivially blocked)
      std::vector<std::string> single;
      for (const auto& x : blockers) {
        if (!reachable(target, nodes_with({x}))) single.push_back(x);
      }
      const auto& names = single.empty() ? blockers : single;
      out.push_back("every path from " + start + " to " + gl.prop + " passes " +
                    join(names, single.empty() ? " or " : " and "));
    }
    (void)avoided_nodes;
  }
};

std::string formulas_text(const std::vector<formula>& fs) {
  std::vector<std::string> parts;
  for (auto f : fs) parts.push_back(ltl::to_infix(f));
  return join(parts, " and ");
}

}  // namespace

const char* to_string(plan_result::status s) noexcept {
  return s == plan_result::status::plan ? "plan" : "unsat";
}

const char* to_string(plan_result::cause c) noexcept {
  switch (c) {
    case plan_result::cause::none: return "none";
    case plan_result::cause::unsatisfiable_formula: return "unsatisfiable_formula";
    case plan_result::cause::missing_proposition: return "missing_proposition";
    case plan_result::cause::map_conflict: return "map_conflict";
  }
  return "?";
}

plan_result plan(const maps::semantic_map& m, ltl::formula f, const plan_options& options) {
  if (!m.has_graph()) {
    report_input_error("map " + (m.name().empty() ? std::string("(unnamed)") : m.name()) +
                       " has no graph to plan on");
  }
  const auto& g = m.graph();
  plan_result res;
  // Propositions of the formula that label no node.
  std::vector<char> placed(m.num_landmarks(), 0);
  for (const auto& n : g.nodes()) {
    for (auto l : n.landmarks) placed[l] = 1;
  }
  std::set<std::string> missing;
  for (auto ap : f.atomic_propositions()) {
    auto l = m.find_proposition(ap.ap_name());
    if (!l || !placed[*l]) {
      missing.insert(ap.ap_name());
      res.missing_propositions.push_back(ap.ap_name());
    }
  }
  auto describe_missing = [&](const std::string& p) {
    auto l = m.find_proposition(p);
    if (l) return p + " (landmark \"" + m.landmarks()[*l].key + "\" is on no node)";
    return p + " (not a landmark of this map)";
  };

  const search_options so{.steps = options.steps,
                          .max_cycle_work = options.max_cycle_work,
                          .max_product_states = options.max_product_states};
  const automata::tgba aut = automata::translate(f, options.translation);
  res.automaton_states = aut.num_states();
  search_result sr = find_shortest_lasso(m, aut, so);
  res.stats = sr.stats;
  if (sr.walk) {
    res.outcome = plan_result::status::plan;
    res.optimal = sr.optimal;
    res.prefix_nodes = sr.walk->prefix;
    res.cycle_nodes = sr.walk->cycle;
    for (auto v : res.prefix_nodes) res.prefix.push_back(g.at(v).id);
    for (auto v : res.cycle_nodes) res.cycle.push_back(g.at(v).id);
    std::vector<std::uint32_t> walk = res.prefix_nodes;
    walk.insert(walk.end(), res.cycle_nodes.begin(), res.cycle_nodes.end());
    for (std::size_t i = 0; i < walk.size(); ++i) {
      for (auto l : g.at(walk[i]).landmarks) {
        if (i > 0) {
          const auto& prev = g.at(walk[i - 1]).landmarks;
          if (std::find(prev.begin(), prev.end(), l) != prev.end()) continue;
        }
        res.visits.push_back(landmark_visit{m.landmarks()[l].key, m.landmarks()[l].proposition,
                                            g.at(walk[i]).id, i, i >= res.prefix_nodes.size()});
      }
    }
    for (const auto& p : missing) {
      res.warnings.push_back("proposition " + describe_missing(p) + " labels no node; it is false everywhere");
    }
    return res;
  }

  res.outcome = plan_result::status::unsat;
  const std::string where = "map " + (m.name().empty() ? std::string("(unnamed)") : m.name());
  if (!options.diagnose) {
    res.why = plan_result::cause::map_conflict;
    res.reason = "no walk on " + where + " satisfies the formula";
    res.conflict = {f};
    return res;
  }
  const auto parts = conjuncts_of(f);
  auto unsat_formula = [&](formula h) {
    return automata::is_empty(automata::translate(h, options.translation));
  };
  auto pick = [&](const std::vector<std::size_t>& idx) {
    std::vector<formula> out;
    for (auto i : idx) out.push_back(parts[i]);
    return out;
  };

  // (a) The formula itself is unsatisfiable.
  if (automata::is_empty(aut)) {
    res.why = plan_result::cause::unsatisfiable_formula;
    auto [idx, complete] = smallest_failing_subset(parts.size(), options.max_conflict_checks,
                                                   [&](const std::vector<std::size_t>& s) {
                                                     return unsat_formula(conjunction(parts, s));
                                                   });
    res.conflict = complete ? pick(idx) : std::vector<formula>{f};
    res.conflict_minimal = complete;
    res.reason = "the formula is unsatisfiable by itself (no walk on any map satisfies it)";
    if (complete && idx.size() < parts.size()) {
      res.reason += ": " + formulas_text(res.conflict) + " contradict each other";
    }
    return res;
  }

  // (b) It needs a proposition that labels no node.
  if (!missing.empty()) {
    if (unsat_formula(substitute_false(f, missing))) {
      res.why = plan_result::cause::missing_proposition;
      std::vector<std::string> names;
      for (const auto& p : missing) names.push_back(describe_missing(p));
      auto [idx, complete] = smallest_failing_subset(
          parts.size(), options.max_conflict_checks, [&](const std::vector<std::size_t>& s) {
            return unsat_formula(substitute_false(conjunction(parts, s), missing));
          });
      res.conflict = complete ? pick(idx) : std::vector<formula>{f};
      res.conflict_minimal = complete;
      res.reason = "no node of " + where + " is labelled " + join(names, " or ") +
                   ", and the formula cannot hold without " +
                   (missing.size() == 1 ? "it" : "them");
      return res;
    }
  }

  // (c) The map forbids it: the smallest set of conjuncts without a walk here.
  res.why = plan_result::cause::map_conflict;
  search_options exist = so;
  exist.existence_only = true;
  auto no_walk = [&](const std::vector<std::size_t>& s) {
    const auto a = automata::translate(conjunction(parts, s), options.translation);
    return !find_shortest_lasso(m, a, exist).walk.has_value();
  };
  auto [idx, complete] = smallest_failing_subset(parts.size(), options.max_conflict_checks, no_walk);
  res.conflict = complete ? pick(idx) : std::vector<formula>{f};
  res.conflict_minimal = complete;
  obstacle_finder{m}.explain(res.conflict, res.obstacles);
  const std::string start = g.at(g.start()).id;
  if (res.conflict.size() == 1) {
    res.reason = "no walk from " + start + " on " + where + " satisfies " +
                 ltl::to_infix(res.conflict[0]);
  } else {
    res.reason = "on " + where + ", no walk from " + start + " satisfies " +
                 formulas_text(res.conflict) + " together";
  }
  if (!res.obstacles.empty()) res.reason += ": " + join(res.obstacles, "; ");
  if (!missing.empty()) {
    std::vector<std::string> names;
    for (const auto& p : missing) names.push_back(describe_missing(p));
    res.warnings.push_back("no node is labelled " + join(names, " or "));
  }
  return res;
}

}  // namespace lang2ltl::planning
