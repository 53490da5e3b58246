// SPDX-License-Identifier: MIT
// The product search on hand-built automata (independent of the translator).
#include "lang2ltl/planning/product.hh"

#include <gtest/gtest.h>

#include "lang2ltl/maps/semantic_map.hh"
#include "lang2ltl/planning/word.hh"

namespace lang2ltl::planning {
namespace {

using automata::cube;
using automata::tgba;
using ltl::formula;

// A line of nodes "n0".."n{k-1}" with the given landmark (or "") per node.
maps::semantic_map line_map(const std::vector<std::string>& labels, std::uint32_t start = 0,
                            bool ring = false) {
  maps::semantic_map m("line");
  std::vector<maps::node> nodes;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    maps::node n;
    n.id = "n" + std::to_string(i);
    if (!labels[i].empty()) {
      auto l = m.find_landmark(labels[i]);
      n.landmarks.push_back(l ? *l : m.add_landmark(labels[i]));
    }
    nodes.push_back(std::move(n));
  }
  std::vector<maps::graph_edge> edges;
  for (std::uint32_t i = 0; i + 1 < labels.size(); ++i) edges.push_back({i, i + 1, ring});
  if (ring) edges.push_back({static_cast<std::uint32_t>(labels.size() - 1), 0, true});
  m.set_graph(maps::map_graph::make(std::move(nodes), start, edges));
  return m;
}

// F a: q0 --!a--> q0, q0 --a--> q1, q1 --true, {0}--> q1.
tgba eventually(const char* p) {
  tgba a({formula::ap(p)}, 1);
  a.add_state();
  a.add_state();
  a.add_edge(0, 0, cube{0, 1});
  a.add_edge(0, 1, cube{1, 0});
  a.add_edge(1, 1, cube{}, 1);
  return a;
}

// GF a & GF b: one state, marks 0 on a, 1 on b.
tgba patrol_ab() {
  tgba a({formula::ap("a"), formula::ap("b")}, 2);
  a.add_state();
  a.add_edge(0, 0, cube{3, 0}, 3);
  a.add_edge(0, 0, cube{1, 2}, 1);
  a.add_edge(0, 0, cube{2, 1}, 2);
  a.add_edge(0, 0, cube{0, 3}, 0);
  return a;
}

// G !a: one state, no acceptance set.
tgba never(const char* p) {
  tgba a({formula::ap(p)}, 0);
  a.add_state();
  a.add_edge(0, 0, cube{0, 1});
  return a;
}

// a & X b (raw reading): q0 --a--> q1 --b--> q2 --true, {0}--> q2.
tgba a_then_b() {
  tgba a({formula::ap("a"), formula::ap("b")}, 1);
  for (int i = 0; i < 3; ++i) a.add_state();
  a.add_edge(0, 1, cube{1, 0});
  a.add_edge(1, 2, cube{2, 0});
  a.add_edge(2, 2, cube{}, 1);
  return a;
}

std::vector<std::string> ids(const maps::semantic_map& m, const std::vector<std::uint32_t>& vs) {
  std::vector<std::string> out;
  for (auto v : vs) out.push_back(m.graph().at(v).id);
  return out;
}

TEST(Product, EventuallyWalksToTheLandmarkAndStays) {
  auto m = line_map({"", "", "a"});
  for (auto steps : {step_semantics::entering, step_semantics::raw}) {
    auto r = find_shortest_lasso(m, eventually("a"), {.steps = steps});
    ASSERT_TRUE(r.walk);
    EXPECT_TRUE(r.optimal);
    EXPECT_EQ(ids(m, r.walk->prefix), (std::vector<std::string>{"n0", "n1"}));
    EXPECT_EQ(ids(m, r.walk->cycle), (std::vector<std::string>{"n2"}));
  }
}

TEST(Product, UnreachableLandmarkIsEmpty) {
  auto m = line_map({"", "", "b"});
  m.add_landmark("a");
  auto r = find_shortest_lasso(m, eventually("a"));
  EXPECT_FALSE(r.walk);
  EXPECT_TRUE(r.optimal);
}

TEST(Product, PatrolNeedsARealCycle) {
  auto m = line_map({"a", "", "b"}, 1);
  for (auto steps : {step_semantics::entering, step_semantics::raw}) {
    auto r = find_shortest_lasso(m, patrol_ab(), {.steps = steps});
    ASSERT_TRUE(r.walk);
    EXPECT_TRUE(r.optimal);
    EXPECT_EQ(r.walk->steps(), 4u);
    EXPECT_TRUE(r.walk->prefix.empty());
    EXPECT_EQ(r.walk->cycle.size(), 4u);
  }
}

TEST(Product, GreedyCycleFallbackIsStillAccepting) {
  auto m = line_map({"a", "", "", "b", ""}, 2);
  for (auto steps : {step_semantics::entering, step_semantics::raw}) {
    auto r = find_shortest_lasso(m, patrol_ab(), {.steps = steps, .max_cycle_table = 0});
    ASSERT_TRUE(r.walk);
    EXPECT_FALSE(r.optimal);
    bool saw_a = false, saw_b = false;
    for (auto v : r.walk->cycle) {
      saw_a |= v == 0;
      saw_b |= v == 3;
    }
    EXPECT_TRUE(saw_a && saw_b);
    const auto& c = r.walk->cycle;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const auto x = c[i], y = c[(i + 1) % c.size()];
      EXPECT_LE(x > y ? x - y : y - x, 1u);  // a walk on the line
    }
  }
}

