// SPDX-License-Identifier: MIT
#include "lang2ltl/eval/grounded.hh"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

namespace lang2ltl::eval {
namespace {

data::record gold_record() {
  data::record r;
  r.text = "go to the brown desk then the kitchen";
  r.ltl = "F & \"desk A\" F \"Kitchen\"";
  r.lifted_ltl = "F & a F b";
  r.pattern_type = "sequenced_visit";
  r.spans = {{6, 20, "a"}, {30, 37, "b"}};
  r.groundings = {{"a", "desk A"}, {"b", "Kitchen"}};
  return r;
}

TEST(ParseSystemOutputs, ReadsTranslateJson) {
  auto p = parse_system_outputs(
      "{\"command\":\"x\",\"ltl\":\"F a\",\"spans\":[{\"text\":\"a\",\"start\":0,\"end\":1,"
      "\"landmark\":\"A\"}]}\n\n{\"ltl\":\"G b\"}\n");
  ASSERT_TRUE(p.ok()) << p.message();
  ASSERT_EQ(p.value.size(), 2u);
  EXPECT_EQ(p.value[0].command, "x");
  ASSERT_EQ(p.value[0].spans.size(), 1u);
  EXPECT_EQ(p.value[0].spans[0].end, 1u);
  EXPECT_EQ(p.value[0].spans[0].landmark, "A");
  EXPECT_TRUE(p.value[1].spans.empty());
}

TEST(ParseSystemOutputs, NamesBadLines) {
  auto p = parse_system_outputs("{\"ltl\":\"F a\"}\nnot json\n{\"spans\":[]}\n");
  ASSERT_EQ(p.errors.size(), 2u);
  EXPECT_EQ(p.errors[0].where.line, 2u);
  EXPECT_EQ(p.errors[1].where.line, 3u);
  EXPECT_EQ(p.value.size(), 1u);
}

TEST(EvaluateGrounded, RerRegAndSystem) {
  std::vector<data::record> gold{gold_record(), gold_record(), gold_record()};
  std::vector<system_output> out(3);
  // 1: everything right (propositions in proposition form).
  out[0].ltl = "F & desk_a F kitchen";
  out[0].spans = {{6, 20, "desk A"}, {30, 37, "Kitchen"}};
  // 2: spans right, one grounding wrong, formula wrong.
  out[1].ltl = "F & desk_b F kitchen";
  out[1].spans = {{6, 20, "desk B"}, {30, 37, "Kitchen"}};
  // 3: one span missed, formula does not parse.
  out[2].ltl = "F & desk_a";
  out[2].spans = {{6, 20, "desk A"}};
  scorer s;
  auto r = evaluate_grounded(gold, out, s);
  EXPECT_EQ(r.total.commands, 3u);
  EXPECT_EQ(r.total.rer_correct, 2u);
  EXPECT_EQ(r.total.spans, 6u);
  EXPECT_EQ(r.total.spans_found, 5u);
  EXPECT_EQ(r.total.reg_correct, 4u);
  EXPECT_EQ(r.total.system_correct, 1u);
  EXPECT_EQ(r.total.syntax_errors, 1u);
  EXPECT_DOUBLE_EQ(r.total.reg_accuracy_given_rer(), 80.0);
  EXPECT_EQ(r.by_num_spans.at(2).commands, 3u);
  EXPECT_EQ(r.by_pattern.at("sequenced_visit").system_correct, 1u);

  auto j = nlohmann::json::parse(to_json(r));
  EXPECT_EQ(j["total"]["reg_correct"], 4);
  std::ostringstream md;
  print_markdown(md, r);
  EXPECT_NE(md.str().find("| 3 | 66.67 | 66.67 | 80.00 | 33.33 | 1 |"), std::string::npos)
      << md.str();
}

TEST(EvaluateGrounded, MismatchedInputs) {
  std::vector<data::record> gold{gold_record()};
  std::vector<system_output> none;
  scorer s;
  EXPECT_THROW(evaluate_grounded(gold, none, s), std::invalid_argument);
  std::vector<system_output> other(1);
  other[0].command = "something else";
  other[0].ltl = "F a";
  EXPECT_THROW(evaluate_grounded(gold, other, s), lang2ltl::error);
}

}  // namespace
}  // namespace lang2ltl::eval
