// SPDX-License-Identifier: MIT
// Parse and print throughput (formulas per second) on the 47 distinct formulas of the lifted
// dataset (symbolic_batch12_noperm.csv, column ltl_formula, read from L2L_SHARED_DIR).
#include <benchmark/benchmark.h>

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/print.hh"

namespace {

using namespace lang2ltl::ltl;

// The last field of each data row (formulas contain no comma; utterances may be quoted).
const std::vector<std::string>& dataset_formulas() {
  static const std::vector<std::string> all = [] {
    const std::string path =
        std::string(L2L_SHARED_DIR) + "/data/lang2ltl_lifted/symbolic_batch12_noperm.csv";
    std::ifstream in(path);
    if (!in)
      throw std::runtime_error("cannot open " + path);
    std::string line;
    std::getline(in, line);  // header: pattern_type,props,utterance,ltl_formula
    std::set<std::string> distinct;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r')
        line.pop_back();
      const auto comma = line.rfind(',');
      if (comma != std::string::npos)
        distinct.insert(line.substr(comma + 1));
    }
    return std::vector<std::string>(distinct.begin(), distinct.end());
  }();
  return all;
}

std::vector<formula> parsed_formulas() {
  std::vector<formula> out;
  for (const auto& s : dataset_formulas()) {
    auto r = parse_lbt(s);
    if (!r.ok())
      throw std::runtime_error("does not parse: " + s);
    out.push_back(r.value);
  }
  return out;
}

std::vector<std::string> infix_texts() {
  std::vector<std::string> out;
  for (const auto& f : parsed_formulas()) out.push_back(to_infix(f));
  return out;
}

template <class Fn>
void over_texts(benchmark::State& state, const std::vector<std::string>& texts, Fn fn) {
  std::size_t n = 0;
  for (auto _ : state) {
    for (const auto& t : texts) {
      auto r = fn(t);
      benchmark::DoNotOptimize(r);
    }
    n += texts.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
  state.counters["formulas"] = static_cast<double>(texts.size());
}

void BM_parse_lbt(benchmark::State& state) {
  over_texts(state, dataset_formulas(), [](const std::string& t) { return parse_lbt(t); });
}

void BM_parse_infix(benchmark::State& state) {
  const auto texts = infix_texts();
  over_texts(state, texts, [](const std::string& t) { return parse_infix(t); });
}

// Spot's dispatch on the dataset's LBT texts: infix is tried (and fails) first.
void BM_parse_formula_dispatch(benchmark::State& state) {
  over_texts(state, dataset_formulas(), [](const std::string& t) { return parse_formula(t); });
}

template <class Fn>
void over_formulas(benchmark::State& state, Fn fn) {
  const auto fs = parsed_formulas();
  std::size_t n = 0, bytes = 0;
  for (auto _ : state) {
    for (const auto& f : fs) {
      std::string s = fn(f);
      bytes += s.size();
      benchmark::DoNotOptimize(s);
    }
    n += fs.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}

void BM_print_lbt(benchmark::State& state) {
  over_formulas(state, [](formula f) { return to_lbt(f); });
}

void BM_print_infix(benchmark::State& state) {
  over_formulas(state, [](formula f) { return to_infix(f); });
}

BENCHMARK(BM_parse_lbt);
BENCHMARK(BM_parse_infix);
BENCHMARK(BM_parse_formula_dispatch);
BENCHMARK(BM_print_lbt);
BENCHMARK(BM_print_infix);

}  // namespace