TEST(Product, PatrolOnAOneWayRing) {
  // n0 -> n1(a) -> n2 -> n3(b) -> n0, one way: the cycle is the ring.
  auto m = line_map({"", "a", "", "b"}, 0, true);
  auto r = find_shortest_lasso(m, patrol_ab(), {.steps = step_semantics::raw});
  ASSERT_TRUE(r.walk);
  EXPECT_EQ(r.walk->steps(), 4u);
  EXPECT_EQ(r.walk->cycle.size(), 4u);
}

TEST(Product, SafetyWithoutAcceptanceSetsStaysPut) {
  auto m = line_map({"", "a"});
  for (auto steps : {step_semantics::entering, step_semantics::raw}) {
    auto r = find_shortest_lasso(m, never("a"), {.steps = steps});
    ASSERT_TRUE(r.walk);
    EXPECT_TRUE(r.walk->prefix.empty());
    EXPECT_EQ(ids(m, r.walk->cycle), (std::vector<std::string>{"n0"}));
  }
  auto at_a = line_map({"", "a"}, 1);
  EXPECT_FALSE(find_shortest_lasso(at_a, never("a")).walk);
}

TEST(Product, RawAndEnteringDifferOnNext) {
  // n0(a) - n1 - n2(b): raw "a & X b" fails (n1 comes next); entering too ({} comes next).
  // n0(a) - n1(a) - n2(b)... with the same landmark on n0 and n1, entering merges them.
  auto m = line_map({"a", "", "b"});
  EXPECT_FALSE(find_shortest_lasso(m, a_then_b(), {.steps = step_semantics::raw}).walk);
  EXPECT_FALSE(find_shortest_lasso(m, a_then_b(), {.steps = step_semantics::entering}).walk);
  auto m2 = line_map({"a", "a", "b"});
  EXPECT_FALSE(find_shortest_lasso(m2, a_then_b(), {.steps = step_semantics::raw}).walk);
  auto r = find_shortest_lasso(m2, a_then_b(), {.steps = step_semantics::entering});
  ASSERT_TRUE(r.walk);
  EXPECT_EQ(ids(m2, r.walk->prefix), (std::vector<std::string>{"n0", "n1"}));
  EXPECT_EQ(ids(m2, r.walk->cycle), (std::vector<std::string>{"n2"}));
  // Raw: staying is a step, so a & X a & X X b is possible at n0/n1 but a & X b needs b next.
  auto m3 = line_map({"a", "b"});
  auto raw = find_shortest_lasso(m3, a_then_b(), {.steps = step_semantics::raw});
  ASSERT_TRUE(raw.walk);
  EXPECT_EQ(raw.walk->steps(), 2u);
}

TEST(Product, WordOfAWalk) {
  auto m = line_map({"a", "a", "", "b"});
  const std::vector<std::uint32_t> prefix{0, 1, 1, 2}, cycle{3, 2, 2};
  auto raw = walk_word(m, prefix, cycle, step_semantics::raw);
  EXPECT_EQ(raw.prefix.size(), 4u);
  EXPECT_EQ(raw.cycle.size(), 3u);
  auto ent = walk_word(m, prefix, cycle, step_semantics::entering);
  // a a a {} (b {} {})^ω  ->  a {} (b {})^ω
  ASSERT_EQ(ent.prefix.size(), 2u);
  ASSERT_EQ(ent.cycle.size(), 2u);
  EXPECT_EQ(ent.cycle[0].size(), 1u);
  EXPECT_TRUE(ent.cycle[1].empty());
  auto stay = walk_word(m, prefix, std::vector<std::uint32_t>{2, 2}, step_semantics::entering);
  ASSERT_EQ(stay.cycle.size(), 1u);
  EXPECT_TRUE(stay.cycle[0].empty());
  EXPECT_EQ(stay.prefix.size(), 1u);  // a, then {} for ever
}

TEST(Product, LimitOnProductStates) {
  auto m = line_map({"", "", "", "", "", "", "", "a"});
  EXPECT_THROW(find_shortest_lasso(m, eventually("a"), {.max_product_states = 3}), lang2ltl::error);
}

}  // namespace
}  // namespace lang2ltl::planning
