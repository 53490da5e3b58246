// SPDX-License-Identifier: MIT
// plan(): the shared maps, the diagnosis, and randomized checks against the evaluator and a
// bounded brute force over walks.
#include "lang2ltl/planning/plan.hh"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "lang2ltl/ltl/evaluate.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/print.hh"
#include "lang2ltl/ltl/random.hh"
#include "lang2ltl/maps/generate.hh"
#include "lang2ltl/maps/parse.hh"
#include "lang2ltl/planning/word.hh"

namespace lang2ltl::planning {
namespace {

using ltl::formula;

double test_scale() {
  const char* s = std::getenv("L2L_TEST_SCALE");
  return s && *s ? std::max(0.01, std::atof(s)) : 1.0;
}

maps::semantic_map load(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  auto m = maps::parse_semantic_map(ss.str());
  if (!m.ok()) throw std::runtime_error(p.string() + ": " + m.message());
  return std::move(m.value);
}

maps::semantic_map house() {
  return load(std::filesystem::path(L2L_SHARED_DIR) / "data" / "maps" / "indoor_house.json");
}
maps::semantic_map office() {
  return load(std::filesystem::path(L2L_SHARED_DIR) / "data" / "maps" / "indoor_office.json");
}
maps::semantic_map fixture(const char* name) {
  return load(std::filesystem::path(L2L_TEST_DATA) / "maps" / name);
}

formula F(const char* text) {
  auto p = ltl::parse_formula(text);
  if (!p.ok()) throw std::runtime_error(std::string(text) + ": " + p.message());
  return p.value;
}

bool adjacent_or_same(const maps::map_graph& g, std::uint32_t a, std::uint32_t b) {
  if (a == b) return true;
  for (auto w : g.successors(a)) {
    if (w == b) return true;
  }
  return false;
}

// The walk is a walk of the graph from the start, and its word satisfies f.
void expect_valid_plan(const maps::semantic_map& m, formula f, const plan_result& r,
                       step_semantics steps) {
  ASSERT_TRUE(r.ok());
  const auto& g = m.graph();
  std::vector<std::uint32_t> walk = r.prefix_nodes;
  walk.insert(walk.end(), r.cycle_nodes.begin(), r.cycle_nodes.end());
  ASSERT_FALSE(r.cycle_nodes.empty());
  EXPECT_EQ(walk[0], g.start());
  for (std::size_t i = 0; i + 1 < walk.size(); ++i) {
    EXPECT_TRUE(adjacent_or_same(g, walk[i], walk[i + 1])) << g.at(walk[i]).id << " " << g.at(walk[i + 1]).id;
  }
  EXPECT_TRUE(adjacent_or_same(g, r.cycle_nodes.back(), r.cycle_nodes.front()));
  ASSERT_EQ(r.prefix.size(), r.prefix_nodes.size());
  for (std::size_t i = 0; i < r.prefix.size(); ++i) EXPECT_EQ(r.prefix[i], g.at(r.prefix_nodes[i]).id);
  const auto word = walk_word(m, r.prefix_nodes, r.cycle_nodes, steps);
  EXPECT_TRUE(ltl::holds(f, word)) << ltl::to_infix(f) << " on " << ltl::to_string(word);
}

TEST(Plan, HouseVisitsInAnyOrder) {
  auto m = house();
  auto f = F("F desk_a & F bookshelf & F couch");
  auto r = plan(m, f);
  expect_valid_plan(m, f, r, step_semantics::entering);
  EXPECT_TRUE(r.optimal);
  // entrance doorway kitchen_counter couch ... : couch is 3 moves away, desk_a and bookshelf
  // hang off hall_1; the shortest tour is entrance hall_1 desk_a hall_1 bookshelf hall_1
  // doorway kitchen_counter couch (9 positions).
  EXPECT_EQ(r.steps(), 9u);
  EXPECT_EQ(r.cycle, (std::vector<std::string>{"couch"}));
  ASSERT_GE(r.visits.size(), 4u);
  EXPECT_EQ(r.visits.back().landmark, "couch");
  EXPECT_EQ(r.visits.back().proposition, "couch");
  EXPECT_TRUE(r.warnings.empty());
}

TEST(Plan, HouseAvoidanceThroughTheOnlyDoorIsAMapConflict) {
  auto m = house();
  auto f = F("F kitchen_counter & G !doorway & F table");
  auto r = plan(m, f);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.why, plan_result::cause::map_conflict);
  EXPECT_TRUE(r.conflict_minimal);
  ASSERT_EQ(r.conflict.size(), 2u);
  EXPECT_EQ(formula::And(r.conflict), F("F kitchen_counter & G !doorway"));
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_EQ(r.obstacles[0], "every path from entrance to kitchen_counter passes doorway");
  EXPECT_NE(r.reason.find("passes doorway"), std::string::npos) << r.reason;
}

TEST(Plan, UnknownPropositionThatMatters) {
  auto m = house();
  auto r = plan(m, F("F sofa & F desk_a"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.why, plan_result::cause::missing_proposition);
  EXPECT_EQ(r.missing_propositions, (std::vector<std::string>{"sofa"}));
  ASSERT_EQ(r.conflict.size(), 1u);
  EXPECT_EQ(r.conflict[0], F("F sofa"));
  EXPECT_NE(r.reason.find("sofa (not a landmark of this map)"), std::string::npos) << r.reason;
}

TEST(Plan, UnknownPropositionThatDoesNotMatter) {
  auto m = house();
  auto f = F("F desk_b & G !sofa");
  auto r = plan(m, f);
  expect_valid_plan(m, f, r, step_semantics::entering);
  EXPECT_EQ(r.missing_propositions, (std::vector<std::string>{"sofa"}));
  ASSERT_EQ(r.warnings.size(), 1u);
}

TEST(Plan, UnsatisfiableFormula) {
  auto m = house();
  auto r = plan(m, F("F desk_a & G !desk_a & F couch"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.why, plan_result::cause::unsatisfiable_formula);
  EXPECT_EQ(formula::And(r.conflict), F("F desk_a & G !desk_a"));
}

TEST(Plan, OneWayRingObstacle) {
  auto m = fixture("one_way_loop.json");
  auto f = F("F room_c & G !room_b");
  auto r = plan(m, f);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.why, plan_result::cause::map_conflict);
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_EQ(r.obstacles[0], "every path from s to room_c passes room_b");
  // The ring is one-way: a patrol of a, b and c goes round it.
  auto g = F("G F room_a & G F room_c");
  auto p = plan(m, g);
  expect_valid_plan(m, g, p, step_semantics::entering);
  EXPECT_EQ(p.cycle.size(), 3u);
  auto dock = F("F dock & F room_a");  // the spur to the dock is two-way
  expect_valid_plan(m, dock, plan(m, dock), step_semantics::entering);
}

TEST(Plan, StartsInTheForbiddenPlace) {
  auto m = fixture("one_way_loop.json");
  // Make a map whose start is a landmark: plan "G !room_a" from a.
  maps::semantic_map m2 = m;
  std::vector<maps::node> nodes(m.graph().nodes().begin(), m.graph().nodes().end());
  std::vector<maps::graph_edge> edges;
  for (std::uint32_t v = 0; v < m.graph().num_nodes(); ++v) {
    for (auto w : m.graph().successors(v)) edges.push_back({v, w, true});
  }
  m2.set_graph(maps::map_graph::make(nodes, *m.graph().find_node("a"), edges));
  auto r = plan(m2, F("G !room_a"));
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_EQ(r.obstacles[0], "the robot starts at a, which is room_a");
}

TEST(Plan, NextIsTheNextPlaceUnderEnteringSemantics) {
  auto m = fixture("gated_kitchen.json");
  // Raw steps: dwell one step on the doorway, then enter the kitchen.
  auto f = F("F (doorway & X doorway & X X kitchen_counter)");
  auto raw = plan(m, f, {.steps = step_semantics::raw});
  expect_valid_plan(m, f, raw, step_semantics::raw);
  EXPECT_EQ(raw.prefix, (std::vector<std::string>{"lobby", "doorway", "doorway"}));
  // Entering: the next place after the doorway is never the doorway again.
  auto ent = plan(m, f);
  ASSERT_FALSE(ent.ok());
  EXPECT_EQ(ent.why, plan_result::cause::map_conflict);
  auto g = F("F (doorway & X kitchen_counter)");
  expect_valid_plan(m, g, plan(m, g), step_semantics::entering);
}

TEST(Plan, OfficeSequenceAndPatrol) {
  auto m = office();
  for (const char* text : {"F (table_a & F (classroom & F elevator))",
                           "G F office & G F staircase & G !front_desk",
                           "!classroom U table_b & F classroom",
                           "G (elevator -> X hallway_b) & F elevator & F office"}) {
    auto f = F(text);
    for (auto steps : {step_semantics::entering, step_semantics::raw}) {
      auto r = plan(m, f, {.steps = steps});
      expect_valid_plan(m, f, r, steps);
    }
  }
}

TEST(Plan, MapWithoutGraphIsBadInput) {
  maps::semantic_map db("db");
  db.add_landmark("x");
  EXPECT_THROW(plan(db, F("F x")), lang2ltl::error);
}

// ---- bounded brute force over walks -------------------------------------------------------

class brute_force {
 public:
  brute_force(const maps::semantic_map& m, formula f, step_semantics steps)
      : m_(m), f_(f), steps_(steps) {}

  /// The fewest positions of a lasso walk satisfying f, searching lengths 1..max_len; 0 if
  /// there is none that short.
  std::size_t shortest(std::size_t max_len) {
    for (std::size_t len = 1; len <= max_len; ++len) {
      walk_.assign(1, m_.graph().start());
      if (extend(len)) return len;
    }
    return 0;
  }

 private:
  bool extend(std::size_t len) {
    const auto& g = m_.graph();
    if (walk_.size() == len) {
      for (std::size_t i = 0; i < len; ++i) {
        if (!adjacent_or_same(g, walk_.back(), walk_[i])) continue;
        std::span<const std::uint32_t> w(walk_);
        if (check(w.first(i), w.subspan(i))) return true;
      }
      return false;
    }
    const auto v = walk_.back();
    std::vector<std::uint32_t> next{v};
    for (auto w : g.successors(v)) next.push_back(w);
    for (auto w : next) {
      walk_.push_back(w);
      const bool ok = extend(len);
      walk_.pop_back();
      if (ok) return true;
    }
    return false;
  }

  bool check(std::span<const std::uint32_t> prefix, std::span<const std::uint32_t> cycle) {
    auto word = walk_word(m_, prefix, cycle, steps_);
    std::string key = ltl::to_string(word);
    auto it = memo_.find(key);
    if (it != memo_.end()) return it->second;
    const bool ok = ltl::holds(f_, word);
    memo_.emplace(std::move(key), ok);
    return ok;
  }

  const maps::semantic_map& m_;
  formula f_;
  step_semantics steps_;
  std::vector<std::uint32_t> walk_;
  std::unordered_map<std::string, bool> memo_;
};

TEST(PlanRandom, PlansHoldAndUnsatIsConfirmedByBruteForce) {
  const int n = std::max(20, static_cast<int>(200 * test_scale()));
  const std::size_t max_len = 6;
  ltl::random_formula_generator gen({.seed = 7, .min_size = 3, .max_size = 12,
                                     .propositions = {"a", "b", "c"}});
  int plans = 0, unsats = 0, shorter = 0, optimal_checked = 0;
  for (int i = 0; i < n; ++i) {
    auto m = maps::make_random_map({.num_nodes = 2 + static_cast<std::uint32_t>(i % 7),
                                    .extra_edges_per_node = 0.4,
                                    .directed = i % 4 == 3,
                                    .landmark_probability = 0.35,
                                    .seed = static_cast<std::uint64_t>(i + 1)});
    const formula f = gen.next();
    for (auto steps : {step_semantics::entering, step_semantics::raw}) {
      SCOPED_TRACE(ltl::to_infix(f) + (steps == step_semantics::raw ? " raw" : " entering") +
                   " map seed " + std::to_string(i + 1));
      const auto r = plan(m, f, {.steps = steps});
      brute_force bf(m, f, steps);
      if (r.ok()) {
        ++plans;
        expect_valid_plan(m, f, r, steps);
        if (r.optimal && r.steps() > 1) {
          ++optimal_checked;
          const std::size_t found = bf.shortest(std::min(r.steps() - 1, max_len));
          if (found) ++shorter;
        }
      } else {
        ++unsats;
        EXPECT_EQ(bf.shortest(max_len), 0u) << "the brute force found a walk";
        EXPECT_FALSE(r.reason.empty());
        EXPECT_FALSE(r.conflict.empty());
      }
    }
  }
  EXPECT_GT(plans, n / 4);
  EXPECT_GT(unsats, n / 20);
  // The planner minimises product lassos; a walk lasso can only be shorter when the
  // automaton needs several rounds of the walk's cycle to return to its state.
  EXPECT_LE(shorter * 20, optimal_checked) << shorter << " of " << optimal_checked;
  RecordProperty("plans", plans);
  RecordProperty("unsats", unsats);
  RecordProperty("shorter_walks", shorter);
}

TEST(PlanGrid, FiveVisitsOnGridsUpTo1e5Nodes) {
  auto f = F("F a & F b & F c & F d & F h");
  std::vector<std::uint32_t> sides{10, 32, 100};
  if (test_scale() >= 0.5) sides.push_back(316);
  for (auto side : sides) {
    auto m = maps::make_grid_map({.width = side, .height = side, .seed = side});
    auto r = plan(m, f);
    expect_valid_plan(m, f, r, step_semantics::entering);
    EXPECT_TRUE(r.optimal) << side;
    EXPECT_EQ(r.cycle.size(), 1u);
    auto p = F("G F a & G F b & G !c");
    auto rp = plan(m, p);
    expect_valid_plan(m, p, rp, step_semantics::entering);
  }
}

}  // namespace
}  // namespace lang2ltl::planning
