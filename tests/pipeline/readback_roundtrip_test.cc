// SPDX-License-Identifier: MIT
// Issue 5's read-back round trip: for each of the 48 (pattern, n) templates of the paper's
// catalogue (ltl/patterns.hh, n <= 5), instantiated with landmarks of an indoor map, the
// pipeline's read-back (explain() with the map's landmark names), translated again by the
// pipeline on the same map, must give a formula equivalent to the template's. Each failure
// prints the template, the read-back, the places, the lifted command and formula, and got vs
// gold; the summary line counts the templates that pass per map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "lang2ltl/automata/equivalence.hh"
#include "lang2ltl/ltl/patterns.hh"
#include "lang2ltl/ltl/print.hh"
#include "lang2ltl/maps/parse.hh"
#include "lang2ltl/pipeline/explain.hh"
#include "lang2ltl/pipeline/pipeline.hh"

#include "describe_places.hh"

namespace {

namespace pl = lang2ltl::pipeline;
namespace ltl = lang2ltl::ltl;
using lang2ltl::ltl::formula;

std::shared_ptr<const pl::components> shipped() {
  static auto parts = std::make_shared<const pl::components>(
      pl::load_components(pl::default_component_paths(L2L_SOURCE_DIR)));
  return parts;
}

pl::prepared_map load(const std::string& file) {
  std::ifstream in(std::string(L2L_SHARED_DIR) + "/data/maps/" + file);
  EXPECT_TRUE(in) << file;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto parsed = lang2ltl::maps::parse_semantic_map(text);
  EXPECT_TRUE(parsed.ok()) << parsed.message();
  return pl::prepared_map(std::move(parsed.value), shipped()->grounding);
}

struct map_case {
  const char* file;
  std::vector<std::string> landmarks;  ///< the places of a template, in argument order
};

using lang2ltl::pipeline::testing::describe_places;

int round_trip(const map_case& mc) {
  const pl::prepared_map m = load(mc.file);
  pl::pipeline pipe(shipped());
  lang2ltl::automata::language_checker checker;
  std::map<std::string, std::string> key_of;  // proposition -> landmark key
  std::vector<formula> props;
  for (const auto& key : mc.landmarks) {
    const auto it = std::find_if(m.map().landmarks().begin(), m.map().landmarks().end(),
                                 [&](const auto& l) { return l.key == key; });
    EXPECT_NE(it, m.map().landmarks().end()) << key << " is not on " << mc.file;
    if (it == m.map().landmarks().end()) return 0;
    props.push_back(formula::ap(it->proposition));
    key_of[it->proposition] = it->key;
  }
  pl::explain_options eo;
  eo.name_of = [&](formula p) {
    auto it = key_of.find(p.ap_name());
    return it == key_of.end() ? std::string() : it->second;
  };

  const auto entries = ltl::catalogue(5, false);
  EXPECT_EQ(entries.size(), 48u);
  int pass = 0;
  std::vector<std::string> failed;
  for (const auto& e : entries) {
    const std::size_t k = ltl::arity(e.p).kind == ltl::arity_kind::counted ? 1 : e.props.size();
    const std::vector<formula> args(props.begin(), props.begin() + static_cast<std::ptrdiff_t>(k));
    const formula gold = ltl::instantiate_formula(e.p, args, e.n);
    const std::string readback = pl::explain(gold, eo);
    const pl::translation t = pipe.translate(readback, &m);
    const std::string name = std::string(ltl::pattern_name(e.p)) + " n=" + std::to_string(e.n);
    std::string problem;
    if (!t.grounded()) problem = "no grounded formula";
    else if (!checker.are_equivalent(*t.formula, gold)) problem = "not equivalent";
    if (problem.empty()) {
      ++pass;
      continue;
    }
    failed.push_back(name);
    ADD_FAILURE() << mc.file << ": " << name << ": " << problem << "\n"
                  << "  read-back:   " << readback << "\n"
                  << "  places:\n" << describe_places(t)
                  << "  lifted:      " << t.lifted_command << "\n"
                  << "  lifted ltl:  " << t.lifted.ltl << "\n"
                  << "  got:         " << (t.grounded() ? ltl::to_infix(*t.formula) : std::string("(none)")) << "\n"
                  << "  gold:        " << ltl::to_infix(gold);
  }
  std::printf("[ readback ] %s: %d / %zu templates round-trip\n", mc.file, pass, entries.size());
  std::string list;
  for (const auto& f : failed) list += "; " + f;
  if (!failed.empty()) std::printf("[ readback ]   failing: %s\n", list.c_str() + 2);
  return pass;
}

// Five landmarks of each map with distinct names; argument i of a template is landmark i.
TEST(ReadBackRoundTrip, HouseTemplates) {
  const int pass = round_trip({"indoor_house.json", {"desk A", "kitchen counter", "bookshelf", "couch", "door"}});
  ::testing::Test::RecordProperty("house_passed", pass);
  EXPECT_EQ(pass, 48) << "house: " << pass << " / 48 templates round-trip";
}

TEST(ReadBackRoundTrip, OfficeTemplates) {
  const int pass = round_trip({"indoor_office.json", {"table A", "elevator", "front desk", "classroom", "staircase"}});
  ::testing::Test::RecordProperty("office_passed", pass);
  EXPECT_EQ(pass, 48) << "office: " << pass << " / 48 templates round-trip";
}

}  // namespace
