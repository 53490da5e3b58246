// SPDX-License-Identifier: MIT
#include "lang2ltl/automata/equivalence.hh"

#include <algorithm>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/ltl/evaluate.hh"

namespace lang2ltl::automata {

using ltl::formula;

namespace {

std::uint64_t splitmix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::vector<formula> union_props(formula f, formula g) {
  std::vector<formula> v(f.atomic_propositions().begin(), f.atomic_propositions().end());
  for (formula p : g.atomic_propositions()) {
    if (std::find(v.begin(), v.end(), p) == v.end()) v.push_back(p);
  }
  std::sort(v.begin(), v.end(), [](formula a, formula b) { return a.ap_name() < b.ap_name(); });
  return v;
}

// Same propositions, acceptance sets, initial state and edge lists: same language.
bool identical(const tgba& a, const tgba& b) {
  if (a.num_states() != b.num_states() || a.initial() != b.initial()
      || a.num_acceptance_sets() != b.num_acceptance_sets()
      || !std::equal(a.aps().begin(), a.aps().end(), b.aps().begin(), b.aps().end())) {
    return false;
  }
  for (std::uint32_t q = 0; q < a.num_states(); ++q) {
    const auto x = a.out(q), y = b.out(q);
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (x[i].dst != y[i].dst || x[i].marks != y[i].marks || !(x[i].label == y[i].label)) {
        return false;
      }
    }
  }
  return true;
}

std::vector<formula> valuation_of(letter l, std::span<const formula> aps) {
  std::vector<formula> v;
  for (std::size_t i = 0; i < aps.size(); ++i) {
    if (l >> i & 1) v.push_back(aps[i]);
  }
  return v;
}

// The same infinite word, written shorter: the cycle's primitive root, and the prefix's
// tail folded into the cycle.
void shorten(counterexample& w) {
  const std::size_t n = w.cycle.size();
  for (std::size_t p = 1; p < n; ++p) {
    if (n % p) continue;
    bool periodic = true;
    for (std::size_t i = p; i < n && periodic; ++i) periodic = w.cycle[i] == w.cycle[i - p];
    if (periodic) {
      w.cycle.resize(p);
      break;
    }
  }
  while (!w.prefix.empty() && w.prefix.back() == w.cycle.back()) {
    std::rotate(w.cycle.rbegin(), w.cycle.rbegin() + 1, w.cycle.rend());
    w.prefix.pop_back();
  }
}

}  // namespace

std::string to_string(const counterexample& w, std::span<const formula> props) {
  auto position = [&](const std::vector<formula>& v) {
    if (props.empty()) return std::string("1");
    std::string s;
    for (formula p : props) {
      if (!s.empty()) s += '&';
      if (std::find(v.begin(), v.end(), p) == v.end()) s += '!';
      s += p.ap_name();
    }
    return s;
  };
  std::string out;
  for (const auto& v : w.prefix) out += position(v) + ";";
  out += "cycle{";
  for (std::size_t i = 0; i < w.cycle.size(); ++i) {
    if (i) out += ';';
    out += position(w.cycle[i]);
  }
  out += "}";
  return out;
}

language_checker::language_checker(checker_options options)
    : options_(std::move(options)), rng_(options_.seed) {}

const tgba& language_checker::automaton(formula f) {
  auto it = cache_.find(f.id());
  if (it == cache_.end()) {
    it = cache_.emplace(f.id(), std::make_shared<const tgba>(translate(f, options_.translation)))
             .first;
  }
  return *it->second;
}

bool language_checker::is_satisfiable(formula f) {
  if (f.is_tt()) return true;
  if (f.is_ff()) return false;
  return !is_empty(automaton(f));
}

bool language_checker::implies(formula f, formula g) {
  if (f == g || f.is_ff() || g.is_tt()) return true;
  return !intersects(automaton(f), automaton(formula::Not(g)));
}

bool language_checker::are_equivalent(formula f, formula g) { return !difference(f, g); }

std::optional<counterexample> language_checker::lasso_filter(formula f, formula g) {
  if (options_.random_lassos == 0) return std::nullopt;
  const std::vector<formula> props = union_props(f, g);
  for (unsigned n = 0; n < options_.random_lassos; ++n) {
    counterexample w;
    const std::uint64_t r = splitmix(rng_);
    const std::size_t plen = r % 3, clen = 1 + (r >> 8) % 3;
    auto draw = [&]() {
      const std::uint64_t bits = splitmix(rng_);
      std::vector<formula> v;
      for (std::size_t i = 0; i < props.size(); ++i) {
        if (bits >> i & 1) v.push_back(props[i]);
      }
      return v;
    };
    for (std::size_t i = 0; i < plen; ++i) w.prefix.push_back(draw());
    for (std::size_t i = 0; i < clen; ++i) w.cycle.push_back(draw());
    const bool in_f = ltl::holds(f, w.prefix, w.cycle);
    const bool in_g = ltl::holds(g, w.prefix, w.cycle);
    if (in_f != in_g) {
      w.in_first = in_f;
      shorten(w);
      return w;
    }
  }
  return std::nullopt;
}

std::optional<counterexample> language_checker::product_witness(formula f, formula g,
                                                                bool in_first) {
  const tgba& a = automaton(f);
  const tgba& b = automaton(formula::Not(g));
  auto run = intersection_run(a, b);
  if (!run) return std::nullopt;
  const std::vector<formula> aps = product_aps(a, b);
  counterexample w;
  w.in_first = in_first;
  for (letter l : run->prefix) w.prefix.push_back(valuation_of(l, aps));
  for (letter l : run->cycle) w.cycle.push_back(valuation_of(l, aps));
  shorten(w);
  return w;
}

const tgba* language_checker::small_automaton(formula f) {
  if (auto it = cache_.find(f.id()); it != cache_.end()) return it->second.get();
  if (too_large_.count(f.id())) return nullptr;
  translate_options o = options_.translation;
  if (o.max_states <= options_.first_round_states) return &automaton(f);
  o.max_states = options_.first_round_states;
  try {
    // Within the smaller bound the translation is the one automaton() would make.
    auto a = std::make_shared<const tgba>(translate(f, o));
    return cache_.emplace(f.id(), std::move(a)).first->second.get();
  } catch (const error& e) {
    if (e.which() != error::kind::limit) throw;
    too_large_.insert(f.id());
    return nullptr;
  }
}

std::optional<counterexample> language_checker::difference(formula f, formula g) {
  if (f == g) return std::nullopt;
  if (auto w = lasso_filter(f, g)) return w;
  bool f_in_g_done = false, g_in_f_done = false;
  if (options_.first_round_states > 0) {
    const tgba* af = small_automaton(f);
    const tgba* ag = small_automaton(g);
    if (af && ag && identical(*af, *ag)) return std::nullopt;
    if (af && small_automaton(formula::Not(g))) {
      if (auto w = product_witness(f, g, true)) return w;
      f_in_g_done = true;
    }
    if (ag && small_automaton(formula::Not(f))) {
      if (auto w = product_witness(g, f, false)) return w;
      g_in_f_done = true;
    }
  } else if (identical(automaton(f), automaton(g))) {
    return std::nullopt;
  }
  if (!f_in_g_done) {
    if (auto w = product_witness(f, g, true)) return w;
  }
  if (!g_in_f_done) return product_witness(g, f, false);
  return std::nullopt;
}

}  // namespace lang2ltl::automata
