// SPDX-License-Identifier: MIT
// The grounded-command generator: spans and keys, unique descriptions, pronouns, seeding.
#include "lang2ltl/data/grounded.hh"

#include <gtest/gtest.h>

namespace lang2ltl::data {
namespace {

maps::semantic_map office() {
  maps::semantic_map m("office");
  m.add_landmark("table A", {{"location", "kitchen"}, {"material", "metal"}, {"color", "blue"}});
  m.add_landmark("table B", {{"location", "atrium"}, {"material", "metal"}, {"color", "white"}});
  m.add_landmark("classroom", {{"door", "glass, grey"}});
  m.add_landmark("couch", {{"color", "blue"}});
  m.add_landmark("Fortuna Cafe", {{"cuisine", "chinese"}, {"amenity", "restaurant"},
                                  {"addr:street", "South King Street"}});
  m.add_landmark("Dochi", {{"cuisine", "donut"}, {"amenity", "cafe"}});
  m.add_landmark("Happy Lamb", {{"cuisine", "chinese"}, {"amenity", "restaurant"},
                                {"addr:street", "Washington Street"}});
  return m;
}

std::vector<std::string> texts(const maps::semantic_map& m, std::string_view key) {
  std::vector<std::string> out;
  auto i = *m.find_landmark(key);
  for (const auto& r : referring_expressions(m.landmarks(), i)) out.push_back(r.text);
  return out;
}

bool has(const std::vector<std::string>& v, std::string_view s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(GroundedExpressions, AttributesAndUniqueness) {
  auto m = office();
  auto a = texts(m, "table A");
  EXPECT_TRUE(has(a, "the table in the kitchen"));
  EXPECT_TRUE(has(a, "the blue metal table"));
  EXPECT_FALSE(has(a, "the metal table"));  // table B is metal too
  EXPECT_FALSE(has(a, "the table"));
  auto c = texts(m, "classroom");
  EXPECT_TRUE(has(c, "the classroom with the grey glass door"));
  auto f = texts(m, "Fortuna Cafe");
  EXPECT_TRUE(has(f, "Fortuna Cafe"));
  EXPECT_TRUE(has(f, "Chinese restaurant on South King Street"));
  EXPECT_FALSE(has(f, "the Chinese restaurant"));  // Happy Lamb is one too
  auto d = texts(m, "Dochi");
  EXPECT_TRUE(has(d, "a cafe selling donut named Dochi"));
  auto s = texts(m, "couch");
  EXPECT_TRUE(has(s, "the sofa"));
}

TEST(GroundedGenerator, SpansKeysAndFormula) {
  auto m = office();
  grounded_generator gen(m.landmarks(), {.seed = 3, .pronoun_probability = 0});
  lifted_example l{"sequenced_visit", {"a", "b"}, "go to a, then visit b exactly twice", "& F a F b"};
  for (int k = 0; k < 50; ++k) {
    auto g = gen.ground(l, "test");
    ASSERT_TRUE(g);
    const auto& r = g->rec;
    ASSERT_EQ(r.spans.size(), 2u);
    EXPECT_EQ(r.groundings.size(), 2u);
    EXPECT_NE(r.groundings.at("a"), r.groundings.at("b"));
    EXPECT_EQ(r.text.substr(r.spans[0].begin, r.spans[0].end - r.spans[0].begin).empty(), false);
    EXPECT_LT(r.spans[0].end, r.spans[1].begin);
    EXPECT_EQ(r.text.substr(r.spans[0].end, 2), ", ");
    EXPECT_NE(r.text.find(" exactly twice"), std::string::npos);
    EXPECT_EQ(r.spans[0].prop, "a");
    EXPECT_EQ(r.lifted_text, l.utterance);
    EXPECT_EQ(r.ltl.substr(0, 4), "& F ");
    EXPECT_NE(r.ltl.find(r.groundings.at("a") == "couch" ? "couch" : "\""), std::string::npos);
  }
}

TEST(GroundedGenerator, PronounsReferBack) {
  auto m = office();
  grounded_generator gen(m.landmarks(), {.seed = 1, .pronoun_probability = 1.0});
  lifted_example l{"x", {"a"}, "go to a and then leave a", "F a"};
  auto g = gen.ground(l);
  ASSERT_TRUE(g);
  ASSERT_EQ(g->rec.spans.size(), 2u);
  EXPECT_FALSE(g->pronoun[0]);
  EXPECT_TRUE(g->pronoun[1]);
  EXPECT_EQ(g->rec.text.substr(g->rec.spans[1].begin), "it");
  // Never after "and"/"or", never when another place was mentioned in between.
  lifted_example l2{"x", {"a", "b"}, "visit a then b and then a", "F a"};
  auto g2 = gen.ground(l2);
  ASSERT_TRUE(g2);
  for (bool p : g2->pronoun) EXPECT_FALSE(p);
}

TEST(GroundedGenerator, SeededAndReproducible) {
  auto m = office();
  lifted_example l{"x", {"a", "b", "c"}, "visit a, b and c in any order", "& F a & F b F c"};
  grounded_generator g1(m.landmarks(), {.seed = 9}), g2(m.landmarks(), {.seed = 9}),
      g3(m.landmarks(), {.seed = 10});
  std::string s1, s2, s3;
  for (int k = 0; k < 20; ++k) {
    s1 += g1.ground(l)->rec.text;
    s2 += g2.ground(l)->rec.text;
    s3 += g3.ground(l)->rec.text;
  }
  EXPECT_EQ(s1, s2);
  EXPECT_NE(s1, s3);
  // Too few landmarks or no placeholder: nothing.
  lifted_example many{"x", {"a", "b", "c", "d", "h", "j", "k", "l"}, "a b c d h j k l", "t"};
  EXPECT_FALSE(g1.ground(many));
  EXPECT_FALSE(g1.ground({"x", {"a"}, "go home", "t"}));
  EXPECT_THROW(grounded_generator(std::span<const maps::landmark>{}), std::invalid_argument);
}

TEST(GroundedFormula, QuotesKeysThatAreNotWords) {
  std::map<std::string, std::string> g{{"a", "desk A"}, {"b", "couch"}};
  EXPECT_EQ(ground_formula("& F a G ! b", g), "& F \"desk A\" G ! couch");
}

}  // namespace
}  // namespace lang2ltl::data
