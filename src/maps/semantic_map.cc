// SPDX-License-Identifier: MIT
#include "lang2ltl/maps/semantic_map.hh"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace lang2ltl::maps {
namespace {

// Latin-1 letters U+00C0..U+00FF folded to ASCII; "" means "separator".
constexpr std::array<const char*, 64> latin1_fold = {
    "a", "a", "a", "a", "a", "a", "ae", "c", "e", "e", "e", "e", "i", "i", "i", "i",
    "d", "n", "o", "o", "o", "o", "o", "",  "o", "u", "u", "u", "u", "y", "th", "ss",
    "a", "a", "a", "a", "a", "a", "ae", "c", "e", "e", "e", "e", "i", "i", "i", "i",
    "d", "n", "o", "o", "o", "o", "o", "",  "o", "u", "u", "u", "u", "y", "th", "y"};

constexpr std::array<std::string_view, 9> reserved_names = {"t",     "f",   "i", "e", "true",
                                                            "false", "xor", "0", "1"};

bool is_reserved(std::string_view s) {
  return std::find(reserved_names.begin(), reserved_names.end(), s) != reserved_names.end();
}

}  // namespace

std::string base_proposition_name(std::string_view key) {
  std::string out;
  bool pending_sep = false;
  auto emit = [&](std::string_view piece) {
    if (pending_sep && !out.empty()) out += '_';
    pending_sep = false;
    out += piece;
  };
  const auto* p = reinterpret_cast<const unsigned char*>(key.data());
  const std::size_t n = key.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = p[i];
    if (c < 0x80) {
      if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) {
        const char ch = static_cast<char>(c);
        emit(std::string_view(&ch, 1));
      } else if (c >= 'A' && c <= 'Z') {
        const char ch = static_cast<char>(c - 'A' + 'a');
        emit(std::string_view(&ch, 1));
      } else if (c != '\'') {
        pending_sep = true;
      }
      ++i;
      continue;
    }
    // Multi-byte sequence: length from the lead byte (input is assumed valid UTF-8; a broken
    // sequence is treated as one byte).
    std::size_t len = (c >= 0xF0) ? 4 : (c >= 0xE0) ? 3 : (c >= 0xC0) ? 2 : 1;
    if (i + len > n) len = n - i;
    const std::string_view seq = key.substr(i, len);
    i += len;
    if (len == 2 && c == 0xC3) {
      const unsigned char c2 = p[i - 1];
      if (c2 >= 0x80 && c2 <= 0xBF) {
        const char* folded = latin1_fold[c2 - 0x80];
        if (*folded == '\0') {
          pending_sep = true;
        } else {
          emit(folded);
        }
        continue;
      }
    }
    if (len == 2 && c == 0xC2) {  // U+0080..U+00BF: controls, nbsp, punctuation, symbols
      pending_sep = true;
      continue;
    }
    if (len == 3 && c == 0xE2 && (p[i - 2] == 0x80 || p[i - 2] == 0x81)) {
      // General Punctuation U+2000..U+207F: quotes, dashes, spaces. Curly apostrophes drop.
      if (p[i - 2] == 0x80 && (p[i - 1] == 0x98 || p[i - 1] == 0x99)) continue;
      pending_sep = true;
      continue;
    }
    emit(seq);
  }
  return out;
}

std::optional<std::uint32_t> map_graph::find_node(std::string_view id) const {
  auto it = by_id_.find(std::string(id));
  if (it == by_id_.end()) return std::nullopt;
  return it->second;
}

map_graph map_graph::make(std::vector<node> nodes, std::uint32_t start,
                          std::span<const graph_edge> edges) {
  map_graph g;
  const auto n = static_cast<std::uint32_t>(nodes.size());
  if (n == 0 ? start != 0 : start >= n) throw std::invalid_argument("map_graph: bad start node");
  g.by_id_.reserve(n);
  for (std::uint32_t v = 0; v < n; ++v) {
    if (!g.by_id_.emplace(nodes[v].id, v).second) {
      throw std::invalid_argument("map_graph: duplicate node id \"" + nodes[v].id + "\"");
    }
  }
  std::vector<std::uint32_t> degree(n, 0);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    auto [a, b, dir] = edges[i];
    if (a >= n || b >= n) throw std::invalid_argument("map_graph: edge endpoint out of range");
    if (a == b) continue;
    ++degree[a];
    if (!dir) ++degree[b];
  }
  std::vector<std::size_t> offsets(n + 1, 0);
  for (std::uint32_t v = 0; v < n; ++v) offsets[v + 1] = offsets[v] + degree[v];
  std::vector<std::uint32_t> targets(offsets[n]);
  std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    auto [a, b, dir] = edges[i];
    if (a == b) continue;
    targets[fill[a]++] = b;
    if (!dir) targets[fill[b]++] = a;
  }
  // Sort and de-duplicate each row, compacting in place.
  std::size_t out = 0;
  g.offsets_.assign(n + 1, 0);
  for (std::uint32_t v = 0; v < n; ++v) {
    auto first = targets.begin() + static_cast<std::ptrdiff_t>(offsets[v]);
    auto last = targets.begin() + static_cast<std::ptrdiff_t>(offsets[v + 1]);
    std::sort(first, last);
    last = std::unique(first, last);
    for (auto it = first; it != last; ++it) targets[out++] = *it;
    g.offsets_[v + 1] = out;
  }
  targets.resize(out);
  targets.shrink_to_fit();
  g.targets_ = std::move(targets);
  g.nodes_ = std::move(nodes);
  g.start_ = start;
  return g;
}

std::uint32_t semantic_map::add_landmark(std::string key, attribute_list attributes) {
  if (by_key_.count(key)) {
    throw std::invalid_argument("semantic_map: duplicate landmark key \"" + key + "\"");
  }
  std::string base = base_proposition_name(key);
  std::string prop = base;
  if (prop.empty()) base = "landmark";
  if (prop.empty() || is_reserved(prop) || by_prop_.count(prop)) {
    for (std::uint32_t k = 2;; ++k) {
      prop = base + "_" + std::to_string(k);
      if (!by_prop_.count(prop)) break;
    }
  }
  const auto id = static_cast<std::uint32_t>(landmarks_.size());
  by_key_.emplace(key, id);
  by_prop_.emplace(prop, id);
  landmarks_.push_back(landmark{std::move(key), std::move(prop), std::move(attributes)});
  return id;
}

std::optional<std::uint32_t> semantic_map::find_landmark(std::string_view key) const {
  auto it = by_key_.find(std::string(key));
  if (it == by_key_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::uint32_t> semantic_map::find_proposition(std::string_view proposition) const {
  auto it = by_prop_.find(std::string(proposition));
  if (it == by_prop_.end()) return std::nullopt;
  return it->second;
}

}  // namespace lang2ltl::maps
