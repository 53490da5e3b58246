// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The whole pipeline (pipeline stage): an English command and, optionally, a semantic map ->
/// referring expressions (RER), their landmarks (REG), the lifted command ("go to a then b"),
/// its lifted formula (the lifted translator), the grounded formula, the recognized patterns and
/// the read-back. A place that cannot be grounded with confidence is reported as ambiguous or
/// unknown, and then no grounded formula is given: the pipeline says so instead of guessing.
/// Entry points: `load_components`, `prepared_map`, `pipeline::translate`.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lang2ltl/ltl/formula.hh"
#include "lang2ltl/maps/semantic_map.hh"
#include "lang2ltl/nlp/lifted_translator.hh"
#include "lang2ltl/nlp/model_summary.hh"
#include "lang2ltl/nlp/reg.hh"
#include "lang2ltl/nlp/rer.hh"

namespace lang2ltl::pipeline {

/// The learned parts and resources the pipeline runs; immutable, shared between threads.
struct components {
  nlp::rer::tagger tagger;
  std::shared_ptr<const nlp::lifted_translator> lifted;
  nlp::model_summary lifted_model;    ///< what the lifted model file holds
  nlp::reg::resources grounding;
  std::vector<std::string> warnings;  ///< missing optional resources (lower accuracy)
};

/// Where the components live (see `default_component_paths`).
struct component_paths {
  std::string tagger;        ///< RER weights (models/rer/tagger.bin)
  std::string lifted_model;  ///< lifted translator weights (models/lifted_default.l2lw)
  std::string lexicon_dir;   ///< lexicon.txt and vectors.bin (.cache/lexicon); optional
};

/// The shipped layout under the project folder `home`.
component_paths default_component_paths(const std::string& home);

/// Loads the components. \throws lang2ltl::error (io: a model file is unreadable; model: it is
/// corrupt). Missing grounding resources are not an error; they add to `warnings`.
components load_components(const component_paths& paths);

/// A map prepared for grounding: the map and the index of its landmarks. Build once, translate
/// many commands against it; immutable and thread-safe afterwards.
class prepared_map {
 public:
  prepared_map(maps::semantic_map map, const nlp::reg::resources& resources,
               nlp::reg::grounder_options options = {});

  const maps::semantic_map& map() const noexcept { return map_; }
  const nlp::reg::grounder& grounder() const noexcept { return grounder_; }

 private:
  maps::semantic_map map_;
  nlp::reg::grounder grounder_;
};

/// What became of one place of the command.
enum class place_status : std::uint8_t {
  grounded,   ///< one landmark of the map (or, without a map, a proposition from the text)
  ambiguous,  ///< two or more landmarks fit about equally well
  unknown,    ///< no landmark fits well enough
};

/// "grounded", "ambiguous", "unknown".
const char* to_string(place_status s) noexcept;

/// One referring expression of the command and where it was grounded.
struct place {
  nlp::rer::span span;        ///< text, byte offsets, pronoun link, tagger confidence
  std::string placeholder;    ///< its letter in the lifted command ("a")
  place_status status = place_status::unknown;
  std::string landmark;       ///< landmark key (empty unless grounded)
  std::string proposition;    ///< LTL proposition (empty unless grounded)
  double score = 0;           ///< grounding score of the best landmark (1 without a map)
  std::optional<nlp::reg::candidate> runner_up;  ///< with a map of two or more landmarks
  double margin = 0;
  std::vector<std::string> candidates;  ///< ambiguous: the landmark keys that fit
};

/// The pipeline's answer for one command.
struct translation {
  std::string command;
  std::vector<place> places;  ///< in text order; pronouns share their antecedent's letter
  std::string lifted_command;  ///< the command with each place replaced by its letter
  nlp::lifted_translation lifted;  ///< lifted formula (LBT) and the decoded program
  /// The grounded formula; absent when some place is ambiguous or unknown.
  std::optional<ltl::formula> formula;
  std::map<std::string, std::string> propositions;  ///< proposition -> landmark key
  std::vector<std::string> patterns;  ///< recognized pattern instances ("visit(bank)")
  std::string pattern_shape;          ///< single, conjunction, disjunction, unknown
  std::string explanation;            ///< read-back ("" when there is no grounded formula)
  /// Another reading of the command that the lifted translator found almost as likely: its
  /// grounded formula (a language other than `formula`'s), read-back, and how many nats less
  /// likely it was (negative when, as one program, it was likelier than the reading taken,
  /// which won by its programs' summed probability: nlp::decode_options::likeliest_language).
  /// Set only when that is under `pipeline_options::unsure_margin`; the warnings then say so,
  /// so that a person can confirm before the robot moves.
  struct reading {
    ltl::formula formula;
    std::string explanation;
    float margin = 0;
  };
  std::optional<reading> other_reading;
  std::vector<std::string> warnings;

  bool grounded() const noexcept { return formula.has_value(); }
};

struct pipeline_options {
  nlp::decode_options decode = {};
  nlp::reg::cross_check_options check = {};
  /// Cross-check the tagger's spans against the map's vocabulary (when a map is given).
  bool use_map_check = true;
  /// A grounded translation whose best other reading (of another language) is less than this
  /// many nats below it gets `translation::other_reading` and a warning; 0: never. Chosen on
  /// validation sentences (docs/training.md, "How sure a reading is").
  float unsure_margin = 0.5f;
};

class pipeline {
 public:
  explicit pipeline(std::shared_ptr<const components> parts, pipeline_options options = {});

  /// Translates `command`; `map` may be null (then places become propositions named after
  /// their text). \throws lang2ltl::error{kind::input} for an empty command or one with more
  /// places than the lifted translator has letters (16).
  translation translate(std::string_view command, const prepared_map* map = nullptr) const;

  /// One command of a batch and its map (null: none).
  struct request {
    std::string command;
    const prepared_map* map = nullptr;
  };

  /// Translates every request on up to `threads` threads (0: hardware concurrency), results in
  /// input order. A command that cannot be translated (bad input) gets a translation with only
  /// `command` and the reason as its one warning, and `failed[i]` set when `failed` is given.
  std::vector<translation> translate_batch(std::span<const request> requests, unsigned threads = 0,
                                           std::vector<bool>* failed = nullptr) const;

  const components& parts() const noexcept { return *parts_; }

 private:
  /// Steps 1-3 of `translate`: the checked command, its places grounded and lettered, and the
  /// lifted command (`translation::lifted_command`). Throws as `translate`.
  translation lift(std::string_view command, const prepared_map* map) const;
  /// The steps after the lifted translation (`t.lifted`, set): the grounded formula, its
  /// patterns and read-back, and the check for a close other reading.
  void ground_formula(translation& t, const prepared_map* map) const;
  /// `translate` of the requests [first, first + n) into `out`, their lifted commands
  /// translated as one group (nlp::lifted_translator::translate_group); a bad request gets
  /// `bad[i]` and its reason as its one warning.
  void translate_group(std::span<const request> requests, std::size_t first, std::size_t n,
                       std::vector<translation>& out, std::vector<char>& bad) const;

  std::shared_ptr<const components> parts_;
  pipeline_options options_;
};

}  // namespace lang2ltl::pipeline
