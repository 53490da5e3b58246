// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/readings.hh"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "lang2ltl/automata/equivalence.hh"
#include "lang2ltl/core/error.hh"
#include "lang2ltl/ltl/parse.hh"

namespace lang2ltl::nlp {

namespace {

// Whether two readings have one language; false when one does not parse or the check
// exceeds its limits.
bool same_language(const scored_formula& x, const scored_formula& y,
                   std::optional<automata::language_checker>& checker) {
  if (x.ltl == y.ltl) return true;
  auto f = ltl::parse_lbt(x.ltl), g = ltl::parse_lbt(y.ltl);
  if (!f.ok() || !g.ok()) return false;
  if (!checker) checker.emplace();
  try {
    return checker->are_equivalent(f.value, g.value);
  } catch (const error& e) {
    if (e.which() != error::kind::limit) throw;
    return false;  // too large to compare: kept apart
  }
}

}  // namespace

std::size_t likeliest_language(std::span<const scored_formula> readings) {
  if (readings.size() < 2) return 0;
  const auto probability = [](const scored_formula& r) {
    return std::exp(static_cast<double>(r.log_prob));
  };
  double others = 0;
  for (std::size_t i = 1; i < readings.size(); ++i) others += probability(readings[i]);
  if (others <= probability(readings[0])) return 0;
  std::optional<automata::language_checker> checker;  // built only for two different texts
  std::vector<std::size_t> first;  // per language, its first reading
  std::vector<double> mass;        // per language, its readings' summed probability
  for (std::size_t i = 0; i < readings.size(); ++i) {
    std::size_t k = 0;
    while (k < first.size() && !same_language(readings[first[k]], readings[i], checker)) ++k;
    if (k == first.size()) {
      first.push_back(i);
      mass.push_back(0);
    }
    mass[k] += probability(readings[i]);
  }
  // max_element finds the first of equal masses: a tie keeps the earlier language
  return first[static_cast<std::size_t>(std::max_element(mass.begin(), mass.end()) - mass.begin())];
}

}  // namespace lang2ltl::nlp
