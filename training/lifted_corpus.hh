// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The lifted translator's training corpus (training/, no libtorch): a split's human training
/// rows as (source tokens, program) pairs, plus synthetic variants made from those rows only
/// (list lengths the split does not hold out, and/or compositions), and the source vocabulary.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "lang2ltl/data/lifted_dataset.hh"
#include "lang2ltl/data/splits.hh"
#include "lang2ltl/nlp/program.hh"
#include "lang2ltl/nlp/tokenizer.hh"

namespace lang2ltl::training {

/// One training pair in model tokens.
struct pair_example {
  std::vector<std::string> source;   ///< tokenize_lifted(...).tokens
  std::vector<std::string> program;  ///< without <s> / </s>
  std::string pattern;               ///< the pattern (or "a&b" / "a|b" for compositions)
  int n = 0;
};

struct corpus_options {
  std::string split;             ///< empty: all human rows (the default model)
  nlp::target_style style = nlp::target_style::macro;
  int human_repeat = 4;          ///< each human row appears this many times per epoch
  int max_list = 7;              ///< synthetic list lengths 1..max_list
  int compositions = 6000;       ///< synthetic and/or compositions
  std::uint64_t seed = 1;
};

struct corpus {
  std::vector<pair_example> examples;
  std::size_t human_rows = 0;       ///< distinct human rows used
  std::size_t skipped_rows = 0;     ///< rows with no program (a letter missing from the text)
  std::size_t synthetic = 0;
  data::held_out held;              ///< what the split holds out (and synthetic data avoids)
};

/// Builds the corpus from the shared data folder (`data_dir`: the folder holding
/// lang2ltl_lifted/). Throws lang2ltl::error when the files cannot be read.
corpus build_corpus(const std::string& data_dir, const corpus_options& options);

/// The source vocabulary of a corpus: <pad> <unk>, every slot and count token, then the words.
nlp::vocabulary build_vocabulary(const corpus& c);

}  // namespace lang2ltl::training
