// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Synthetic semantic maps (maps stage) for tests and benchmarks: 4-connected grids and random
/// connected graphs with landmarks placed at seeded random nodes. Deterministic for a seed on
/// every platform (own PRNG). Entry points: `make_grid_map`, `make_random_map`.

#include <cstdint>
#include <string>
#include <vector>

#include "lang2ltl/maps/semantic_map.hh"

namespace lang2ltl::maps {

struct grid_map_options {
  std::uint32_t width = 10;   ///< columns
  std::uint32_t height = 10;  ///< rows
  /// Landmark keys to place; each on `copies` distinct random nodes other than the start
  /// (the default letters are those of Lang2LTL, which avoid the LBT operators e, f, i, t).
  std::vector<std::string> landmarks = {"a", "b", "c", "d", "h"};
  std::uint32_t copies = 1;
  std::uint64_t seed = 1;
  /// Fraction of nodes (never the start, never a landmark node) removed as walls; the
  /// remaining graph may be disconnected.
  double wall_fraction = 0.0;
};

/// A width x height grid, nodes "x{col}_y{row}", start "x0_y0", undirected 4-neighbour edges.
semantic_map make_grid_map(const grid_map_options& options);

struct random_map_options {
  std::uint32_t num_nodes = 8;
  /// Extra random edges per node on top of a random spanning tree (so the graph is
  /// connected when undirected).
  double extra_edges_per_node = 0.5;
  /// Make every edge one-way, in a random direction.
  bool directed = false;
  std::vector<std::string> landmarks = {"a", "b", "c"};
  /// Probability that a node carries a given landmark (independently per landmark and node;
  /// nodes may carry several landmarks or none, landmarks may be on no node).
  double landmark_probability = 0.3;
  std::uint64_t seed = 1;
};

/// Random graph, nodes "n0".."n{N-1}", start "n0".
semantic_map make_random_map(const random_map_options& options);

}  // namespace lang2ltl::maps
