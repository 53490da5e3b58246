// SPDX-License-Identifier: MIT
#include "lang2ltl/maps/semantic_map.hh"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "lang2ltl/maps/generate.hh"
#include "lang2ltl/maps/parse.hh"

namespace lang2ltl::maps {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(PropositionName, LowerCasesJoinsAndDropsPunctuation) {
  EXPECT_EQ(base_proposition_name("desk A"), "desk_a");
  EXPECT_EQ(base_proposition_name("kitchen counter"), "kitchen_counter");
  EXPECT_EQ(base_proposition_name("Dunkin' Donuts"), "dunkin_donuts");
  EXPECT_EQ(base_proposition_name("Domino\xe2\x80\x99s"), "dominos");
  EXPECT_EQ(base_proposition_name("Stuart St @ Tremont St"), "stuart_st_tremont_st");
  EXPECT_EQ(base_proposition_name("  CPCC Faculty/Theatre Parking "), "cpcc_faculty_theatre_parking");
  EXPECT_EQ(base_proposition_name("Iso Fusion Caf\xc3\xa9"), "iso_fusion_cafe");
  EXPECT_EQ(base_proposition_name("Creativo! Academy"), "creativo_academy");
  EXPECT_EQ(base_proposition_name("7-Eleven"), "7_eleven");
  EXPECT_EQ(base_proposition_name("\xe5\xbd\xa9\xe7\xa6\x8f\xe6\xa8\x93"),
            "\xe5\xbd\xa9\xe7\xa6\x8f\xe6\xa8\x93");
  EXPECT_EQ(base_proposition_name("?!"), "");
}

TEST(SemanticMap, PropositionsAreInjectiveAndReversible) {
  semantic_map m("t");
  const auto a = m.add_landmark("desk A");
  const auto b = m.add_landmark("Desk a");
  const auto c = m.add_landmark("desk a 2");
  const auto d = m.add_landmark("T");
  const auto e = m.add_landmark("!!");
  const auto f = m.add_landmark("??");
  EXPECT_EQ(m.landmarks()[a].proposition, "desk_a");
  EXPECT_EQ(m.landmarks()[b].proposition, "desk_a_2");
  EXPECT_EQ(m.landmarks()[c].proposition, "desk_a_2_2");
  EXPECT_EQ(m.landmarks()[d].proposition, "t_2");  // "t" is the LBT constant true
  EXPECT_EQ(m.landmarks()[e].proposition, "landmark_2");
  EXPECT_EQ(m.landmarks()[f].proposition, "landmark_3");
  for (std::uint32_t i = 0; i < m.num_landmarks(); ++i) {
    EXPECT_EQ(m.find_proposition(m.landmarks()[i].proposition), i);
    EXPECT_EQ(m.find_landmark(m.landmarks()[i].key), i);
  }
  EXPECT_FALSE(m.find_proposition("desk").has_value());
  EXPECT_THROW(m.add_landmark("desk A"), std::invalid_argument);
}

TEST(SharedMaps, BothIndoorMapsLoad) {
  const std::filesystem::path dir = std::filesystem::path(L2L_SHARED_DIR) / "data" / "maps";
  auto house = parse_semantic_map(slurp(dir / "indoor_house.json"));
  ASSERT_TRUE(house.ok()) << house.message();
  const auto& h = house.value;
  EXPECT_EQ(h.name(), "indoor_house");
  EXPECT_EQ(h.num_landmarks(), 8u);
  ASSERT_TRUE(h.has_graph());
  EXPECT_EQ(h.graph().num_nodes(), 11u);
  EXPECT_EQ(h.graph().at(h.graph().start()).id, "entrance");
  EXPECT_EQ(h.graph().num_arcs(), 22u);  // 11 undirected edges
  auto desk = h.find_proposition("desk_a");
  ASSERT_TRUE(desk);
  EXPECT_EQ(h.landmarks()[*desk].key, "desk A");
  const auto& attrs = h.landmarks()[*desk].attributes;
  ASSERT_EQ(attrs.size(), 2u);
  EXPECT_EQ(attrs[0], (std::pair<std::string, std::string>{"material", "wood"}));
  auto v = h.graph().find_node("desk_a");
  ASSERT_TRUE(v);
  ASSERT_EQ(h.graph().at(*v).landmarks.size(), 1u);
  EXPECT_EQ(h.graph().at(*v).landmarks[0], *desk);
  ASSERT_TRUE(h.graph().at(*v).xy);
  EXPECT_EQ((*h.graph().at(*v).xy)[1], -2.0);
  EXPECT_TRUE(h.warnings().empty());

  auto office = parse_semantic_map(slurp(dir / "indoor_office.json"));
  ASSERT_TRUE(office.ok()) << office.message();
  auto cls = office.value.find_proposition("classroom");
  ASSERT_TRUE(cls);
  EXPECT_EQ(office.value.landmarks()[*cls].attributes[0].second, "glass, grey");
  EXPECT_TRUE(office.value.find_proposition("hallway_a"));
  EXPECT_EQ(office.value.graph().num_nodes(), 10u);
}

TEST(SharedMaps, EveryLandmarkDatabaseLoadsWithInjectivePropositions) {
  const std::filesystem::path dir = std::filesystem::path(L2L_SHARED_DIR) / "data" / "osm_landmarks";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    auto m = parse_semantic_map(slurp(entry.path()));
    ASSERT_TRUE(m.ok()) << entry.path() << ": " << m.message();
    EXPECT_FALSE(m.value.has_graph());
    EXPECT_GE(m.value.num_landmarks(), 10u) << entry.path();
    std::set<std::string> props;
    for (std::uint32_t i = 0; i < m.value.num_landmarks(); ++i) {
      const auto& lm = m.value.landmarks()[i];
      EXPECT_FALSE(lm.proposition.empty());
      EXPECT_TRUE(props.insert(lm.proposition).second) << lm.proposition;
      EXPECT_EQ(m.value.find_proposition(lm.proposition), i);
      EXPECT_EQ(lm.proposition.find_first_of(" ,.'&@/()!-"), std::string::npos) << lm.proposition;
    }
  }
  EXPECT_EQ(files, 11);
}

