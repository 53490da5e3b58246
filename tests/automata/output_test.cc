// SPDX-License-Identifier: MIT
// HOA and dot printers.
#include <gtest/gtest.h>

#include "lang2ltl/automata/dot.hh"
#include "lang2ltl/automata/hoa.hh"
#include "lang2ltl/automata/translate.hh"
#include "lang2ltl/ltl/parse.hh"

namespace lang2ltl::automata {
namespace {

TEST(Output, HoaHeaderAndBody) {
  const tgba a = translate(ltl::parse_formula("GF a & GF b").value);
  const std::string h = to_hoa(a);
  EXPECT_EQ(h.rfind("HOA: v1\n", 0), 0u);
  EXPECT_NE(h.find("States: 1\n"), std::string::npos) << h;
  EXPECT_NE(h.find("Start: 0\n"), std::string::npos);
  EXPECT_NE(h.find("AP: 2 \"a\" \"b\"\n"), std::string::npos) << h;
  EXPECT_NE(h.find("acc-name: generalized-Buchi 2\n"), std::string::npos) << h;
  EXPECT_NE(h.find("Acceptance: 2 Inf(0)&Inf(1)\n"), std::string::npos) << h;
  EXPECT_NE(h.find("[0&1] 0 {0 1}\n"), std::string::npos) << h;
  EXPECT_NE(h.find("[t] 0\n"), std::string::npos) << h;
  EXPECT_NE(h.find("[0] 0 {0}\n"), std::string::npos) << h;
  EXPECT_NE(h.find("--BODY--\nState: 0 \""), std::string::npos) << h;
  EXPECT_EQ(h.substr(h.size() - 8), "--END--\n");
}

TEST(Output, HoaConstantsAndQuoting) {
  tgba t({ltl::formula::ap("desk \"a\"")}, 0);
  t.add_state();
  t.add_edge(0, 0, cube{});
  const std::string h = to_hoa(t);
  EXPECT_NE(h.find("AP: 1 \"desk \\\"a\\\"\""), std::string::npos) << h;
  EXPECT_NE(h.find("Acceptance: 0 t"), std::string::npos) << h;
  EXPECT_NE(h.find("[t] 0\n"), std::string::npos) << h;
}

TEST(Output, Dot) {
  const tgba a = translate(ltl::parse_formula("a U b").value);
  const std::string d = to_dot(a);
  EXPECT_EQ(d.rfind("digraph", 0), 0u);
  EXPECT_NE(d.find("I -> 0"), std::string::npos);
  EXPECT_NE(d.find("label=\"b"), std::string::npos) << d;
  EXPECT_NE(d.find("label=\"a\"]"), std::string::npos) << d;
  tgba t({ltl::formula::ap("a"), ltl::formula::ap("b")}, 1);
  t.add_state();
  t.add_edge(0, 0, cube{1, 2}, 1);
  EXPECT_NE(to_dot(t).find("label=\"a & !b\\n{0}\"]"), std::string::npos) << to_dot(t);
  EXPECT_EQ(cube_to_string(a, cube{}), "1");
}

}  // namespace
}  // namespace lang2ltl::automata
