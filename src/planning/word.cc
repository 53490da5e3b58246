// SPDX-License-Identifier: MIT
#include "lang2ltl/planning/word.hh"

#include <algorithm>
#include <stdexcept>

namespace lang2ltl::planning {
namespace {

bool same(const ltl::valuation& a, const ltl::valuation& b) { return a == b; }  // both sorted

std::vector<ltl::valuation> collapse(std::span<const ltl::valuation> w) {
  std::vector<ltl::valuation> out;
  for (const auto& x : w) {
    if (out.empty() || !same(out.back(), x)) out.push_back(x);
  }
  return out;
}

ltl::valuation sorted(ltl::valuation v) {
  std::sort(v.begin(), v.end(),
            [](ltl::formula a, ltl::formula b) { return a.ap_name() < b.ap_name(); });
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace

ltl::valuation node_label(const maps::semantic_map& m, std::uint32_t node) {
  ltl::valuation out;
  for (auto l : m.graph().at(node).landmarks) {
    out.push_back(ltl::formula::ap(m.landmarks()[l].proposition));
  }
  return sorted(std::move(out));
}

ltl::lasso destutter(const ltl::lasso& word) {
  if (word.cycle.empty()) throw std::invalid_argument("destutter: empty cycle");
  std::vector<ltl::valuation> prefix, cycle;
  for (const auto& v : word.prefix) prefix.push_back(sorted(v));
  for (const auto& v : word.cycle) cycle.push_back(sorted(v));
  const std::size_t k = cycle.size();
  std::size_t r = 0;  // a rotation where the cycle's last and first letters differ
  while (r < k && same(cycle[(r + k - 1) % k], cycle[r])) ++r;
  ltl::lasso out;
  if (r == k) {  // constant cycle: the block repeats for ever
    out.prefix = collapse(prefix);
    out.cycle = {cycle[0]};
    if (!out.prefix.empty() && same(out.prefix.back(), out.cycle.front())) out.prefix.pop_back();
    return out;
  }
  for (std::size_t i = 0; i < r; ++i) prefix.push_back(cycle[i]);
  std::vector<ltl::valuation> rotated(cycle.begin() + static_cast<std::ptrdiff_t>(r), cycle.end());
  rotated.insert(rotated.end(), cycle.begin(), cycle.begin() + static_cast<std::ptrdiff_t>(r));
  out.prefix = collapse(prefix);
  out.cycle = collapse(rotated);
  if (!out.prefix.empty() && same(out.prefix.back(), out.cycle.front())) out.prefix.pop_back();
  return out;
}

ltl::lasso walk_word(const maps::semantic_map& m, std::span<const std::uint32_t> prefix,
                     std::span<const std::uint32_t> cycle, step_semantics steps) {
  if (cycle.empty()) throw std::invalid_argument("walk_word: empty cycle");
  ltl::lasso w;
  for (auto v : prefix) w.prefix.push_back(node_label(m, v));
  for (auto v : cycle) w.cycle.push_back(node_label(m, v));
  return steps == step_semantics::raw ? w : destutter(w);
}

}  // namespace lang2ltl::planning