TEST(Fixtures, LandmarkDatabaseValuesAreKeptAsText) {
  auto m = parse_semantic_map(slurp(std::filesystem::path(L2L_TEST_DATA) / "maps" / "city_db.json"));
  ASSERT_TRUE(m.ok()) << m.message();
  const auto& db = m.value;
  ASSERT_EQ(db.num_landmarks(), 7u);
  EXPECT_EQ(db.landmarks()[0].key, "Caf\xc3\xa9 Ol\xc3\xa9");  // file order is kept
  EXPECT_EQ(db.landmarks()[0].proposition, "cafe_ole");
  EXPECT_EQ(db.landmarks()[1].proposition, "cafe_ole_2");
  EXPECT_EQ(db.landmarks()[2].proposition, "dunkin_donuts");
  EXPECT_EQ(db.landmarks()[3].proposition, "stuart_st_tremont_st");
  EXPECT_EQ(db.landmarks()[4].proposition, "t_2");
  EXPECT_EQ(db.landmarks()[5].proposition, "7_eleven");
  const auto& stop = db.landmarks()[3].attributes;
  EXPECT_EQ(stop[1].second, "true");
  EXPECT_EQ(stop[2].second, "43, 55");
  EXPECT_EQ(db.landmarks()[4].attributes[1].second, "-1.50");
}

TEST(Fixtures, DirectedEdges) {
  auto m = parse_semantic_map(slurp(std::filesystem::path(L2L_TEST_DATA) / "maps" / "one_way_loop.json"));
  ASSERT_TRUE(m.ok()) << m.message();
  const auto& g = m.value.graph();
  auto id = [&](const char* s) { return *g.find_node(s); };
  auto succ = [&](const char* s) {
    std::set<std::string> out;
    for (auto w : g.successors(id(s))) out.insert(g.at(w).id);
    return out;
  };
  EXPECT_EQ(succ("s"), (std::set<std::string>{"a", "d"}));
  EXPECT_EQ(succ("a"), (std::set<std::string>{"b"}));
  EXPECT_EQ(succ("c"), (std::set<std::string>{"a"}));
  EXPECT_EQ(succ("d"), (std::set<std::string>{"s"}));  // the spur is two-way
}

struct bad_case {
  const char* name;
  const char* json;
  const char* expected;  // substring of the rendered message
};

class MalformedMap : public ::testing::TestWithParam<bad_case> {};

