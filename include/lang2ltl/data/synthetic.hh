// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The synthetic lifted-command generator: a hand-written English grammar for the paper's 15
/// patterns and for compositions of 2-3 patterns, producing lifted examples (English over
/// placeholder letters, gold LBT formula from the pattern catalogue). Seeded and reproducible;
/// (pattern, n) pairs and whole pattern types can be excluded so holdout experiments stay honest.

#include <cstdint>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "lang2ltl/data/lifted_dataset.hh"
#include "lang2ltl/ltl/patterns.hh"

namespace lang2ltl::data {

struct held_out;

/// What the generator may produce.
struct synth_options {
  /// Placeholder letters to draw propositions from (distinct letters per command).
  std::vector<std::string> letters = {"a", "b", "c", "d", "h", "j", "k", "l",
                                      "n", "o", "p", "q", "r", "s", "y", "z"};
  /// Take letters in the order of `letters` (a b c ... as in the CSV) instead of at random.
  bool letters_in_order = false;
  int min_props = 1;   ///< fewest propositions of list patterns (patterns with a higher minimum keep theirs)
  int max_props = 5;   ///< most propositions of list patterns
  int max_count = 12;  ///< largest visit count of the restricted avoidances (1..max_count)
  /// Share of commands that are compositions of 2-3 patterns (0 = single patterns only).
  double composition_rate = 0.0;
  int max_parts = 3;             ///< 2 or 3 parts per composition
  int max_props_per_part = 3;    ///< list size cap inside compositions (keeps sentences readable)
  bool punctuation = false;      ///< keep commas and periods (default: the dataset's plain style)
  bool fillers = true;           ///< politeness, openers and sign-offs
  /// Chance that a later part of two or more places of a composition names only places of
  /// earlier parts ("go to a then b , and once you have visited a , never go to b after that").
  double reused_places = 0.1;
  /// Chance that a single-pattern command whose form opens with an adverbial clause ("once you
  /// reach $1 , go to $2 right after") comes with that clause last instead ("go to $2 right
  /// after once you reach $1"; data::postpose_opening_clauses). 0 draws nothing, so commands
  /// stay those of earlier versions.
  double postposed_clauses = 0.0;
  /// Choices as parts of larger commands: the chance that a visit of two or three places in
  /// a conjunction is said as a choice between them ("go to a or b , but never go to c":
  /// & | F a F b G ! c), the weight of sequences with a choice for a step ("go to either
  /// a or b , then go to c": F & | a b F c), and the chance that a sequenced visit inside a
  /// conjunction is said as such a sequence ("go to a or b , then c , and never go to d").
  /// 0 draws none and spends no random draw on them, so a seed gives the commands it gave
  /// before the option existed.
  double choice_parts = 0.0;
  /// Sequences whose last step is counted ("go to a , then b twice": F & a and, from then on,
  /// exactly two visits of b; "then visit b at least three times"): the chance that a
  /// sequenced visit of two places in a conjunction is said that way, and of such a sequence
  /// alone where the connector draw offers one. 0 draws none and spends no random draw on them.
  double counted_steps = 0.0;
  /// Visits after which the robot stays ("go to a and stay there": F G a, pattern type "stay"):
  /// the chance that a visit of one place, alone or in a conjunction, and the last step of a
  /// sequence with a counted step (counted_steps) are said that way. 0 draws none and spends
  /// no random draw on them.
  double stays = 0.0;
  /// Sequences that come back to a place ("go to a , then b , then come back to a": F & a F &
  /// b F a): the chance that a sequenced visit of two or three places alone is said with a
  /// last step back to one of its earlier places. 0 draws none and spends no random draw on
  /// them.
  double revisits = 0.0;
  /// An order or a count said after the places ("go to a and b , but visit b first": F & b F
  /// a; "go to a , but only once"; "visit a , and at least three times"; "you may visit a , but
  /// at most twice"): the chance that a sequenced visit of two places or a count, alone or as a
  /// part of a composition, is said in one of those forms; for commands of one pattern, half
  /// that chance for an upper bound to be said after a visit ("visit a , but at most twice": &
  /// F a and the bound), and a third of it for a sequence of two places to come with another
  /// place as the alternative ("go to a and then b , or go to c": | F & a F b F c). 0 draws
  /// none and spends no random draw on them.
  double afterthoughts = 0.0;
  /// (pattern_type, n) pairs never to produce, alone or inside a composition. A pair also
  /// excludes every other pair whose formula is the same (visit 1 = lower_restricted 1 = F a).
  std::set<std::pair<std::string, int>> exclude_pattern_n;
  std::set<std::string> exclude_types;  ///< pattern types never to produce
  std::set<std::string> only_types;     ///< if non-empty, produce only these pattern types
};

/// Adds what a split holds out (held_out_by) to the exclusions of `opts`.
void exclude_held_out(synth_options& opts, const held_out& h);

/// How many surface forms the grammar has for one (pattern, n).
struct surface_count {
  /// Derivations of the grammar, computed exactly from it (fillers included, letters fixed).
  /// An upper bound on distinct strings: in the plain style some derivations coincide.
  double derivations = 0;
  /// Distinct strings seen in `samples` draws (a lower bound on distinct strings).
  std::size_t distinct_sampled = 0;
  std::size_t samples = 0;
};

/// The generator. Immutable after construction; every draw takes the caller's RNG, so one
/// generator can serve several threads with their own engines.
class synthesizer {
 public:
  /// \throws std::invalid_argument when the options leave nothing to generate or are invalid.
  explicit synthesizer(synth_options options = {});
  ~synthesizer();
  synthesizer(synthesizer&&) noexcept;
  synthesizer& operator=(synthesizer&&) noexcept;

  const synth_options& options() const noexcept;

  /// True when (pattern, n) may be produced under the options' exclusions and ranges.
  bool allowed(ltl::pattern p, int n) const;

  /// The (pattern, n) pairs single commands are drawn from (pattern first, then n).
  std::vector<std::pair<ltl::pattern, int>> allowed_pairs() const;

  /// One command: a single pattern or (with probability composition_rate) a composition.
  lifted_example sample(std::mt19937_64& rng) const;

  /// One command of the given pattern and n (n = number of props, or the visit count).
  /// \throws std::invalid_argument if (p, n) is not allowed.
  lifted_example sample_pattern(ltl::pattern p, int n, std::mt19937_64& rng) const;

  /// One composition of `parts` (2 or 3) patterns over disjoint letters.
  lifted_example sample_composition(int parts, std::mt19937_64& rng) const;

  /// `count` commands from a fresh std::mt19937_64 seeded with `seed`.
  std::vector<lifted_example> generate(std::size_t count, std::uint64_t seed) const;

  /// Surface forms of (p, n): derivations counted from the grammar; distinct strings estimated
  /// from `samples` draws seeded with `seed`.
  surface_count count_surface_forms(ltl::pattern p, int n, std::size_t samples = 2000,
                                    std::uint64_t seed = 1) const;

 private:
  struct impl;
  std::unique_ptr<impl> impl_;
};

}  // namespace lang2ltl::data
