// SPDX-License-Identifier: MIT
// The lifted translator's speed: model load, one command on one core (with p50 / p99 over the
// utt_0.2_0 test commands as counters; also the same commands as people typed them, with their
// punctuation, read whole or also clause by clause), and batch throughput on 2 threads.
//   bench_nlp --benchmark_filter=Lifted
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>

#include "lang2ltl/data/lifted_dataset.hh"
#include "lang2ltl/data/splits.hh"
#include "lang2ltl/nlp/lifted_translator.hh"

namespace {

using namespace lang2ltl;

const std::string model_path = std::string(L2L_SOURCE_DIR) + "/models/lifted_default.l2lw";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string lifted_dir = std::string(L2L_SHARED_DIR) + "/data/lang2ltl_lifted";

std::vector<data::split_row> test_rows() {
  return data::parse_split_tsv(data::gunzip(slurp(lifted_dir + "/splits/utt_0.2_0.test.tsv.gz"))).value;
}

std::vector<std::string> commands() {
  std::vector<std::string> out;
  for (const auto& r : test_rows()) out.push_back(r.utterance);
  return out;
}

// The same commands with the punctuation people typed (symbolic_batch12_noperm_pun.csv).
std::vector<std::string> typed_commands() {
  const auto pun = data::parse_lifted_csv(slurp(lifted_dir + "/symbolic_batch12_noperm_pun.csv")).value;
  std::vector<std::string> out;
  for (const auto& r : test_rows())
    out.push_back(data::permuted_utterance(pun.at(static_cast<std::size_t>(r.csv_row)), r));
  return out;
}

void BM_LiftedLoad(benchmark::State& state) {
  for (auto _ : state) {
    auto t = nlp::load_lifted_translator(model_path);
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(BM_LiftedLoad)->Unit(benchmark::kMillisecond);

// One command per iteration, taking every `stride`-th (mod size); p50 / p99 as counters.
void time_each_command(benchmark::State& state, const nlp::lifted_translator& t,
                       const std::vector<std::string>& cmds, const nlp::decode_options& opt,
                       std::size_t stride) {
  std::vector<double> us;
  std::size_t i = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    auto r = t.translate(cmds[(i++ * stride) % cmds.size()], opt);
    benchmark::DoNotOptimize(r);
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(us.begin(), us.end());
  state.counters["p50_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
}

void BM_LiftedOneCommand(benchmark::State& state) {
  const auto t = nlp::load_lifted_translator(model_path);
  time_each_command(state, t, commands(), {.beam = static_cast<int>(state.range(0))}, 1);
}
BENCHMARK(BM_LiftedOneCommand)->Arg(1)->Arg(4)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

// Beam 4; arg 1: the default clause margin (clause by clause where there are clauses), 0: whole.
// A prime stride, so that a short run still samples every pattern (the rows are by pattern).
void BM_LiftedOneTypedCommand(benchmark::State& state) {
  const auto t = nlp::load_lifted_translator(model_path);
  nlp::decode_options opt;
  if (state.range(0) == 0) opt.clause_margin = 0;
  time_each_command(state, t, typed_commands(), opt, 7919);
}
BENCHMARK(BM_LiftedOneTypedCommand)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

void BM_LiftedBatch(benchmark::State& state) {
  auto t = nlp::load_lifted_translator(model_path);
  auto all = commands();
  std::vector<std::string> cmds(all.begin(), all.begin() + std::min<std::size_t>(2000, all.size()));
  for (auto _ : state) {
    auto r = t.translate_batch(cmds, static_cast<unsigned>(state.range(0)));
    benchmark::DoNotOptimize(r);
  }
  state.counters["commands_per_s"] = benchmark::Counter(
      static_cast<double>(cmds.size() * state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LiftedBatch)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
