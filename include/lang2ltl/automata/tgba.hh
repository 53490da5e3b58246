// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Transition-based generalized Büchi automata (automata stage): the explicit automaton type
/// that translation produces and that emptiness, equivalence, HOA/dot output and the planner
/// consume. Edges are labelled with cubes over the automaton's propositions and carry a set of
/// acceptance marks; a run is accepting when every mark occurs infinitely often.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lang2ltl/ltl/formula.hh"

namespace lang2ltl::automata {

/// A letter: the set of the automaton's propositions that hold, as a bitmask over `tgba::aps`.
using letter = std::uint64_t;
/// A set of acceptance marks, as a bitmask (at most 32 acceptance sets).
using mark_set = std::uint32_t;

/// A conjunction of literals: `pos` propositions must hold, `neg` must not. {0,0} is true.
struct cube {
  letter pos = 0;
  letter neg = 0;

  bool matches(letter l) const noexcept { return (l & pos) == pos && (l & neg) == 0; }
  bool is_true() const noexcept { return pos == 0 && neg == 0; }
  friend bool operator==(const cube&, const cube&) = default;
};

struct edge {
  std::uint32_t src = 0;
  std::uint32_t dst = 0;
  cube label;
  mark_set marks = 0;
};

/// An explicit TGBA. States are 0..num_states()-1; edges are stored grouped by source.
class tgba {
 public:
  /// The propositions, in bit order: bit i of a letter is `aps()[i]`. At most 64.
  explicit tgba(std::vector<ltl::formula> aps = {}, unsigned num_acceptance_sets = 0);

  std::span<const ltl::formula> aps() const noexcept { return aps_; }
  unsigned num_acceptance_sets() const noexcept { return num_sets_; }
  /// The mark set that contains every acceptance set.
  mark_set all_marks() const noexcept {
    return num_sets_ >= 32 ? ~mark_set{0} : ((mark_set{1} << num_sets_) - 1);
  }
  void set_num_acceptance_sets(unsigned n);

  std::uint32_t initial() const noexcept { return initial_; }
  void set_initial(std::uint32_t q) { initial_ = q; }

  std::uint32_t add_state();
  std::uint32_t num_states() const noexcept { return static_cast<std::uint32_t>(out_.size()); }
  void add_edge(std::uint32_t src, std::uint32_t dst, cube label, mark_set marks = 0);
  std::size_t num_edges() const noexcept;
  /// The edges leaving `q`.
  std::span<const edge> out(std::uint32_t q) const noexcept { return out_[q]; }

  /// Optional human-readable name per state (e.g. the LTL obligation it stands for), used by
  /// the dot and HOA printers. Empty when unnamed.
  const std::string& state_name(std::uint32_t q) const noexcept;
  void set_state_name(std::uint32_t q, std::string name);

  /// The letter of a set of proposition names: bit i set when aps()[i] is in `true_aps`.
  letter letter_of(std::span<const ltl::formula> true_aps) const noexcept;

 private:
  std::vector<ltl::formula> aps_;
  unsigned num_sets_ = 0;
  std::uint32_t initial_ = 0;
  std::vector<std::vector<edge>> out_;
  std::vector<std::string> names_;
};

}  // namespace lang2ltl::automata
