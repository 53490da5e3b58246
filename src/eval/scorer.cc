// SPDX-License-Identifier: MIT
#include "lang2ltl/eval/scorer.hh"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <future>
#include <thread>
#include <unordered_map>

#include "backend.hh"
#include "lang2ltl/core/error.hh"

namespace lang2ltl::eval {

namespace {

struct string_hash {
  using is_transparent = void;

  std::size_t operator()(std::string_view s) const noexcept {
    return std::hash<std::string_view>{}(s);
  }
};

std::uint64_t pair_key(ltl::formula p, ltl::formula g) noexcept {
  return (std::uint64_t{p.id()} << 32) | g.id();
}

// A decided pair, as stored in the memo.
enum : char { not_equivalent = 0, same_language = 1, undecided = 2 };

char outcome(std::optional<bool> v) noexcept {
  return !v ? undecided : *v ? same_language : not_equivalent;
}

}  // namespace

struct scorer::impl {
  scorer_options options;
  std::unordered_map<std::string, std::optional<ltl::formula>, string_hash, std::equal_to<>> parses;
  std::unordered_map<std::uint64_t, char> verdicts;  // pair_key -> outcome
  std::vector<std::unique_ptr<detail::equivalence_oracle>> oracles;

  unsigned num_threads() const {
    unsigned n = options.threads;
    if (n == 0)
      n = std::max(1u, std::thread::hardware_concurrency());
    return n;
  }

  std::optional<ltl::formula> read(std::string_view text) {
    if (auto it = parses.find(text); it != parses.end())
      return it->second;
    auto p = detail::read_formula(text);
    std::optional<ltl::formula> f;
    if (p.ok())
      f = p.value;
    parses.emplace(std::string(text), f);
    return f;
  }

  // Decides every pair of `todo`, writing 0/1 into `out`; threads share an atomic cursor.
  void decide(const std::vector<std::pair<ltl::formula, ltl::formula>>& todo,
              std::vector<char>& out, const progress_fn& progress) {
    const std::size_t total = todo.size();
    out.assign(total, 0);
    if (total == 0)
      return;
    const unsigned n = std::min<std::size_t>(num_threads(), total);
    while (oracles.size() < n) oracles.push_back(std::make_unique<detail::equivalence_oracle>());
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> done{0};
    auto work = [&](detail::equivalence_oracle& oracle) {
      for (;;) {
        std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
        if (i >= total)
          return;
        out[i] = outcome(oracle.are_equivalent(todo[i].first, todo[i].second));
        done.fetch_add(1, std::memory_order_relaxed);
      }
    };
    if (n == 1) {
      // Inline, reporting progress every so often.
      auto& oracle = *oracles[0];
      for (std::size_t i = 0; i < total; ++i) {
        out[i] = outcome(oracle.are_equivalent(todo[i].first, todo[i].second));
        if (progress && (i % 64 == 0 || i + 1 == total))
          progress(i + 1, total);
      }
      return;
    }
    std::vector<std::future<void>> workers;
    workers.reserve(n);
    for (unsigned w = 0; w < n; ++w) {
      workers.push_back(std::async(std::launch::async, work, std::ref(*oracles[w])));
    }
    for (auto& w : workers) {
      while (w.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready) {
        if (progress)
          progress(done.load(std::memory_order_relaxed), total);
      }
    }
    std::exception_ptr first;
    for (auto& w : workers) {
      try {
        w.get();
      } catch (...) {
        if (!first)
          first = std::current_exception();
      }
    }
    if (first)
      std::rethrow_exception(first);
    if (progress)
      progress(total, total);
  }
};

scorer::scorer(scorer_options options) : impl_(std::make_unique<impl>()) {
  impl_->options = options;
}

scorer::~scorer() = default;

std::size_t scorer::num_memoized_verdicts() const noexcept {
  return impl_->verdicts.size();
}

std::optional<ltl::formula> scorer::read(std::string_view text) {
  return impl_->read(text);
}

bool scorer::equivalent(ltl::formula predicted, ltl::formula gold) {
  const auto key = pair_key(predicted, gold);
  if (auto it = impl_->verdicts.find(key); it != impl_->verdicts.end())
    return it->second == same_language;
  if (impl_->oracles.empty()) {
    impl_->oracles.push_back(std::make_unique<detail::equivalence_oracle>());
  }
  const char v = outcome(impl_->oracles[0]->are_equivalent(predicted, gold));
  impl_->verdicts.emplace(key, v);
  return v == same_language;
}

std::vector<verdict> scorer::score(std::span<const scoring_pair> pairs,
                                   const progress_fn& progress) {
  std::vector<verdict> out(pairs.size());
  std::vector<std::pair<ltl::formula, ltl::formula>> todo;
  std::unordered_map<std::uint64_t, std::size_t> pending;  // key -> index in todo
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    auto gold = impl_->read(pairs[i].gold);
    if (!gold) {
      auto why = detail::read_formula(pairs[i].gold);
      report_input_error("gold formula does not parse: \"" + std::string(pairs[i].gold)
                         + "\": " + why.message());
    }
    out[i].gold = *gold;
    out[i].predicted = impl_->read(pairs[i].prediction);
    out[i].parsed = out[i].predicted.has_value();
    if (!out[i].parsed)
      continue;
    auto key = pair_key(*out[i].predicted, *gold);
    if (impl_->verdicts.count(key) || pending.count(key))
      continue;
    pending.emplace(key, todo.size());
    todo.emplace_back(*out[i].predicted, *gold);
  }
  std::vector<char> decided;
  impl_->decide(todo, decided, progress);
  for (std::size_t k = 0; k < todo.size(); ++k) {
    impl_->verdicts.emplace(pair_key(todo[k].first, todo[k].second), decided[k]);
  }
  for (auto& v : out) {
    if (!v.parsed)
      continue;
    const char o = impl_->verdicts.at(pair_key(*v.predicted, v.gold));
    v.correct = o == same_language;
    v.undecided = o == undecided;
  }
  return out;
}

}  // namespace lang2ltl::eval
