// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Emptiness of TGBAs with accepting lassos as witnesses, products, and word membership
/// (automata stage). The check is Couvreur's SCC-based algorithm (FM'99), iterative, with a
/// BFS prefix and a cycle that covers every mark. Entry point: `find_accepting_run`.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "lang2ltl/automata/tgba.hh"

namespace lang2ltl::automata {

/// An accepting run on a word `prefix · cycle^ω`. `prefix_states[i]` is the state the i-th
/// prefix letter is read from (the first is the initial state), `cycle_states[i]` likewise
/// for the cycle; after the prefix the run is in `cycle_states[0]`, and the cycle returns
/// there. Letters are over `tgba::aps()` (the smallest letter of each edge's cube).
struct lasso_run {
  std::vector<std::uint32_t> prefix_states, cycle_states;
  std::vector<letter> prefix, cycle;
};

/// An accepting run, or nullopt if the language is empty. O(states + edges) to find the
/// accepting SCC, plus BFS within it for the witness. No recursion.
std::optional<lasso_run> find_accepting_run(const tgba& a);

/// Whether the language is empty (same algorithm, no witness).
bool is_empty(const tgba& a);

/// The synchronized product: accepts L(a) ∩ L(b). Propositions are the union (a's first,
/// then b's new ones); acceptance sets are a's followed by b's (if there would be more than
/// 32, the operand with more sets is degeneralized first). Only reachable states are built.
tgba product(const tgba& a, const tgba& b);

/// Whether L(a) ∩ L(b) is empty, exploring the product on the fly (no product automaton is
/// built); a witness of the intersection when non-empty (letters over `product_aps(a, b)`).
std::optional<lasso_run> intersection_run(const tgba& a, const tgba& b);
bool intersects(const tgba& a, const tgba& b);

/// The propositions of `product(a, b)`, in bit order.
std::vector<ltl::formula> product_aps(const tgba& a, const tgba& b);

/// Whether `a` accepts the word `prefix · cycle^ω` (letters over `a.aps()`).
/// \pre cycle is not empty (throws std::invalid_argument otherwise).
bool accepts(const tgba& a, std::span<const letter> prefix, std::span<const letter> cycle);

}  // namespace lang2ltl::automata
