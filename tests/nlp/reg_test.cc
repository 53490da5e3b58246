// SPDX-License-Identifier: MIT
// Referring-expression grounding: indoor attributes and synonyms, ambiguity, unknowns, the
// resources being absent, map-aware span refinement, and held-out city accuracy.
#include "lang2ltl/nlp/reg.hh"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lang2ltl/maps/parse.hh"
#include "lang2ltl/nlp/rer_corpus.hh"

namespace lang2ltl::nlp::reg {
namespace {

std::string resource_dir() { return std::string(L2L_SOURCE_DIR) + "/.cache/lexicon"; }

const resources& shared_resources() {
  static const resources r = load_resources(resource_dir());
  return r;
}

bool have_resources() {
  const auto& r = shared_resources();
  return r.lex && r.vectors;
}

maps::semantic_map load_map(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  auto p = maps::parse_semantic_map(ss.str());
  EXPECT_TRUE(p.ok()) << p.message();
  return std::move(p.value);
}

maps::semantic_map house() { return load_map(std::string(L2L_SHARED_DIR) + "/data/maps/indoor_house.json"); }
maps::semantic_map office() { return load_map(std::string(L2L_SHARED_DIR) + "/data/maps/indoor_office.json"); }

std::string best(const grounder& g, std::string_view text) {
  auto r = g.ground(text);
  return r.result == outcome::grounded ? r.best.key : std::string(r.result == outcome::unknown ? "<unknown>" : "<ambiguous>");
}

TEST(Reg, IndoorAttributesAndSynonyms) {
  if (!have_resources()) GTEST_SKIP() << "run scripts/setup-lexicon.sh for the lexicon and vectors";
  grounder h(house(), shared_resources());
  EXPECT_EQ(best(h, "the brown wooden desk"), "desk A");
  EXPECT_EQ(best(h, "the white desk"), "desk B");
  EXPECT_EQ(best(h, "the metal desk"), "desk B");
  EXPECT_EQ(best(h, "the sofa"), "couch");
  EXPECT_EQ(best(h, "the IKEA couch"), "couch");
  EXPECT_EQ(best(h, "the bookrack"), "bookshelf");
  EXPECT_EQ(best(h, "the bookcase"), "bookshelf");
  EXPECT_EQ(best(h, "the counter"), "kitchen counter");
  EXPECT_EQ(best(h, "the steel door"), "door");
  EXPECT_EQ(best(h, "desk A"), "desk A");
  grounder o(office(), shared_resources());
  EXPECT_EQ(best(o, "the stairs"), "staircase");
  EXPECT_EQ(best(o, "the classroom with the glass door"), "classroom");
  EXPECT_EQ(best(o, "the office with the wooden door"), "office");
  EXPECT_EQ(best(o, "the table in the atrium"), "table B");
  EXPECT_EQ(best(o, "the blue table"), "table A");
  EXPECT_EQ(best(o, "the hallway decorated with paintings"), "hallway A");
  EXPECT_EQ(best(o, "the purple lift"), "elevator");
  EXPECT_EQ(best(o, "the front desk"), "front desk");
}

TEST(Reg, RelatedButDifferentThingsAreUnknownNotGuessed) {
  if (!have_resources()) GTEST_SKIP() << "run scripts/setup-lexicon.sh";
  grounder h(house(), shared_resources());
  // Vectors say stairs ~ door, bathroom ~ kitchen: topical relatedness is no match.
  EXPECT_EQ(best(h, "the stairs"), "<unknown>");
  EXPECT_EQ(best(h, "the bathroom"), "<unknown>");
  EXPECT_EQ(best(h, "the refrigerator"), "<unknown>");
  grounder o(office(), shared_resources());
  EXPECT_EQ(best(o, "the cafeteria"), "<unknown>");
  EXPECT_EQ(best(o, "the stairs"), "staircase");  // a real synonym still grounds
}

TEST(Reg, ANarrowerWordDoesNotNameABroaderLandmark) {
  if (!have_resources()) GTEST_SKIP() << "run scripts/setup-lexicon.sh";
  // WordNet: a kitchen is a room, so "kitchen" ranks the server room first; but the server
  // room is no kitchen, and the lab has none: unknown, not the server room.
  grounder lab(load_map(std::string(L2L_SOURCE_DIR) + "/examples/lab.json"), shared_resources());
  EXPECT_EQ(best(lab, "the kitchen"), "<unknown>");
  EXPECT_EQ(best(lab, "the room with the servers"), "server room");
  EXPECT_EQ(best(lab, "the server room"), "server room");
}

TEST(Reg, NegatedAttributesCountAgainstALandmark) {
  if (!have_resources()) GTEST_SKIP() << "run scripts/setup-lexicon.sh";
  grounder o(office(), shared_resources());
  EXPECT_EQ(best(o, "the hallway without paintings"), "hallway B");
  EXPECT_EQ(best(o, "the hallway with paintings"), "hallway A");
  grounder h(house(), shared_resources());
  EXPECT_EQ(best(h, "the desk that is not wooden"), "desk B");
}

TEST(Reg, CrossCheckKeepsMissingPlacesAndDropsLoneArticles) {
  if (!have_resources()) GTEST_SKIP() << "run scripts/setup-lexicon.sh";
  grounder h(house(), shared_resources());
  auto spans = [](std::string_view cmd, std::vector<std::pair<std::size_t, std::size_t>> at) {
    std::vector<lang2ltl::nlp::rer::span> out;
    for (auto [b, e] : at) {
      lang2ltl::nlp::rer::span s;
      s.begin = b;
      s.end = e;
      s.text = std::string(cmd.substr(b, e - b));
      out.push_back(s);
    }
    return out;
  };
  const std::string cmd = "go to the couch, then the library";
  auto found = spans(cmd, {{6, 15}, {22, 33}});
  cross_check(cmd, found, h);
  ASSERT_EQ(found.size(), 2u);  // the library is not on the map: kept, flagged, not dropped
  EXPECT_TRUE(found[1].unsure);
  const std::string cmd2 = "go to the couch and do not visit a later one";
  auto found2 = spans(cmd2, {{6, 15}, {33, 34}});
  cross_check(cmd2, found2, h);
  ASSERT_EQ(found2.size(), 1u);  // "a" alone is an article, not desk A
  EXPECT_EQ(found2[0].text, "the couch");
}

TEST(Reg, RunnerUpMarginAmbiguousUnknown) {
  if (!have_resources()) GTEST_SKIP() << "run scripts/setup-lexicon.sh";
  maps::semantic_map m("two desks");
  m.add_landmark("desk A", {{"color", "brown"}});
  m.add_landmark("desk B", {{"color", "brown"}});
  m.add_landmark("lamp", {{"color", "red"}});
  grounder g(m, shared_resources());
  auto a = g.ground("the brown desk");
  EXPECT_EQ(a.result, outcome::ambiguous);
  ASSERT_EQ(a.ambiguous.size(), 2u);
  EXPECT_NE(a.ambiguous[0].key, "lamp");
  auto b = g.ground("desk B");
  EXPECT_EQ(b.result, outcome::grounded);
  EXPECT_EQ(b.best.key, "desk B");
  EXPECT_EQ(b.best.proposition, "desk_b");
  EXPECT_EQ(b.runner_up.key, "desk A");
  EXPECT_GT(b.margin, 0.0);
  EXPECT_DOUBLE_EQ(b.margin, b.best.score - b.runner_up.score);
  EXPECT_EQ(g.ground("the swimming pool").result, outcome::unknown);
  // Colours are never interchangeable, even though their vectors are close.
  EXPECT_EQ(best(g, "the red lamp"), "lamp");
  EXPECT_EQ(g.ground("the blue lamp").best.score < g.ground("the red lamp").best.score, true);
}

TEST(Reg, WorksWithoutResources) {
  grounder g(house());
  EXPECT_EQ(g.warnings().size(), 2u);
  EXPECT_EQ(best(g, "the kitchen counter"), "kitchen counter");
  EXPECT_EQ(best(g, "the blue couch"), "couch");
  EXPECT_EQ(best(g, "desk B"), "desk B");
  EXPECT_EQ(g.ground("the unicorn").result, outcome::unknown);
}

TEST(Reg, CrossCheckWidensAddsAndDrops) {
  maps::semantic_map m("city");
  m.add_landmark("Ohio Institution for the Education of the Deaf and Dumb", {{"amenity", "school"}});
  m.add_landmark("Aspire", {{"tourism", "artwork"}});
  m.add_landmark("Grant Medical Center", {{"amenity", "hospital"}});
  grounder g(m, have_resources() ? shared_resources() : resources{});
  std::string cmd = "sometime along the way, go to Ohio Institution for the Education of the Deaf "
                    "and Dumb, then aspire, then the hospital and leave it";
  auto at = [&](std::string_view s) { return cmd.find(s); };
  std::vector<rer::span> spans;
  auto add = [&](std::string_view s) {
    rer::span x;
    x.begin = at(s);
    x.end = x.begin + s.size();
    x.text = std::string(s);
    spans.push_back(x);
  };
  add("the way");
  add("Ohio Institution");
  add("the Education");
  add("the Deaf");
  add("Dumb");
  add("the hospital");
  cross_check(cmd, spans, g);
  std::vector<std::string> got;
  for (const auto& s : spans) got.push_back(s.text);
  EXPECT_EQ(got, (std::vector<std::string>{"Ohio Institution for the Education of the Deaf and Dumb",
                                           "aspire", "the hospital", "it"}));
  EXPECT_EQ(spans.back().antecedent, 2);
}

/// The span texts `cross_check` makes of the tagged texts, each found in `cmd` after the one
/// before.
std::vector<std::string> cross_checked(const std::string& cmd, const std::vector<std::string>& tagged,
                                       const grounder& g) {
  std::vector<rer::span> spans;
  std::size_t from = 0;
  for (const auto& t : tagged) {
    rer::span x;
    x.begin = cmd.find(t, from);
    EXPECT_NE(x.begin, std::string::npos) << t;
    x.end = x.begin + t.size();
    x.text = t;
    from = x.end;
    spans.push_back(x);
  }
  cross_check(cmd, spans, g);
  std::vector<std::string> got;
  for (const auto& s : spans) got.push_back(s.text);
  return got;
}

// Span edges on a real city map. A name and a description side by side are joined when the
// description fits the name's landmark nearly as well as its own best: on the Houston map
// "fast food restaurant" alone is a little more Chipotle (0.93) than Five Guys (0.88), and it
// was left a place of its own. Two names side by side stay two.
TEST(Reg, CrossCheckFitsSpansOnACityMap) {
  grounder g(load_map(std::string(L2L_SHARED_DIR) + "/data/osm_landmarks/houston.json"),
             have_resources() ? shared_resources() : resources{});
  auto check = [&](const std::string& cmd, const std::vector<std::string>& tagged) {
    return cross_checked(cmd, tagged, g);
  };
  using texts = std::vector<std::string>;
  EXPECT_EQ(check("then go to five guys fast food restaurant", {"five guys", "fast food restaurant"}),
            (texts{"five guys fast food restaurant"}));
  EXPECT_EQ(check("visit Five Guys Chipotle", {"Five Guys", "Chipotle"}),
            (texts{"Five Guys", "Chipotle"}));
  // A word the map does not know before an exact name goes when the whole grounds nowhere
  // ("sure office depot" is ambiguous among the map's offices).
  EXPECT_EQ(check("make sure office depot is visited", {"sure office depot"}),
            (texts{"office depot"}));
}

// The edges of tagged spans are fitted to the map: words it does not know in front or behind go,
// its streets and the landmark's type words after a span come in, two landmarks in one span
// are split, an untagged "the <type of one landmark>" is added, and names that hold "and" or a
// modifier the map lacks stay as they are.
TEST(Reg, CrossCheckFitsSpanEdgesToTheMap) {
  maps::semantic_map m("town");
  m.add_landmark("Corner Bakery", {{"shop", "bakery"}});
  m.add_landmark("Harbor Lot", {{"amenity", "parking"}});
  m.add_landmark("Quill Books", {{"shop", "books"}, {"addr:street", "Linden Avenue"}});
  m.add_landmark("Maple Hall", {{"place", "locality"}});
  m.add_landmark("Smith and Wollensky", {{"amenity", "restaurant"}});
  m.add_landmark("Clock Tower", {{"tourism", "attraction"}});
  grounder g(m, have_resources() ? shared_resources() : resources{});
  auto check = [&](const std::string& cmd, const std::vector<std::string>& tagged) {
    return cross_checked(cmd, tagged, g);
  };
  using texts = std::vector<std::string>;
  // "the response" + "to" + the bakery is joined as one description, then trimmed to the place
  EXPECT_EQ(check("always the response to the Corner Bakery is Harbor Lot in the next time step",
                  {"the response", "the Corner Bakery", "Harbor Lot"}),
            (texts{"the Corner Bakery", "Harbor Lot"}));
  // a verb at the command's start goes; the street after "on", untagged and lower-case, comes in
  EXPECT_EQ(check("Find Quill Books on linden avenue, then Harbor Lot", {"Find Quill Books", "Harbor Lot"}),
            (texts{"Quill Books on linden avenue", "Harbor Lot"}));
  // the street tagged on its own, in part, is taken in whole
  EXPECT_EQ(check("go to the bookshop on linden avenue", {"the bookshop", "avenue"}),
            (texts{"the bookshop on linden avenue"}));
  // the landmark's own type after its name
  EXPECT_EQ(check("visit Maple Hall locality twice", {"Maple Hall"}), (texts{"Maple Hall locality"}));
  // a last word the map does not know
  EXPECT_EQ(check("visit Corner Bakery and Clock Tower consecutively", {"Corner Bakery", "Clock Tower consecutively"}),
            (texts{"Corner Bakery", "Clock Tower"}));
  EXPECT_EQ(check("visit Corner Bakery with Clock Tower", {"Corner Bakery with", "Clock Tower"}),
            (texts{"Corner Bakery", "Clock Tower"}));
  // two landmarks in one span; a name with "and" stays whole
  EXPECT_EQ(check("go to Corner Bakery and Harbor Lot", {"Corner Bakery and Harbor Lot"}),
            (texts{"Corner Bakery", "Harbor Lot"}));
  EXPECT_EQ(check("go to Smith and Wollensky then Harbor Lot", {"Smith and Wollensky", "Harbor Lot"}),
            (texts{"Smith and Wollensky", "Harbor Lot"}));
  // a landmark's type after an article, untagged: added; not when the phrase goes on with a
  // word of the map ("the parking lot" is the tagger's to find)
  EXPECT_EQ(check("go to the locality, then Harbor Lot", {"Harbor Lot"}), (texts{"the locality", "Harbor Lot"}));
  EXPECT_EQ(check("go to Harbor Lot and then the locality.", {"Harbor Lot"}), (texts{"Harbor Lot", "the locality"}));
  EXPECT_EQ(check("go to the parking lot", {}), (texts{}));
  // a description the map lacks stays whole, not cut to "... by the"
  EXPECT_EQ(check("go to Harbor Lot by the window", {"Harbor Lot by the window"}), (texts{"Harbor Lot by the window"}));
  // a modifier the map lacks, inside the command, stays
  EXPECT_EQ(check("go to the tall clock tower", {"the tall clock tower"}), (texts{"the tall clock tower"}));
}

// "it" is a pronoun, except as a value of its own (office=it) and after an article.
TEST(Reg, AnItOfficeIsNotAPronoun) {
  maps::semantic_map m("city");
  m.add_landmark("Linode", {{"office", "it"}, {"shop", "*"}});
  m.add_landmark("The UPS Store", {{"amenity", "post_office"}, {"brand", "The UPS Store"}});
  grounder g(m, have_resources() ? shared_resources() : resources{});
  EXPECT_EQ(best(g, "the it office"), "Linode");
  EXPECT_EQ(best(g, "the post office"), "The UPS Store");
}

// "on <street>" says where a landmark is: the street's words match streets, not a building
// named after the street.
TEST(Reg, AStreetAfterOnMatchesStreetsNotNames) {
  if (!have_resources()) GTEST_SKIP() << "run scripts/setup-lexicon.sh";
  maps::semantic_map m("city");
  m.add_landmark("Marlowe Hall North", {{"building", "yes"}, {"addr:street", "Marlowe Avenue"}});
  m.add_landmark("Marlowe Hall South", {{"building", "yes"}, {"addr:street", "Marlowe Avenue"}});
  m.add_landmark("Blue Heron", {{"amenity", "restaurant"}, {"addr:street", "Marlowe Avenue"}});
  m.add_landmark("Tansy Tutoring", {{"amenity", "school"}, {"addr:street", "Quarrybrook Drive"}});
  m.add_landmark("Quarrybrook Hall", {{"building", "yes"}, {"addr:street", "Quarrybrook Drive"}});
  m.add_landmark("Ellery Books", {{"shop", "books"}, {"addr:street", "Quarrybrook Drive"}});
  grounder g(m, shared_resources());
  auto r = g.ground("the restaurant on Marlowe Avenue");
  EXPECT_EQ(r.result, outcome::grounded);
  EXPECT_EQ(r.best.key, "Blue Heron");
  auto s = g.ground("the school on Quarrybrook Drive");
  EXPECT_EQ(s.result, outcome::grounded);
  EXPECT_EQ(s.best.key, "Tansy Tutoring");
  // Without "on", the same words still name the building.
  EXPECT_EQ(g.ground("Marlowe Hall North").best.key, "Marlowe Hall North");
  EXPECT_EQ(best(g, "the hall on Quarrybrook Drive"), "Quarrybrook Hall");
}

// "shop" of a cafe's cuisine "coffee_shop" is a kind of place, not a cuisine: a florist's shop
// is not penalized for not serving it (it tied with the cafe before), and real cuisine words
// still count against the restaurants that do not serve them.
TEST(Reg, KindsOfPlaceAreNoCuisineWords) {
  maps::semantic_map m("city");
  m.add_landmark("Kettle Corner", {{"amenity", "cafe"}, {"cuisine", "coffee_shop"}});
  m.add_landmark("Fenwick Blooms", {{"shop", "florist"}});
  m.add_landmark("Rocco's", {{"amenity", "restaurant"}, {"cuisine", "pizza"}});
  m.add_landmark("Dalby Grill", {{"amenity", "restaurant"}, {"cuisine", "burger"}});
  for (const resources* r : {&shared_resources(), static_cast<const resources*>(nullptr)}) {
    grounder g(m, r ? *r : resources{});
    auto florist = g.ground("the florist shop");
    EXPECT_EQ(florist.result, outcome::grounded);
    EXPECT_EQ(florist.best.key, "Fenwick Blooms");
    EXPECT_GT(florist.margin, 0.1);
    EXPECT_EQ(best(g, "the coffee shop"), "Kettle Corner");
    EXPECT_EQ(best(g, "the pizza restaurant"), "Rocco's");
    EXPECT_EQ(best(g, "the burger restaurant"), "Dalby Grill");
  }
}

/// Held-out city commands (lifted evaluation rows over the held-out databases) with the map.
struct held_out_set {
  std::vector<rer::database> dbs;
  std::vector<std::vector<data::grounded_command>> cmds;
};

held_out_set held_out(int passes, std::uint64_t seed) {
  held_out_set h;
  auto dbs = rer::load_databases(std::string(L2L_SHARED_DIR) + "/data/osm_landmarks");
  std::vector<std::string> names;
  for (const auto& d : dbs) names.push_back(d.name);
  auto split = rer::split_databases(names);
  auto lifted = rer::load_lifted_split(std::string(L2L_SHARED_DIR) +
                                       "/data/lang2ltl_lifted/symbolic_batch12_noperm_pun.csv");
  for (auto& d : dbs)
    if (std::find(split.held_out.begin(), split.held_out.end(), d.name) != split.held_out.end()) {
      rer::database one[1] = {d};
      h.cmds.push_back(rer::generate_corpus(one, lifted.eval, {.passes = passes, .seed = seed}));
      h.dbs.push_back(std::move(d));
    }
  return h;
}

double reg_accuracy(const held_out_set& h, bool verbose) {
  std::size_t ok = 0, total = 0;
  int shown = 0;
  for (std::size_t d = 0; d < h.dbs.size(); ++d) {
    grounder g(h.dbs[d].map, shared_resources());
    for (const auto& c : h.cmds[d])
      for (std::size_t k = 0; k < c.rec.spans.size(); ++k) {
        if (c.pronoun[k]) continue;
        const auto& sp = c.rec.spans[k];
        std::string text = c.rec.text.substr(sp.begin, sp.end - sp.begin);
        const std::string& gold = c.rec.groundings.at(sp.prop);
        auto r = g.ground(text);
        bool good = r.result == outcome::grounded && r.best.key == gold;
        ok += good;
        ++total;
        if (!good && verbose && shown++ < 60)
          std::fprintf(stderr, "MISS [%s] gold '%s' got '%s' %.3f (runner-up '%s' %.3f) %s\n",
                       text.c_str(), gold.c_str(), r.best.key.c_str(), r.best.score,
                       r.runner_up.key.c_str(), r.runner_up.score,
                       r.result == outcome::ambiguous ? "AMBIGUOUS" : r.result == outcome::unknown ? "UNKNOWN" : "");
      }
  }
  if (verbose) std::fprintf(stderr, "REG held-out accuracy %.4f (%zu / %zu)\n", double(ok) / double(total), ok, total);
  return total ? double(ok) / double(total) : 0;
}

TEST(RegHeldOut, CitiesAtLeast98Percent) {
  if (!have_resources()) GTEST_SKIP() << "run scripts/setup-lexicon.sh";
  auto h = held_out(1, 4242);
  EXPECT_GE(reg_accuracy(h, false), 0.98);
}

TEST(RegHeldOut, DISABLED_Report) {
  auto h = held_out(2, 4242);
  reg_accuracy(h, true);
}

}  // namespace
}  // namespace lang2ltl::nlp::reg
