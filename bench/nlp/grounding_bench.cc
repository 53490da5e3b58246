// SPDX-License-Identifier: MIT
// Grounding speed: RER + map check + REG for one command on a 100-landmark map, and indexing
// a 1,000-landmark map (landmarks drawn from the shared city databases, keys made unique).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "lang2ltl/nlp/reg.hh"
#include "lang2ltl/nlp/rer.hh"
#include "lang2ltl/nlp/rer_corpus.hh"

namespace {

using namespace lang2ltl;

const nlp::reg::resources& res() {
  static const auto r = nlp::reg::load_resources(std::string(L2L_SOURCE_DIR) + "/.cache/lexicon");
  return r;
}

maps::semantic_map city_map(std::size_t n) {
  static const auto dbs = nlp::rer::load_databases(std::string(L2L_SHARED_DIR) + "/data/osm_landmarks");
  maps::semantic_map m("bench");
  for (std::size_t round = 0; m.num_landmarks() < n; ++round)
    for (const auto& d : dbs)
      for (const auto& l : d.map.landmarks()) {
        if (m.num_landmarks() >= n) break;
        std::string key = round == 0 ? l.key : l.key + " " + std::to_string(round);
        if (!m.find_landmark(key)) m.add_landmark(key, l.attributes);
      }
  return m;
}

void BM_ground_command_100(benchmark::State& state) {
  static const auto tagger = nlp::rer::load_tagger(std::string(L2L_SOURCE_DIR) + "/models/rer/tagger.bin");
  auto m = city_map(100);
  nlp::reg::grounder g(m, res());
  const std::string cmd =
      "go to Panera Bread, then the Chinese restaurant on Washington Street, and never visit "
      "Wilbur Theatre until you reach the bank";
  for (auto _ : state) {
    auto spans = tagger.find(cmd);
    nlp::reg::cross_check(cmd, spans, g);
    std::size_t n = 0;
    for (const auto& s : spans)
      if (s.kind == nlp::rer::span_kind::expression) n += g.ground(s).best.score > 0;
    benchmark::DoNotOptimize(n);
  }
}
BENCHMARK(BM_ground_command_100)->Unit(benchmark::kMillisecond);

void BM_index_map_1000(benchmark::State& state) {
  auto m = city_map(1000);
  for (auto _ : state) {
    nlp::reg::grounder g(m, res());
    benchmark::DoNotOptimize(g.num_landmarks());
  }
}
BENCHMARK(BM_index_map_1000)->Unit(benchmark::kMillisecond);

void BM_tagger_find(benchmark::State& state) {
  static const auto tagger = nlp::rer::load_tagger(std::string(L2L_SOURCE_DIR) + "/models/rer/tagger.bin");
  const std::string cmd = "visit Dunkin' Donuts, 7-Eleven and Seoul Tofu House & Korean BBQ exactly twice";
  for (auto _ : state) benchmark::DoNotOptimize(tagger.find(cmd));
}
BENCHMARK(BM_tagger_find)->Unit(benchmark::kMicrosecond);

}  // namespace
