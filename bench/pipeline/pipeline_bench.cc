// SPDX-License-Identifier: MIT
// End-to-end speed of the pipeline on one core: a whole command (RER, map check, REG, lifting,
// lifted translation, grounding, pattern recognition, read-back) on a map of 100 landmarks
// already loaded, and preparing (loading + indexing) a map of 1,000 landmarks from its JSON.
// Run with --benchmark_repetitions=20 --benchmark_report_aggregates_only=true for the median.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "lang2ltl/data/grounded.hh"

#include "lang2ltl/maps/parse.hh"
#include "lang2ltl/nlp/rer_corpus.hh"
#include "lang2ltl/pipeline/pipeline.hh"

namespace {

using namespace lang2ltl;

std::shared_ptr<const pipeline::components> parts() {
  static auto p = std::make_shared<const pipeline::components>(
      pipeline::load_components(pipeline::default_component_paths(L2L_SOURCE_DIR)));
  return p;
}

/// A landmark database of `n` landmarks from the shared cities, as JSON text (keys made unique).
std::string city_database_json(std::size_t n) {
  static const auto dbs =
      nlp::rer::load_databases(std::string(L2L_SHARED_DIR) + "/data/osm_landmarks");
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t round = 0; j.size() < n; ++round)
    for (const auto& d : dbs)
      for (const auto& l : d.map.landmarks()) {
        if (j.size() >= n) break;
        std::string key = round == 0 ? l.key : l.key + " " + std::to_string(round);
        if (j.contains(key)) continue;
        nlohmann::json attrs = nlohmann::json::object();
        for (const auto& [k, v] : l.attributes) attrs[k] = v;
        j[key] = attrs;
      }
  return j.dump();
}

pipeline::prepared_map prepare(const std::string& json) {
  auto m = maps::parse_semantic_map(json);
  return pipeline::prepared_map(std::move(m.value), parts()->grounding);
}

void BM_translate_command_100(benchmark::State& state) {
  const auto map = prepare(city_database_json(100));
  const pipeline::pipeline p(parts());
  const std::string names[] = {map.map().landmarks()[3].key, map.map().landmarks()[40].key,
                               map.map().landmarks()[77].key};
  const std::string cmd = "go to " + names[0] + ", then visit " + names[1] +
                          " twice, and always avoid " + names[2];
  for (auto _ : state) {
    auto t = p.translate(cmd, &map);
    benchmark::DoNotOptimize(t.formula);
  }
  state.SetLabel(cmd);
}
BENCHMARK(BM_translate_command_100)->Unit(benchmark::kMillisecond);

void BM_translate_short_command_100(benchmark::State& state) {
  const auto map = prepare(city_database_json(100));
  const pipeline::pipeline p(parts());
  const std::string cmd = "visit " + map.map().landmarks()[10].key;
  for (auto _ : state) benchmark::DoNotOptimize(p.translate(cmd, &map).formula);
}
BENCHMARK(BM_translate_short_command_100)->Unit(benchmark::kMillisecond);

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

/// Per-command latency over 500 generated commands (the held-out evaluation sentences of the
/// CSV grounded in the 100-landmark map): counters p50/p99 of thread CPU time and wall time.
/// Argument 1: the default options; 0: without the check for a close other reading
/// (unsure_margin 0), to show what that check costs.
void BM_translate_generated_100(benchmark::State& state) {
  const auto map = prepare(city_database_json(100));
  pipeline::pipeline_options options;
  if (state.range(0) == 0) options.unsure_margin = 0;
  const pipeline::pipeline p(parts(), options);
  const auto lifted = nlp::rer::load_lifted_split(
      std::string(L2L_SHARED_DIR) + "/data/lang2ltl_lifted/symbolic_batch12_noperm_pun.csv");
  data::grounded_generator gen(map.map().landmarks(), {.seed = 7});
  std::vector<std::string> cmds;
  for (int pass = 0; cmds.size() < 500; ++pass)
    for (const auto& e : lifted.eval)
      if (auto g = gen.ground(e); g && cmds.size() < 500) cmds.push_back(g->rec.text);
  std::vector<double> cpu, wall;
  for (auto _ : state) {
    cpu.clear();
    wall.clear();
    for (const auto& c : cmds) {
      const double c0 = thread_cpu_ms();
      const auto w0 = std::chrono::steady_clock::now();
      auto t = p.translate(c, &map);
      benchmark::DoNotOptimize(t.formula);
      wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count());
      cpu.push_back(thread_cpu_ms() - c0);
    }
  }
  auto pct = [](std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  };
  state.counters["cpu_p50_ms"] = pct(cpu, 0.5);
  state.counters["cpu_p99_ms"] = pct(cpu, 0.99);
  state.counters["wall_p50_ms"] = pct(wall, 0.5);
  state.counters["wall_p99_ms"] = pct(wall, 0.99);
  state.counters["commands"] = static_cast<double>(cmds.size());
}
BENCHMARK(BM_translate_generated_100)->Unit(benchmark::kMillisecond)->Iterations(2)->Arg(1)->Arg(0);

void BM_prepare_map_1000(benchmark::State& state) {
  const std::string json = city_database_json(1000);
  for (auto _ : state) {
    auto map = prepare(json);
    benchmark::DoNotOptimize(map.grounder().num_landmarks());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * json.size()));
}
BENCHMARK(BM_prepare_map_1000)->Unit(benchmark::kMillisecond);

}  // namespace