TEST_P(MalformedMap, ReportsTheRightLocatedMessage) {
  const auto& c = GetParam();
  auto m = parse_semantic_map(c.json);
  ASSERT_FALSE(m.ok()) << c.name;
  EXPECT_NE(m.message().find(c.expected), std::string::npos) << c.name << ": " << m.message();
}

constexpr const char* graph_head =
    R"({"name": "m", "landmarks": {"desk A": {"color": "brown"}, "door": {}},
 "graph": {"start": "s", "nodes": [{"id": "s", "landmark": "door"}, {"id": "d", "landmark": "desk A"})";

std::string with_graph(const std::string& more_nodes, const std::string& edges,
                       const std::string& start = "s") {
  std::string head = graph_head;
  if (start != "s") head.replace(head.find("\"start\": \"s\""), 12, "\"start\": \"" + start + "\"");
  return head + more_nodes + "],\n \"edges\": " + edges + "}}";
}

const std::string s_unknown_node = with_graph("", R"([["s", "d"], ["d", "s"], ["s", "hall_9"]])");
const std::string s_dup_node = with_graph(R"(, {"id": "d"})", "[]");
const std::string s_unknown_start = with_graph("", "[]", "lobby");
const std::string s_unknown_lm = with_graph(R"(, {"id": "x", "landmark": "Desk a"})", "[]");
const std::string s_bad_edge = with_graph("", R"([["s"]])");
const std::string s_bad_xy = with_graph(R"(, {"id": "x", "xy": [1]})", "[]");
const std::string s_edge_obj = with_graph("", R"([{"from": "s", "to": "q"}])");

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedMap,
    ::testing::Values(
        bad_case{"syntax", "{\"landmarks\": {\"a\": {}},\n  \"graph\": {\"start\" \"s\"}}",
                 "line 2, col"},
        bad_case{"syntax_msg", "{\"a\": tru}", "JSON syntax error"},
        bad_case{"truncated", "{\"a\": {\"b\": 1}", "JSON syntax error"},
        bad_case{"empty", "", "JSON syntax error"},
        bad_case{"utf8", "{\"caf\xc3\": {}}", "invalid UTF-8"},
        bad_case{"not_object", "[1, 2]", "a map must be a JSON object, got an array"},
        bad_case{"attrs_not_object", R"({"Citibank": "bank"})",
                 "[\"Citibank\"]: landmark attributes must be an object, got a string"},
        bad_case{"attrs_not_object_design",
                 R"({"name": "x", "landmarks": {"desk A": ["wood"]}})",
                 "landmarks[\"desk A\"]: landmark attributes must be an object, got an array"},
        bad_case{"landmarks_not_object", R"({"name": "x", "landmarks": []})",
                 "landmarks: expected an object, got an array"},
        bad_case{"name_not_string", R"({"name": 3, "landmarks": {}})",
                 "name: expected a string, got a number"},
        bad_case{"duplicate_landmark", "{\"a\": {},\n \"a\": {}}",
                 "line 2, col 2: [\"a\"]: duplicate landmark key"},
        bad_case{"empty_key", R"({" ": {}})", "a landmark key must not be empty"},
        bad_case{"unknown_edge_node", s_unknown_node.c_str(),
                 "graph.edges[2][1]: unknown node \"hall_9\""},
        bad_case{"unknown_edge_node_line", s_unknown_node.c_str(), "line 3, col"},
        bad_case{"duplicate_node", s_dup_node.c_str(),
                 "graph.nodes[2].id: duplicate node id \"d\" (first at graph.nodes[1])"},
        bad_case{"unknown_start", s_unknown_start.c_str(), "graph.start: unknown node \"lobby\""},
        bad_case{"unknown_landmark", s_unknown_lm.c_str(),
                 "graph.nodes[2].landmark: unknown landmark \"Desk a\" (did you mean \"desk A\"?)"},
        bad_case{"bad_edge_arity", s_bad_edge.c_str(),
                 "graph.edges[0]: an edge must be [from, to], got 1 elements"},
        bad_case{"bad_xy", s_bad_xy.c_str(), "graph.nodes[2].xy: expected two numbers [x, y]"},
        bad_case{"edge_object", s_edge_obj.c_str(), "graph.edges[0].to: unknown node \"q\""},
        bad_case{"missing_start",
                 R"({"name": "m", "landmarks": {}, "graph": {"nodes": [{"id": "s"}], "edges": []}})",
                 "graph: missing field \"start\""},
        bad_case{"missing_id",
                 R"({"name": "m", "landmarks": {}, "graph": {"start": "s", "nodes": [{"xy": [0, 0]}], "edges": []}})",
                 "graph.nodes[0]: missing field \"id\""},
        bad_case{"missing_edges",
                 R"({"name": "m", "landmarks": {}, "graph": {"start": "s", "nodes": [{"id": "s"}]}})",
                 "graph: missing field \"edges\""},
        bad_case{"unplaced",
                 R"({"name": "m", "landmarks": {"sofa": {}}, "graph": {"start": "s", "nodes": [{"id": "s"}], "edges": []}})",
                 "landmarks.sofa: landmark \"sofa\" is on no graph node"},
        bad_case{"too_deep", "{\"a\": {\"b\": [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[["
                             "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[["
                             "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[["
                             "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[",
                 "JSON nesting deeper than 256 levels"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(MalformedMap, UnplacedLandmarkCanBeAWarning) {
  const char* json =
      R"({"name": "m", "landmarks": {"sofa": {}}, "graph": {"start": "s", "nodes": [{"id": "s"}], "edges": []}})";
  auto m = parse_semantic_map(json, {.unplaced_landmark_is_error = false});
  ASSERT_TRUE(m.ok()) << m.message();
  ASSERT_EQ(m.value.warnings().size(), 1u);
  EXPECT_NE(m.value.warnings()[0].message.find("on no graph node"), std::string::npos);
}

TEST(MalformedMap, CollectsSeveralErrors) {
  auto m = parse_semantic_map(with_graph(R"(, {"id": "d"})", R"([["s", "zz"]])", "nowhere"));
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.errors.size(), 3u) << m.message();
}

TEST(MalformedMap, SyntaxErrorColumnIsExact) {
  auto m = parse_semantic_map("{\n  \"a\": {},\n  \"b\" {}\n}");
  ASSERT_FALSE(m.ok());
  ASSERT_EQ(m.errors.size(), 1u);
  EXPECT_EQ(m.errors[0].where.line, 3u);
  EXPECT_EQ(m.errors[0].where.begin, 6u);  // the '{' where ':' was expected
}

TEST(Generate, GridIsFourConnectedAndDeterministic) {
  auto m = make_grid_map({.width = 7, .height = 5, .seed = 3});
  ASSERT_TRUE(m.has_graph());
  const auto& g = m.graph();
  EXPECT_EQ(g.num_nodes(), 35u);
  EXPECT_EQ(g.num_arcs(), 2u * (6 * 5 + 7 * 4));
  EXPECT_EQ(g.at(g.start()).id, "x0_y0");
  std::size_t labelled = 0;
  for (const auto& n : g.nodes()) labelled += n.landmarks.size();
  EXPECT_EQ(labelled, 5u);
  EXPECT_TRUE(g.at(g.start()).landmarks.empty());
  auto again = make_grid_map({.width = 7, .height = 5, .seed = 3});
  for (std::uint32_t v = 0; v < g.num_nodes(); ++v) {
    EXPECT_EQ(g.at(v).landmarks, again.graph().at(v).landmarks);
  }
  auto other = make_grid_map({.width = 7, .height = 5, .seed = 4});
  bool differs = false;
  for (std::uint32_t v = 0; v < g.num_nodes(); ++v) {
    differs |= g.at(v).landmarks != other.graph().at(v).landmarks;
  }
  EXPECT_TRUE(differs);
}

TEST(Generate, RandomMapIsConnected) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    auto m = make_random_map({.num_nodes = 8, .seed = seed});
    const auto& g = m.graph();
    std::vector<bool> seen(g.num_nodes(), false);
    std::vector<std::uint32_t> stack{g.start()};
    seen[g.start()] = true;
    std::size_t count = 1;
    while (!stack.empty()) {
      auto v = stack.back();
      stack.pop_back();
      for (auto w : g.successors(v)) {
        if (!seen[w]) {
          seen[w] = true;
          ++count;
          stack.push_back(w);
        }
      }
    }
    EXPECT_EQ(count, 8u) << seed;
  }
}

}  // namespace
}  // namespace lang2ltl::maps
