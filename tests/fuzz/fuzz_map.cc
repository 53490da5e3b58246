// SPDX-License-Identifier: MIT
// libFuzzer target for the semantic-map reader: any bytes must give a map or diagnostics,
// never a crash, hang or sanitizer report; a map that loads has injective propositions and
// consistent lookups, and its graph's adjacency stays in range.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string_view>

#include "lang2ltl/maps/parse.hh"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lang2ltl::maps;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (bool strict : {true, false}) {
    auto m = parse_semantic_map(text, {.unplaced_landmark_is_error = strict});
    if (!m.ok()) {
      if (m.message().empty()) std::abort();
      continue;
    }
    std::set<std::string> props;
    for (std::uint32_t i = 0; i < m.value.num_landmarks(); ++i) {
      const auto& lm = m.value.landmarks()[i];
      if (lm.proposition.empty() || !props.insert(lm.proposition).second) std::abort();
      if (m.value.find_proposition(lm.proposition) != i) std::abort();
      if (m.value.find_landmark(lm.key) != i) std::abort();
    }
    if (m.value.has_graph()) {
      const auto& g = m.value.graph();
      if (g.start() >= g.num_nodes()) std::abort();
      for (std::uint32_t v = 0; v < g.num_nodes(); ++v) {
        for (auto w : g.successors(v)) {
          if (w >= g.num_nodes() || w == v) std::abort();
        }
        for (auto l : g.at(v).landmarks) {
          if (l >= m.value.num_landmarks()) std::abort();
        }
        if (g.find_node(g.at(v).id) != v) std::abort();
      }
    }
  }
  return 0;
}
