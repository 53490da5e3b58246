// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The product of a semantic map's graph with a TGBA and the search for a shortest accepting
/// lasso in it (planning stage), explored on the fly with flat arrays, BFS and an iterative
/// Tarjan pass. Both trace semantics of DESIGN §3 (entering by default, raw on request).
/// Entry point: `find_shortest_lasso`; `plan` (planning/plan.hh) wraps it with diagnosis.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "lang2ltl/automata/tgba.hh"
#include "lang2ltl/maps/semantic_map.hh"

namespace lang2ltl::planning {

/// How a walk on the map becomes the word the automaton reads (DESIGN §3).
enum class step_semantics : std::uint8_t {
  /// The automaton reads one letter per block of equal label sets: moving between nodes with
  /// equal label sets (all landmarks, not only the formula's) and staying do not step it. A
  /// walk that ends at one node (or among nodes of one label set) reads that label set
  /// forever. This makes the X patterns read "next different place".
  entering,
  /// Every move or stay is one step: the word is one letter per position of the walk.
  raw,
};

struct search_options {
  step_semantics steps = step_semantics::entering;
  /// Work budget of the exact minimisation (expansions in cycle searches after the first
  /// plan is known). Beyond it the best lasso so far is returned with `optimal == false`.
  std::uint64_t max_cycle_work = std::uint64_t{1} << 22;
  /// More discovered product states than this throws lang2ltl::error (kind limit).
  std::uint64_t max_product_states = std::uint64_t{1} << 27;
  /// The exact cycle search keeps a table of (SCC state, marks collected) pairs; beyond this
  /// many entries (or 16 marks) a greedy mark-by-mark cycle is used and `optimal` is false.
  std::uint64_t max_cycle_table = std::uint64_t{1} << 26;
  /// Stop at the first accepting lasso found (emptiness check only; not minimised).
  bool existence_only = false;
};

/// A walk as node indices: `prefix` then `cycle` repeated forever. The cycle is never empty;
/// a one-node cycle `[v]` means "stay at v forever" (in both semantics). Consecutive
/// positions are equal (a stay) or joined by an edge, and so are cycle.back() and
/// cycle.front(); prefix[0] (or cycle[0] when the prefix is empty) is the start node.
struct lasso_walk {
  std::vector<std::uint32_t> prefix;
  std::vector<std::uint32_t> cycle;
  std::size_t steps() const noexcept { return prefix.size() + cycle.size(); }
};

struct search_stats {
  std::uint64_t product_states = 0;  ///< product states discovered
  std::uint64_t cycle_work = 0;      ///< expansions spent in cycle searches
  std::uint32_t cycle_searches = 0;  ///< candidate cycle states tried
};

struct search_result {
  /// The lasso, or nullopt when no walk from the start satisfies the automaton.
  std::optional<lasso_walk> walk;
  /// The walk has the fewest positions |prefix| + |cycle| among all lassos of the product
  /// (false when a budget or the greedy cycle fallback cut the search short).
  bool optimal = false;
  search_stats stats;
};

/// Per graph node, the letter over `a.aps()`: bit i is set when the node carries a landmark
/// whose proposition is `a.aps()[i]`'s name. \pre m.has_graph()
std::vector<automata::letter> node_letters(const maps::semantic_map& m, const automata::tgba& a);

/// Finds a lasso of the product of `m`'s graph (from its start node) and `a` with the fewest
/// positions |prefix| + |cycle| (exact unless `optimal` comes back false). The product is
/// built on the fly in BFS order up to the depth where no shorter lasso can start; an
/// iterative Tarjan pass finds the SCCs that carry every acceptance mark; candidate cycle
/// states are tried in order of distance with a BFS over (state, marks collected), each
/// bounded by the best length so far. Returned walks are reduced: the cycle is primitive
/// and the prefix does not end with the cycle's last node.
/// \pre m.has_graph() \throws lang2ltl::error (kind limit) over `max_product_states`.
search_result find_shortest_lasso(const maps::semantic_map& m, const automata::tgba& a,
                                  const search_options& options = {});

}  // namespace lang2ltl::planning
