// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Semantic maps (maps stage): a landmark database (key -> attributes) with injective,
/// reversible LTL proposition names, and an optional movement graph (start node, nodes that
/// may carry landmarks, undirected or directed edges; the robot may always stay put).
/// Read them with `parse_semantic_map` (maps/parse.hh); build them with the methods below.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "lang2ltl/core/error.hh"

namespace lang2ltl::maps {

/// Attribute name -> value, as text, in file order. JSON strings keep their content; numbers
/// keep their source text ("111", "3.50"); booleans are "true"/"false"; null is ""; arrays of
/// scalars are joined with ", " ("glass, grey"); anything else is compact JSON text.
using attribute_list = std::vector<std::pair<std::string, std::string>>;

/// The proposition a landmark key maps to before collisions are resolved: ASCII letters
/// lower-cased, common Latin-1 accented letters folded ("é" -> "e"), apostrophes dropped
/// ("Dunkin' Donuts" -> "dunkin_donuts"), every other run of spaces or punctuation becomes one
/// `_` between words ("Stuart St @ Tremont St" -> "stuart_st_tremont_st"); other non-ASCII
/// characters are kept. Empty when nothing is left.
std::string base_proposition_name(std::string_view key);

struct landmark {
  std::string key;          ///< as written in the map ("desk A")
  std::string proposition;  ///< its LTL proposition, unique in the map ("desk_a")
  attribute_list attributes;
};

/// A graph node. `landmarks` are indices into semantic_map::landmarks().
struct node {
  std::string id;
  std::vector<std::uint32_t> landmarks;
  std::optional<std::array<double, 2>> xy;
};

/// An edge between node indices; undirected unless `directed` (then only from -> to).
struct graph_edge {
  std::uint32_t from = 0;
  std::uint32_t to = 0;
  bool directed = false;
};

/// The movement graph: nodes 0..num_nodes()-1, adjacency in compressed rows (sorted, no
/// duplicates, no self loops: staying is always allowed and is not an edge).
class map_graph {
 public:
  std::uint32_t num_nodes() const noexcept { return static_cast<std::uint32_t>(nodes_.size()); }
  std::size_t num_arcs() const noexcept { return targets_.size(); }
  const node& at(std::uint32_t v) const noexcept { return nodes_[v]; }
  std::span<const node> nodes() const noexcept { return nodes_; }
  std::uint32_t start() const noexcept { return start_; }
  /// Nodes reachable from `v` in one move.
  std::span<const std::uint32_t> successors(std::uint32_t v) const noexcept {
    return {targets_.data() + offsets_[v], targets_.data() + offsets_[v + 1]};
  }
  std::optional<std::uint32_t> find_node(std::string_view id) const;

  /// Builds a graph (self loops and duplicate edges are dropped).
  /// \throws std::invalid_argument on an out-of-range index or a duplicate node id.
  static map_graph make(std::vector<node> nodes, std::uint32_t start,
                        std::span<const graph_edge> edges);

 private:
  std::vector<node> nodes_;
  std::uint32_t start_ = 0;
  std::vector<std::size_t> offsets_{0};
  std::vector<std::uint32_t> targets_;
  std::unordered_map<std::string, std::uint32_t> by_id_;
};

/// A named landmark database with an optional graph.
class semantic_map {
 public:
  semantic_map() = default;
  explicit semantic_map(std::string name) : name_(std::move(name)) {}

  const std::string& name() const noexcept { return name_; }
  void set_name(std::string name) { name_ = std::move(name); }

  std::span<const landmark> landmarks() const noexcept { return landmarks_; }
  std::uint32_t num_landmarks() const noexcept {
    return static_cast<std::uint32_t>(landmarks_.size());
  }
  /// Adds a landmark and gives it a proposition: its base name, or, when that is empty,
  /// reserved ("t", "f", "i", "e", "true", "false", "xor") or taken, the first free of
  /// base_2, base_3, ... ("landmark_2"... for an empty base). Deterministic in insertion order.
  /// \throws std::invalid_argument when the key is already present.
  std::uint32_t add_landmark(std::string key, attribute_list attributes = {});
  /// Exact key lookup.
  std::optional<std::uint32_t> find_landmark(std::string_view key) const;
  /// Proposition -> landmark (the reverse mapping).
  std::optional<std::uint32_t> find_proposition(std::string_view proposition) const;

  bool has_graph() const noexcept { return has_graph_; }
  /// \pre has_graph()
  const map_graph& graph() const noexcept { return graph_; }
  void set_graph(map_graph g) {
    graph_ = std::move(g);
    has_graph_ = true;
  }

  /// Problems that did not stop loading (e.g. a landmark on no node, when allowed).
  std::span<const diagnostic> warnings() const noexcept { return warnings_; }
  void add_warning(diagnostic d) { warnings_.push_back(std::move(d)); }

 private:
  std::string name_;
  std::vector<landmark> landmarks_;
  std::unordered_map<std::string, std::uint32_t> by_key_;
  std::unordered_map<std::string, std::uint32_t> by_prop_;
  map_graph graph_;
  bool has_graph_ = false;
  std::vector<diagnostic> warnings_;
};

}  // namespace lang2ltl::maps
