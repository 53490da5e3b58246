// SPDX-License-Identifier: MIT
// Random formulas (randltl-style tree sizes and priorities) and random lassos. The PRNG is
// splitmix64 with a rejection-sampled bounded draw, so sequences do not depend on the
// standard library's distributions.
#include "lang2ltl/ltl/random.hh"

#include <stdexcept>
#include <utility>

namespace lang2ltl::ltl {
namespace {

std::uint64_t splitmix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint64_t bounded(std::uint64_t& state, std::uint64_t bound) {
  if (bound <= 1)
    return 0;
  // Rejection sampling: unbiased and platform-independent.
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % bound);
  for (;;) {
    const std::uint64_t r = splitmix(state);
    if (r < limit)
      return r % bound;
  }
}

struct choice {
  op kind;
  unsigned weight;
};

}  // namespace

random_formula_generator::random_formula_generator(random_formula_options options)
    : options_(std::move(options)), state_(options_.seed) {
  if (options_.propositions.empty()) {
    throw std::invalid_argument("random_formula_generator: no propositions");
  }
  if (options_.min_size == 0 || options_.min_size > options_.max_size) {
    throw std::invalid_argument("random_formula_generator: bad size range");
  }
  const auto& w = options_.weights;
  if (w.ap + w.tt + w.ff == 0) {
    throw std::invalid_argument("random_formula_generator: no leaf has a positive weight");
  }
  const unsigned unary = w.Not + w.X + w.F + w.G;
  const unsigned binary = w.And + w.Or + w.Xor + w.Implies + w.Equiv + w.U + w.R + w.W + w.M;
  if (options_.max_size >= 2 && unary == 0 && (binary == 0 || options_.min_size <= 2)) {
    throw std::invalid_argument("random_formula_generator: no operator for some tree size");
  }
  for (const auto& name : options_.propositions) aps_.push_back(formula::ap(name));
}

std::uint64_t random_formula_generator::draw(std::uint64_t bound) {
  return bounded(state_, bound);
}

formula random_formula_generator::next() {
  const std::size_t span = options_.max_size - options_.min_size + 1;
  return next_of_size(options_.min_size + static_cast<std::size_t>(draw(span)));
}

formula random_formula_generator::next_of_size(std::size_t size) {
  const auto& w = options_.weights;
  if (size <= 1) {
    const std::uint64_t r = draw(w.ap + w.tt + w.ff);
    if (r < w.ap)
      return aps_[draw(aps_.size())];
    return r < w.ap + w.tt ? formula::tt() : formula::ff();
  }
  std::vector<choice> cs{{op::Not, w.Not}, {op::X, w.X}, {op::F, w.F}, {op::G, w.G}};
  if (size >= 3) {
    cs.insert(cs.end(), {{op::And, w.And},
                         {op::Or, w.Or},
                         {op::Xor, w.Xor},
                         {op::Implies, w.Implies},
                         {op::Equiv, w.Equiv},
                         {op::U, w.U},
                         {op::R, w.R},
                         {op::W, w.W},
                         {op::M, w.M}});
  }
  std::uint64_t total = 0;
  for (const auto& c : cs) total += c.weight;
  if (total == 0)
    return next_of_size(1);  // only binary operators and size 2: a leaf
  std::uint64_t r = draw(total);
  op k = op::Not;
  for (const auto& c : cs) {
    if (r < c.weight) {
      k = c.kind;
      break;
    }
    r -= c.weight;
  }
  switch (k) {
    case op::Not:
    case op::X:
    case op::F:
    case op::G:
      return formula::make(k, {next_of_size(size - 1)});
    default: {
      const std::size_t left = 1 + static_cast<std::size_t>(draw(size - 2));  // 1 .. size-2
      formula a = next_of_size(left);
      formula b = next_of_size(size - 1 - left);
      return formula::make(k, {a, b});
    }
  }
}

random_lasso_generator::random_lasso_generator(random_lasso_options options)
    : options_(std::move(options)), state_(options_.seed ^ 0x5DEECE66Dull) {
  if (options_.min_cycle == 0 || options_.min_cycle > options_.max_cycle) {
    throw std::invalid_argument("random_lasso_generator: bad cycle length range");
  }
  for (const auto& p : options_.propositions) {
    if (!p.is_ap())
      throw std::invalid_argument("random_lasso_generator: not a proposition");
  }
}

std::uint64_t random_lasso_generator::draw(std::uint64_t bound) {
  return bounded(state_, bound);
}

lasso random_lasso_generator::next() {
  lasso out;
  const std::size_t np = static_cast<std::size_t>(draw(options_.max_prefix + 1));
  const std::size_t nc =
      options_.min_cycle
      + static_cast<std::size_t>(draw(options_.max_cycle - options_.min_cycle + 1));
  auto letter = [&] {
    valuation v;
    for (const auto& p : options_.propositions) {
      if (draw(2) != 0)
        v.push_back(p);
    }
    return v;
  };
  for (std::size_t i = 0; i < np; ++i) out.prefix.push_back(letter());
  for (std::size_t i = 0; i < nc; ++i) out.cycle.push_back(letter());
  return out;
}

}  // namespace lang2ltl::ltl
