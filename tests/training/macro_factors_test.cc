// SPDX-License-Identifier: MIT
// The factors of the factored output layer: every program token has some, the 15 macros are
// told apart by them, and every macro shares factors with another one (else a held-out macro
// would score from untrained factors alone).
#include "training/macro_factors.hh"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string_view>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/model/weights.hh"
#include "lang2ltl/nlp/lifted_translator.hh"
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

// A member of the shipped default ensemble (any lifted-translator file will do: the shift is
// plain arithmetic on the output bias).
model::weights one_network() {
  auto w = model::load_weights(std::string(L2L_SOURCE_DIR) + "/models/lifted_default.l2lw");
  return std::move(model::ensemble_members(std::move(w)).front());
}

float bias_of(const model::weights& w, std::string_view token, const std::string& prefix = "") {
  return w.tensors.at(prefix + "out.bias").data.at(static_cast<std::size_t>(nlp::program_token_id(token)));
}

TEST(OpenBias, ShiftsOnlyTheNamedTokensOfEveryMember) {
  const auto plain = one_network();
  auto w = plain;
  add_open_bias(w, 2.5f, {"visit", "wait"});
  EXPECT_FLOAT_EQ(bias_of(w, "visit"), bias_of(plain, "visit") + 2.5f);
  EXPECT_FLOAT_EQ(bias_of(w, "wait"), bias_of(plain, "wait") + 2.5f);
  EXPECT_FLOAT_EQ(bias_of(w, "patrolling"), bias_of(plain, "patrolling"));
  EXPECT_EQ(w.meta.at("open_bias"), "2.5 visit wait");

  auto e = model::make_ensemble(std::vector<model::weights>{plain, plain});
  add_open_bias(e, -1.0f, {"patrolling"});
  for (const char* m : {"m0.", "m1."})
    EXPECT_FLOAT_EQ(bias_of(e, "patrolling", m), bias_of(plain, "patrolling") - 1.0f) << m;
  EXPECT_EQ(e.meta.at("m1.open_bias"), "-1 patrolling");
}

TEST(OpenBias, RefusesAnUnknownTokenAndASecondShift) {
  const auto plain = one_network();
  auto w = plain;
  EXPECT_THROW(add_open_bias(w, 1.0f, {"visit", "teleport"}), error);
  EXPECT_FLOAT_EQ(bias_of(w, "visit"), bias_of(plain, "visit")) << "an error changes nothing";
  EXPECT_EQ(w.meta.count("open_bias"), 0u);
  add_open_bias(w, 1.0f, {"visit"});
  EXPECT_THROW(add_open_bias(w, 1.0f, {"visit"}), error);
  EXPECT_FLOAT_EQ(bias_of(w, "visit"), bias_of(plain, "visit") + 1.0f);
}

TEST(OpenBias, ReachesTheDecoder) {
  // Pushed far enough, the shifted macro is what the translator writes, and still well formed.
  auto w = one_network();
  add_open_bias(w, 60.0f, {"patrolling"});
  const nlp::lifted_translator tr(std::move(w));
  const auto out = tr.translate("go to a");
  ASSERT_FALSE(out.program.empty());
  EXPECT_EQ(out.program.front(), "patrolling");
  EXPECT_EQ(out.ltl, "G F a") << "patrolling of a alone";
}

}  // namespace
}  // namespace lang2ltl::training
