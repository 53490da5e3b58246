// SPDX-License-Identifier: MIT
// Planning on generated grid maps of 10^2 .. 10^5 nodes: a 5-proposition visit formula, a
// patrol, and a sequence, under entering semantics (the default) and raw steps.
#include <benchmark/benchmark.h>

#include "lang2ltl/automata/translate.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/maps/generate.hh"
#include "lang2ltl/planning/plan.hh"

namespace {

using namespace lang2ltl;

const char* const formulas[] = {
    "F a & F b & F c & F d & F h",              // visit, 5 propositions
    "G F a & G F b & G F c & G F d & G F h",    // patrolling, 5 propositions
    "F (a & F (b & F (c & F (d & F h))))",      // sequenced visit, 5 propositions
    "F a & F b & F c & F d & G !h",             // visit with global avoidance
};

maps::semantic_map grid(std::int64_t nodes) {
  std::uint32_t side = 1;
  while (std::int64_t{side} * side < nodes) ++side;
  return maps::make_grid_map({.width = side, .height = side, .seed = 42});
}

void BM_plan(benchmark::State& state, int which, planning::step_semantics steps) {
  const auto m = grid(state.range(0));
  const auto f = ltl::parse_formula(formulas[which]).value;
  planning::plan_result r;
  for (auto _ : state) {
    r = planning::plan(m, f, {.steps = steps});
    benchmark::DoNotOptimize(r);
  }
  state.counters["nodes"] = m.graph().num_nodes();
  state.counters["steps"] = static_cast<double>(r.steps());
  state.counters["optimal"] = r.optimal;
  state.counters["product_states"] = static_cast<double>(r.stats.product_states);
  state.counters["cycle_work"] = static_cast<double>(r.stats.cycle_work);
}

void BM_search_only(benchmark::State& state, int which) {
  const auto m = grid(state.range(0));
  const auto a = automata::translate(ltl::parse_formula(formulas[which]).value);
  planning::search_result r;
  for (auto _ : state) {
    r = planning::find_shortest_lasso(m, a);
    benchmark::DoNotOptimize(r);
  }
  state.counters["steps"] = r.walk ? static_cast<double>(r.walk->steps()) : 0;
  state.counters["automaton_states"] = a.num_states();
}

void sizes(benchmark::internal::Benchmark* b) {
  for (std::int64_t n : {100, 1000, 10000, 100000}) b->Arg(n);
  b->Unit(benchmark::kMillisecond);
}

BENCHMARK_CAPTURE(BM_plan, visit5_entering, 0, planning::step_semantics::entering)->Apply(sizes);
BENCHMARK_CAPTURE(BM_plan, visit5_raw, 0, planning::step_semantics::raw)->Apply(sizes);
BENCHMARK_CAPTURE(BM_plan, patrol5_entering, 1, planning::step_semantics::entering)->Apply(sizes);
BENCHMARK_CAPTURE(BM_plan, sequence5_entering, 2, planning::step_semantics::entering)->Apply(sizes);
BENCHMARK_CAPTURE(BM_plan, visit4_avoid1_entering, 3, planning::step_semantics::entering)->Apply(sizes);
BENCHMARK_CAPTURE(BM_search_only, visit5, 0)->Apply(sizes);

}  // namespace
