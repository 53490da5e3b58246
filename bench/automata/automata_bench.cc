// SPDX-License-Identifier: MIT
// Translation of the 48 Lang2LTL templates (total and per formula) and equivalence of
// template-size pairs (median / p99 over pairs, as counters in microseconds).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "lang2ltl/automata/equivalence.hh"
#include "lang2ltl/automata/translate.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/simplify.hh"

namespace {

using lang2ltl::ltl::formula;

// Per-pair timings use the thread's CPU time: the shared build machine is heavily loaded,
// and wall-clock per-pair samples there mostly measure the scheduler.
double cpu_us() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) / 1e3;
}
namespace automata = lang2ltl::automata;

// The 48 (pattern, n) templates of the lifted dataset (ltl_formula column, LBT).
const std::vector<formula>& templates() {
  static const std::vector<formula> v = [] {
    std::vector<formula> out;
    std::ifstream in(std::string(L2L_SHARED_DIR)
                     + "/data/lang2ltl_lifted/symbolic_batch12_noperm.csv");
    std::string line;
    std::getline(in, line);
    std::vector<std::string> seen;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      const std::string key = line.substr(0, line.find(',')) + "|" + line.substr(line.rfind(',') + 1);
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
      seen.push_back(key);
      out.push_back(lang2ltl::ltl::parse_lbt(line.substr(line.rfind(',') + 1)).value);
    }
    return out;
  }();
  return v;
}

void BM_TranslateAllTemplates(benchmark::State& state) {
  const auto& ts = templates();
  std::size_t states = 0;
  for (auto _ : state) {
    for (formula f : ts) {
      auto a = automata::translate(f);
      states += a.num_states();
      benchmark::DoNotOptimize(a);
    }
  }
  state.counters["templates"] = static_cast<double>(ts.size());
  // Seconds per formula (printed with an SI suffix, e.g. 95u = 95 microseconds).
  state.counters["per_formula"] = benchmark::Counter(
      static_cast<double>(state.iterations() * ts.size()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  benchmark::DoNotOptimize(states);
}
BENCHMARK(BM_TranslateAllTemplates)->Unit(benchmark::kMillisecond);

void BM_TranslateTemplate(benchmark::State& state) {
  const formula f = templates().at(static_cast<std::size_t>(state.range(0)));
  std::uint32_t n = 0;
  for (auto _ : state) {
    auto a = automata::translate(f);
    n = a.num_states();
    benchmark::DoNotOptimize(a);
  }
  state.counters["states"] = n;
}
BENCHMARK(BM_TranslateTemplate)->DenseRange(0, 47)->Unit(benchmark::kMicrosecond);

// Template-size pairs: every pair of distinct templates (mostly inequivalent), plus each
// template against equivalent rewritings (NNF of its double negation, simplified form, and
// a commuted conjunction with another template), which need both products.
std::vector<std::pair<formula, formula>> pairs() {
  const auto& ts = templates();
  std::vector<std::pair<formula, formula>> v;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    for (std::size_t j = i + 1; j < ts.size(); j += 5) v.emplace_back(ts[i], ts[j]);
    v.emplace_back(ts[i], lang2ltl::ltl::to_nnf(ts[i]));
    v.emplace_back(ts[i], lang2ltl::ltl::simplify(ts[i]));
    const formula other = ts[(i * 7 + 3) % ts.size()];
    v.emplace_back(formula::And(ts[i], other),
                   lang2ltl::ltl::to_nnf(formula::Not(formula::Or(formula::Not(other),
                                                                  formula::Not(ts[i])))));
  }
  return v;
}

void report(benchmark::State& state, std::vector<double>& us, std::size_t equivalent,
            std::vector<double>& eq_us) {
  std::sort(eq_us.begin(), eq_us.end());
  if (!eq_us.empty()) {
    state.counters["eq_median_us"] = eq_us[eq_us.size() / 2];
    state.counters["eq_p99_us"] = eq_us[std::min(eq_us.size() - 1, eq_us.size() * 99 / 100)];
  }
  std::sort(us.begin(), us.end());
  double sum = 0;
  for (double x : us) sum += x;
  state.counters["pairs"] = static_cast<double>(us.size());
  state.counters["equivalent"] = static_cast<double>(equivalent);
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  state.counters["mean_us"] = sum / static_cast<double>(us.size());
}

// Cold: a fresh checker per pair (the translations are part of the cost).
void BM_EquivalenceCold(benchmark::State& state) {
  const auto ps = pairs();
  std::vector<double> us, eq_us;
  std::size_t equivalent = 0;
  for (auto _ : state) {
    us.clear();
    eq_us.clear();
    equivalent = 0;
    for (const auto& [f, g] : ps) {
      const double t0 = cpu_us();
      automata::language_checker lc;
      const bool eq = lc.are_equivalent(f, g);
      const double t1 = cpu_us();
      equivalent += eq;
      us.push_back(t1 - t0);
      if (eq) eq_us.push_back(t1 - t0);
    }
  }
  report(state, us, equivalent, eq_us);
}
BENCHMARK(BM_EquivalenceCold)->Unit(benchmark::kMillisecond)->Iterations(3);

// Warm: one checker for all pairs, automata cached (the evaluation's steady state).
void BM_EquivalenceWarm(benchmark::State& state) {
  const auto ps = pairs();
  std::vector<double> us, eq_us;
  std::size_t equivalent = 0;
  automata::language_checker lc;
  for (const auto& [f, g] : ps) lc.are_equivalent(f, g);
  for (auto _ : state) {
    us.clear();
    eq_us.clear();
    equivalent = 0;
    for (const auto& [f, g] : ps) {
      const double t0 = cpu_us();
      const bool eq = lc.are_equivalent(f, g);
      const double t1 = cpu_us();
      equivalent += eq;
      us.push_back(t1 - t0);
      if (eq) eq_us.push_back(t1 - t0);
    }
  }
  report(state, us, equivalent, eq_us);
}
BENCHMARK(BM_EquivalenceWarm)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
