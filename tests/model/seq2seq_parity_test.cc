// SPDX-License-Identifier: MIT
// The lean Eigen forward pass against libtorch: tests/data/tiny_model/ holds a tiny random
// model and the logits libtorch computed for it (`lang2ltl train tiny-fixture`, training/).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/model/seq2seq.hh"
#include "lang2ltl/model/weights.hh"

namespace lang2ltl::model {
namespace {

const std::string dir = std::string(L2L_TEST_DATA) + "/tiny_model";

struct parity_case {
  std::vector<std::int32_t> src, tgt;
  std::vector<std::vector<float>> logits;
};

std::vector<parity_case> read_cases() {
  std::ifstream in(dir + "/logits.txt");
  std::vector<parity_case> cases;
  for (std::string line; std::getline(in, line);) {
    std::istringstream l(line);
    std::string head;
    l >> head;
    if (head == "case") cases.emplace_back();
    else if (head == "src") for (int x; l >> x;) cases.back().src.push_back(x);
    else if (head == "tgt") for (int x; l >> x;) cases.back().tgt.push_back(x);
    else if (head == "logits") {
      cases.back().logits.emplace_back();
      for (float x; l >> x;) cases.back().logits.back().push_back(x);
    }
  }
  return cases;
}

// Tolerance: float32 accumulated in a different order than libtorch's kernels.
constexpr float tolerance = 2e-4f;

TEST(Seq2seqParity, MatchesLibtorchLogits) {
  auto w = std::make_shared<const weights>(load_weights(dir + "/tiny.l2lw"));
  seq2seq net(w);
  EXPECT_EQ(net.config().enc_layers, 2);
  EXPECT_EQ(net.config().dec_layers, 2);
  auto cases = read_cases();
  ASSERT_EQ(cases.size(), 3u);
  std::vector<float> logits(static_cast<std::size_t>(net.config().vocab_out));
  for (const auto& c : cases) {
    ASSERT_EQ(c.logits.size(), c.tgt.size());
    decoder_state st;
    auto src = net.encode(c.src, st);
    float max_diff = 0;
    for (std::size_t t = 0; t < c.tgt.size(); ++t) {
      net.step(src, st, c.tgt[t], logits);
      ASSERT_EQ(c.logits[t].size(), logits.size());
      for (std::size_t v = 0; v < logits.size(); ++v)
        max_diff = std::max(max_diff, std::abs(logits[v] - c.logits[t][v]));
    }
    EXPECT_LT(max_diff, tolerance) << "source of length " << c.src.size();
  }
}

TEST(Seq2seqParity, PerturbedWeightsAreDetected) {
  auto w = load_weights(dir + "/tiny.l2lw");
  w.tensors.at("dec.gru.bias_hh_l1").data[3] += 0.5f;  // the n-gate's recurrent bias
  seq2seq net(std::make_shared<const weights>(std::move(w)));
  auto cases = read_cases();
  ASSERT_FALSE(cases.empty());
  std::vector<float> logits(static_cast<std::size_t>(net.config().vocab_out));
  decoder_state st;
  auto src = net.encode(cases[0].src, st);
  float max_diff = 0;
  for (std::size_t t = 0; t < cases[0].tgt.size(); ++t) {
    net.step(src, st, cases[0].tgt[t], logits);
    for (std::size_t v = 0; v < logits.size(); ++v)
      max_diff = std::max(max_diff, std::abs(logits[v] - cases[0].logits[t][v]));
  }
  EXPECT_GT(max_diff, tolerance);
}

// The server answers concurrent requests with the same bits only if a step's result does not
// depend on where its buffers were allocated (Eigen evaluates unaligned heads with scalar code).
// The shipped default model's widths are several SIMD packets, unlike the tiny model's.
TEST(Seq2seqParity, StepsGiveTheSameBitsWhereverTheStateLies) {
  auto members = ensemble_members(load_weights(std::string(L2L_SOURCE_DIR) + "/models/lifted_default.l2lw"));
  std::erase_if(members, [](const auto& m) { return m.meta.count("dec_hidden") == 0; });  // the classifier
  auto widest = std::max_element(members.begin(), members.end(), [](const auto& x, const auto& y) {
    return x.meta_int("dec_hidden") < y.meta_int("dec_hidden");
  });
  seq2seq net(std::make_shared<const weights>(std::move(*widest)));
  const std::vector<std::int32_t> source{3, 7, 11, 5, 2, 9, 4};
  const std::vector<std::int32_t> program{1, 4, 6, 2, 5};
  auto run = [&](decoder_state& st) {
    std::vector<float> all, logits(static_cast<std::size_t>(net.config().vocab_out));
    decoder_state start;
    auto src = net.encode(source, start);
    for (auto token : program) {
      net.step(src, st, token, logits);
      all.insert(all.end(), logits.begin(), logits.end());
    }
    return all;
  };
  decoder_state first;
  net.encode(source, first);
  decoder_state reference_state = first;
  const auto reference = run(reference_state);
  // copies kept alive, between blocks of growing size, so each lies somewhere new
  std::set<std::uintptr_t> offsets;
  std::vector<std::vector<char>> padding;
  std::vector<decoder_state> copies;
  copies.reserve(64);
  for (int k = 1; k < 64 && offsets.size() < 4; ++k) {
    padding.emplace_back(static_cast<std::size_t>(k) * 16);
    decoder_state& copy = copies.emplace_back(first);
    copy.h.reserve(copy.h.size() + static_cast<std::size_t>(k) * 4);  // another block size
    const auto offset = reinterpret_cast<std::uintptr_t>(copy.h.data()) % 64;
    offsets.insert(offset);
    ASSERT_EQ(run(copy), reference) << "state at offset " << offset;
  }
  // Some allocators (AddressSanitizer's) align every block alike; there is nothing to compare.
  if (offsets.size() < 2) GTEST_SKIP() << "the allocator never moved the state";
}

// The files the batch tests run on: the shipped default model and the two-layer tiny fixture.
std::vector<std::string> batch_files() {
  return {std::string(L2L_SOURCE_DIR) + "/models/lifted_default.l2lw", dir + "/tiny.l2lw"};
}

// The last decoding network of a model file (an ensemble's last member).
std::shared_ptr<const weights> last_network(const std::string& file) {
  auto members = ensemble_members(load_weights(file));
  std::erase_if(members, [](const auto& m) { return m.meta.count("dec_hidden") == 0; });
  if (members.empty()) throw std::runtime_error(file + ": no decoding network");
  return std::make_shared<const weights>(std::move(members.back()));
}

// The beam steps its live hypotheses together (step_batch); each one's logits and state must be
// those `step` gives it alone, bit for bit, whatever else is in the batch.
TEST(Seq2seqParity, StepBatchGivesEachHypothesisTheBitsOfStep) {
  for (const std::string& file : batch_files()) {
    seq2seq net(last_network(file));
    const auto V = static_cast<std::size_t>(net.config().vocab_out);
    const std::vector<std::int32_t> source{3, 7, 11, 5, 2, 9, 4};
    decoder_state start;
    const auto src = net.encode(source, start);
    // six hypotheses with different histories
    std::vector<decoder_state> states(6, start);
    std::vector<float> logits(V);
    for (std::size_t i = 0; i < states.size(); ++i)
      for (std::size_t t = 0; t <= i; ++t)
        net.step(src, states[i], static_cast<std::int32_t>((i + 2 * t + 1) % V), logits);
    for (std::size_t n : {1u, 2u, 3u, 4u, 5u, 6u}) {
      const auto count = static_cast<std::ptrdiff_t>(n);
      std::vector<decoder_state> alone(states.begin(), states.begin() + count);
      std::vector<decoder_state> together = alone;
      std::vector<decoder_state*> pointers;
      std::vector<std::int32_t> tokens;
      for (std::size_t i = 0; i < n; ++i) {
        pointers.push_back(&together[i]);
        tokens.push_back(static_cast<std::int32_t>((3 * i + 2) % V));
      }
      std::vector<float> batch(n * V);
      net.step_batch(src, pointers, tokens, batch);
      for (std::size_t i = 0; i < n; ++i) {
        net.step(src, alone[i], tokens[i], logits);
        const auto row = batch.begin() + static_cast<std::ptrdiff_t>(i * V);
        EXPECT_EQ(std::vector<float>(row, row + static_cast<std::ptrdiff_t>(V)), logits)
            << file << ": hypothesis " << i << " of " << n;
        EXPECT_EQ(together[i].h, alone[i].h) << file << ": hypothesis " << i << " of " << n;
      }
    }
    std::vector<float> wrong(V);
    decoder_state* one = &states[0];
    const std::vector<std::int32_t> two_tokens{1, 2};
    EXPECT_THROW(net.step_batch(src, std::span(&one, 1), two_tokens, wrong), std::invalid_argument);
  }
}

// Batched commands' sentences are encoded together (encode_batch); each one's memory and
// decoder start must be those `encode` gives it alone, bit for bit, whatever its length and
// whatever else is in the batch.
TEST(Seq2seqParity, EncodeBatchGivesEachSentenceTheBitsOfEncode) {
  for (const std::string& file : batch_files()) {
    seq2seq net(last_network(file));
    const int V = net.config().vocab_in;
    // lengths that end in every order: shortest in the middle, longest first and last
    std::vector<std::vector<std::int32_t>> sentences;
    for (int length : {9, 3, 1, 12, 5, 7, 12, 2, 4}) {
      std::vector<std::int32_t> s;
      for (int t = 0; t < length; ++t) s.push_back((7 * t + length * 3 + 1) % V);
      sentences.push_back(std::move(s));
    }
    for (std::size_t n : {1u, 2u, 4u, 5u, 9u}) {
      std::vector<std::span<const std::int32_t>> sources(sentences.begin(),
                                                         sentences.begin() + static_cast<std::ptrdiff_t>(n));
      std::vector<decoder_state> starts(n);
      const auto together = net.encode_batch(sources, starts);
      ASSERT_EQ(together.size(), n);
      for (std::size_t i = 0; i < n; ++i) {
        decoder_state start;
        const auto alone = net.encode(sources[i], start);
        EXPECT_EQ(together[i].length, alone.length) << file << ": sentence " << i << " of " << n;
        EXPECT_EQ(together[i].keys, alone.keys) << file << ": sentence " << i << " of " << n;
        EXPECT_EQ(together[i].values, alone.values) << file << ": sentence " << i << " of " << n;
        EXPECT_EQ(starts[i].h, start.h) << file << ": sentence " << i << " of " << n;
      }
    }
    const std::vector<std::int32_t> empty;
    const std::span<const std::int32_t> bad[] = {sentences[0], empty};
    std::vector<decoder_state> two(2);
    EXPECT_THROW(net.encode_batch(bad, two), std::invalid_argument);
    EXPECT_THROW(net.encode_batch(std::span(bad, 1), two), std::invalid_argument);
  }
}

TEST(Weights, RoundTripAndRejectsDamage) {
  weights w;
  w.meta["k"] = "v";
  w.tensors["t"] = tensor{{2, 3}, {1, 2, 3, 4, 5, 6}};
  auto bytes = serialize_weights(w);
  auto back = parse_weights(bytes);
  EXPECT_EQ(back.meta.at("k"), "v");
  EXPECT_EQ(back.tensors.at("t").data, w.tensors.at("t").data);
  std::vector<std::int64_t> shape{2, 3}, wrong{3, 2};
  EXPECT_NO_THROW(back.at("t", shape));
  EXPECT_THROW(back.at("t", wrong), error);
  EXPECT_THROW(parse_weights(bytes.substr(0, bytes.size() - 1)), error);
  auto bad = bytes;
  bad[0] = 'X';
  EXPECT_THROW(parse_weights(bad), error);
  auto future = bytes;
  future[4] = 99;  // format_version
  EXPECT_THROW(parse_weights(future), error);
  EXPECT_THROW(load_weights("/nonexistent/model.l2lw"), error);
}

TEST(Weights, Float16BitsAreTheNearestHalfTiesToEven) {
  EXPECT_EQ(float16_bits(1.0f), 0x3c00);
  EXPECT_EQ(float16_bits(-2.0f), 0xc000);
  EXPECT_EQ(float16_bits(65504.0f), 0x7bff);              // the largest finite half
  EXPECT_EQ(float16_bits(65520.0f), 0x7c00);              // halfway to the next: rounds to inf
  EXPECT_EQ(float16_bits(std::ldexp(1.0f, -14)), 0x0400);  // the least normal
  EXPECT_EQ(float16_bits(std::ldexp(1.0f, -24)), 0x0001);  // the least subnormal
  EXPECT_EQ(float16_bits(std::ldexp(1.0f, -25)), 0x0000);  // halfway to it: ties to even
  EXPECT_EQ(float16_bits(std::ldexp(3.0f, -26)), 0x0001);
  EXPECT_EQ(float16_bits(1.0f + std::ldexp(1.0f, -11)), 0x3c00);      // tie, even below
  EXPECT_EQ(float16_bits(1.0f + std::ldexp(3.0f, -11)), 0x3c02);      // tie, even above
  EXPECT_EQ(float16_bits(-0.0f), 0x8000);
  EXPECT_TRUE(std::isnan(float16_value(float16_bits(std::nanf("")))));
  // every half survives the round trip
  for (std::uint32_t h = 0; h < 0x10000; ++h) {
    const auto bits = static_cast<std::uint16_t>(h);
    if ((bits & 0x7c00) == 0x7c00 && (bits & 0x3ff)) continue;  // NaN payloads
    ASSERT_EQ(float16_bits(float16_value(bits)), bits) << h;
  }
  // oracle: no half lies nearer than the chosen one (neighbours by bit pattern)
  std::uint32_t state = 12345;
  for (int i = 0; i < 200000; ++i) {
    state = state * 1664525u + 1013904223u;
    const float x = std::ldexp(static_cast<float>(state >> 8) / 16777216.0f - 0.5f,
                               static_cast<int>(state % 40) - 28);
    const std::uint16_t h = float16_bits(x);
    const double err = std::abs(static_cast<double>(float16_value(h)) - x);
    for (int d : {-1, 1}) {
      const auto n = static_cast<std::uint16_t>((h & 0x7fff) + d);
      if ((h & 0x7fff) == 0 && d < 0) continue;
      if ((n & 0x7c00) == 0x7c00) continue;
      const double other = std::abs(static_cast<double>(float16_value(static_cast<std::uint16_t>(n | (h & 0x8000)))) - x);
      ASSERT_LE(err, other) << x;
      if (err == other) {
        ASSERT_EQ(h & 1, 0) << x << " is a tie";
      }
    }
  }
}

TEST(Weights, Float16StorageHalvesTheTensorBytes) {
  weights w;
  w.meta["k"] = "v";
  w.tensors["a"] = tensor{{4}, {1.0f, -0.1f, 3.14159f, 1e-6f}};
  w.tensors["b"] = tensor{{2}, {0.1f, 0.2f}};
  const auto full = serialize_weights(w);
  w.tensors["a"].stored_as = tensor_storage::float16;
  const auto half = serialize_weights(w);
  EXPECT_EQ(full.size() - half.size(), 4u * 2u);
  const auto back = parse_weights(half);
  EXPECT_EQ(back.tensors.at("a").stored_as, tensor_storage::float16);
  EXPECT_EQ(back.tensors.at("b").stored_as, tensor_storage::float32);
  EXPECT_EQ(back.tensors.at("b").data, w.tensors.at("b").data);
  for (std::size_t i = 0; i < 4; ++i) {
    const float x = w.tensors.at("a").data[i];
    EXPECT_EQ(back.tensors.at("a").data[i], float16_value(float16_bits(x)));
    EXPECT_NEAR(back.tensors.at("a").data[i], x, std::abs(x) * 1e-3 + 1e-7);
  }
  EXPECT_EQ(serialize_weights(back), half);  // read back, written again: the same bytes
  EXPECT_THROW(parse_weights(half.substr(0, half.size() - 1)), error);
  // tensor "a": name length 1, "a", ndim 1, dimension 4, dtype 1 (float16)
  const std::string header("\x01\0\0\0a\x01\0\0\0\x04\0\0\0\x01\0\0\0", 17);
  auto unknown = half;
  const auto at = unknown.find(header);
  ASSERT_NE(at, std::string::npos);
  unknown[at + 13] = 7;
  EXPECT_THROW(parse_weights(unknown), error);
  w.tensors["a"].data[2] = 70000.0f;
  EXPECT_THROW(serialize_weights(w), error);
  w.tensors["a"].data[2] = std::nanf("");
  EXPECT_THROW(serialize_weights(w), error);
}

TEST(Weights, EnsemblesSplitAndJoin) {
  auto single = [](const std::string& tag, float x) {
    weights w;
    for (const char* k : {"model", "split", "program_vocab"}) w.meta[k] = tag;
    w.tensors["t"] = tensor{{1}, {x}};
    return w;
  };
  std::vector<weights> two;
  two.push_back(single("a", 1));
  two.push_back(single("b", 2));
  weights joined = make_ensemble(std::move(two));
  EXPECT_EQ(joined.meta.at("ensemble"), "2");
  EXPECT_EQ(joined.meta.at("model"), "a");
  EXPECT_EQ(joined.tensors.at("m1.t").data, std::vector<float>{2});
  // an ensemble and a single model together make three members, in order
  std::vector<weights> all = ensemble_members(std::move(joined));
  all.push_back(single("c", 3));
  ASSERT_EQ(all.size(), 3u);
  const weights three = make_ensemble(std::move(all));
  auto back = ensemble_members(weights(three));
  ASSERT_EQ(back.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(back[k].tensors.at("t").data, std::vector<float>{static_cast<float>(k + 1)});
    EXPECT_EQ(back[k].meta.at("split"), std::string(1, static_cast<char>('a' + k)));
  }
  EXPECT_EQ(ensemble_members(single("s", 5)).size(), 1u);
  EXPECT_THROW(make_ensemble({}), error);
  std::vector<weights> nested;
  nested.push_back(three);
  EXPECT_THROW(make_ensemble(std::move(nested)), error);
  weights stray = three;
  stray.tensors["m7.t"] = tensor{{1}, {0}};
  EXPECT_THROW(ensemble_members(std::move(stray)), error);
}

TEST(Seq2seq, RejectsAModelWithAMissingTensor) {
  auto w = load_weights(dir + "/tiny.l2lw");
  w.tensors.erase("attn.weight");
  EXPECT_THROW(seq2seq(std::make_shared<const weights>(std::move(w))), error);
}

}  // namespace
}  // namespace lang2ltl::model
