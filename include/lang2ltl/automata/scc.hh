// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Strongly connected components of a TGBA (automata stage), computed by an iterative Tarjan
/// walk from the initial state. Used by post-processing (trimming, mark reduction), by
/// emptiness and by clients such as the planner. Entry point: `compute_sccs`.

#include <cstdint>
#include <vector>

#include "lang2ltl/automata/tgba.hh"

namespace lang2ltl::automata {

/// The SCCs reachable from the initial state. SCCs are numbered in reverse topological order:
/// every edge leaving SCC `c` goes to an SCC with a smaller number.
struct scc_info {
  static constexpr std::uint32_t unreachable = UINT32_MAX;
  /// The SCC of each state, or `unreachable`.
  std::vector<std::uint32_t> scc_of;
  /// Per SCC: union of the marks of its internal edges.
  std::vector<mark_set> marks;
  /// Per SCC: has at least one internal edge (so it contains a cycle).
  std::vector<bool> has_cycle;
  /// Per SCC: has a cycle and its internal edges carry every acceptance mark.
  std::vector<bool> accepting;
  /// Per SCC: accepting, or can reach an accepting SCC.
  std::vector<bool> useful;

  std::uint32_t num_sccs() const noexcept { return static_cast<std::uint32_t>(marks.size()); }
};

/// Tarjan's algorithm without recursion. O(states + edges).
scc_info compute_sccs(const tgba& a);

}  // namespace lang2ltl::automata
