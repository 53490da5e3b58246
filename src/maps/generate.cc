// SPDX-License-Identifier: MIT
#include "lang2ltl/maps/generate.hh"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lang2ltl::maps {
namespace {

// splitmix64: small, fast and the same on every platform (std distributions are not).
class rng {
 public:
  explicit rng(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, n).
  std::uint32_t below(std::uint32_t n) {
    return static_cast<std::uint32_t>((static_cast<unsigned __int128>(next()) * n) >> 64);
  }
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t s_;
};

}  // namespace

semantic_map make_grid_map(const grid_map_options& o) {
  if (o.width == 0 || o.height == 0) throw std::invalid_argument("make_grid_map: empty grid");
  const std::uint64_t total64 = std::uint64_t{o.width} * o.height;
  if (total64 > (1u << 30)) throw std::invalid_argument("make_grid_map: grid too large");
  const auto total = static_cast<std::uint32_t>(total64);
  rng r(o.seed);
  semantic_map m("grid_" + std::to_string(o.width) + "x" + std::to_string(o.height));
  std::vector<std::vector<std::uint32_t>> labels(total);
  std::vector<bool> used(total, false);
  used[0] = true;
  std::uint32_t n_used = 1;
  for (const auto& key : o.landmarks) {
    const std::uint32_t id = m.add_landmark(key, {{"kind", "synthetic"}});
    for (std::uint32_t c = 0; c < o.copies && total > 1; ++c) {
      std::uint32_t v;
      if (n_used < total) {
        do {
          v = 1 + r.below(total - 1);
        } while (used[v]);
        used[v] = true;
        ++n_used;
      } else {
        v = 1 + r.below(total - 1);
      }
      labels[v].push_back(id);
    }
  }
  std::vector<bool> wall(total, false);
  if (o.wall_fraction > 0) {
    for (std::uint32_t v = 1; v < total; ++v) {
      if (!used[v] && r.unit() < o.wall_fraction) wall[v] = true;
    }
  }
  std::vector<std::uint32_t> index(total, UINT32_MAX);
  std::vector<node> nodes;
  nodes.reserve(total);
  for (std::uint32_t y = 0; y < o.height; ++y) {
    for (std::uint32_t x = 0; x < o.width; ++x) {
      const std::uint32_t v = y * o.width + x;
      if (wall[v]) continue;
      index[v] = static_cast<std::uint32_t>(nodes.size());
      nodes.push_back(node{"x" + std::to_string(x) + "_y" + std::to_string(y),
                           std::move(labels[v]),
                           std::array<double, 2>{double(x), double(y)}});
    }
  }
  std::vector<graph_edge> edges;
  edges.reserve(2 * nodes.size());
  for (std::uint32_t y = 0; y < o.height; ++y) {
    for (std::uint32_t x = 0; x < o.width; ++x) {
      const std::uint32_t v = y * o.width + x;
      if (wall[v]) continue;
      if (x + 1 < o.width && !wall[v + 1]) edges.push_back({index[v], index[v + 1], false});
      if (y + 1 < o.height && !wall[v + o.width]) {
        edges.push_back({index[v], index[v + o.width], false});
      }
    }
  }
  m.set_graph(map_graph::make(std::move(nodes), 0, edges));
  return m;
}

semantic_map make_random_map(const random_map_options& o) {
  if (o.num_nodes == 0) throw std::invalid_argument("make_random_map: no nodes");
  rng r(o.seed);
  semantic_map m("random_" + std::to_string(o.num_nodes));
  std::vector<std::uint32_t> ids;
  for (const auto& key : o.landmarks) ids.push_back(m.add_landmark(key));
  std::vector<node> nodes(o.num_nodes);
  for (std::uint32_t v = 0; v < o.num_nodes; ++v) {
    nodes[v].id = "n" + std::to_string(v);
    for (auto id : ids) {
      if (r.unit() < o.landmark_probability) nodes[v].landmarks.push_back(id);
    }
  }
  std::vector<graph_edge> edges;
  auto add = [&](std::uint32_t a, std::uint32_t b) {
    if (o.directed && (r.next() & 1)) std::swap(a, b);
    edges.push_back({a, b, o.directed});
  };
  for (std::uint32_t v = 1; v < o.num_nodes; ++v) add(r.below(v), v);
  const auto extra = static_cast<std::uint32_t>(std::lround(o.extra_edges_per_node * o.num_nodes));
  for (std::uint32_t i = 0; i < extra && o.num_nodes > 1; ++i) {
    const std::uint32_t a = r.below(o.num_nodes), b = r.below(o.num_nodes);
    if (a != b) add(a, b);
  }
  m.set_graph(map_graph::make(std::move(nodes), 0, edges));
  return m;
}

}  // namespace lang2ltl::maps
