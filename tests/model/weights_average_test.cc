// SPDX-License-Identifier: MIT
// Weight averaging of a network and its fine-tuned copy: the midpoint tensor by tensor, rows
// of words the copy added taken from it, and mismatched networks refused.
#include <gtest/gtest.h>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/model/weights.hh"

namespace lang2ltl::model {
namespace {

weights network(std::string vocab, std::int64_t rows, float value) {
  weights w;
  w.meta["model"] = "lifted_translator";
  w.meta["source_vocab"] = std::move(vocab);
  w.meta["program_vocab"] = "F\nG";
  tensor emb{{rows, 2}, std::vector<float>(static_cast<std::size_t>(rows * 2), value)};
  w.tensors["enc.embedding"] = emb;
  w.tensors["out.bias"] = tensor{{3}, {value, 2 * value, 3 * value}};
  return w;
}

TEST(WeightAveraging, GivesTheWeightedMeanAndKeepsTheCopysNewRows) {
  const weights a = network("<pad>\n<unk>\ngo", 3, 1.f);
  weights b = network("<pad>\n<unk>\ngo\nvisit\n", 4, 3.f);  // as files end it
  b.tensors["enc.embedding"].stored_as = tensor_storage::float16;
  const weights m = average_networks(a, b);
  const auto& e = m.tensors.at("enc.embedding");
  ASSERT_EQ(e.shape, (std::vector<std::int64_t>{4, 2}));
  for (std::size_t i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(e.data[i], 2.f);  // a's three rows: the mean
  EXPECT_FLOAT_EQ(e.data[6], 3.f);  // "visit", which only b reads: b's row
  EXPECT_FLOAT_EQ(e.data[7], 3.f);
  EXPECT_EQ(e.stored_as, tensor_storage::float16);  // b's storage
  const auto& bias = m.tensors.at("out.bias").data;
  EXPECT_FLOAT_EQ(bias[2], 6.f);
  EXPECT_EQ(m.meta.at("source_vocab"), b.meta.at("source_vocab"));
  EXPECT_TRUE(m.meta.count("averaged"));
  const weights q = average_networks(a, b, 0.25f);
  EXPECT_FLOAT_EQ(q.tensors.at("out.bias").data[0], 1.5f);
}

TEST(WeightAveraging, RefusesNetworksThatAreNotOneRunsTwoPoints) {
  const weights a = network("<pad>\n<unk>\ngo", 3, 1.f);
  EXPECT_THROW(average_networks(a, network("<pad>\n<unk>\nvisit", 3, 1.f)), error);  // other words
  EXPECT_THROW(average_networks(a, network("<pad>\n<unk>\ngone\n", 3, 1.f)), error);
  weights fewer = network("<pad>\n<unk>", 2, 1.f);
  EXPECT_THROW(average_networks(a, fewer), error);  // b reads fewer words
  weights other_program = network("<pad>\n<unk>\ngo", 3, 1.f);
  other_program.meta["program_vocab"] = "F";
  EXPECT_THROW(average_networks(a, other_program), error);
  weights wider = network("<pad>\n<unk>\ngo", 3, 1.f);
  wider.tensors["out.bias"] = tensor{{4}, {1, 2, 3, 4}};
  EXPECT_THROW(average_networks(a, wider), error);  // a shape that differs past the rows
  weights missing = network("<pad>\n<unk>\ngo", 3, 1.f);
  missing.tensors.erase("out.bias");
  EXPECT_THROW(average_networks(a, missing), error);
  weights ensemble = a;
  ensemble.meta["ensemble"] = "2";
  EXPECT_THROW(average_networks(a, ensemble), error);
}

}  // namespace
}  // namespace lang2ltl::model
