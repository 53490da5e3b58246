// SPDX-License-Identifier: MIT
// The factors of the factored output layer: every program token has some, the 15 macros are
// told apart by them, and every macro shares factors with another one (else a held-out macro
// would score from untrained factors alone).
#include "training/macro_factors.hh"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string_view>

#include "lang2ltl/nlp/program.hh"

namespace lang2ltl::training {
namespace {

TEST(MacroFactors, TellTheMacrosApartAndShareFactors) {
  const auto pf = macro_factors();
  const auto tokens = nlp::program_tokens();
  ASSERT_EQ(pf.of_token.size(), tokens.size());
  std::set<std::vector<int>> seen;
  std::vector<int> uses(pf.names.size(), 0);
  for (std::size_t t = 0; t < tokens.size(); ++t) {
    auto ids = pf.of_token[t];
    ASSERT_FALSE(ids.empty()) << tokens[t];
    std::sort(ids.begin(), ids.end());
    EXPECT_TRUE(seen.insert(ids).second) << tokens[t] << " has the factors of another token";
    for (int f : ids) ++uses[static_cast<std::size_t>(f)];
  }
  for (auto name : nlp::pattern_names()) {
    const auto t = static_cast<std::size_t>(nlp::program_token_id(name));
    const auto& ids = pf.of_token[t];
    EXPECT_GE(ids.size(), 2u) << name;
    EXPECT_TRUE(std::any_of(ids.begin(), ids.end(),
                            [&](int f) { return uses[static_cast<std::size_t>(f)] > 1; }))
        << name << " shares no factor";
  }
  // "visit" is the conjunction of eventualities.
  const auto& visit = pf.of_token[static_cast<std::size_t>(nlp::program_token_id("visit"))];
  std::set<std::string> names;
  for (int f : visit) names.insert(pf.names[static_cast<std::size_t>(f)]);
  EXPECT_EQ(names, (std::set<std::string>{"macro:root:&", "macro:has:&", "macro:has:F", "macro:&>F", "macro:F>ap"}));
}

TEST(MacroFactors, OperatorFactorsAreTheRawOperatorTokens) {
  const auto pf = macro_factors(/*operators_as_tokens=*/true);
  const auto id = [](std::string_view t) { return static_cast<std::size_t>(nlp::program_token_id(t)); };
  const auto& raw_g = pf.of_token[id("G")];
  ASSERT_EQ(raw_g.size(), 1u);
  const auto& patrolling = pf.of_token[id("patrolling")];
  EXPECT_NE(std::find(patrolling.begin(), patrolling.end(), raw_g[0]), patrolling.end());
  const auto& visit = pf.of_token[id("visit")];
  EXPECT_EQ(std::find(visit.begin(), visit.end(), raw_g[0]), visit.end());
}

}  // namespace
}  // namespace lang2ltl::training
