// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The lifted translator's out-of-vocabulary map (training/, no libtorch): for the most frequent
/// words of the pretrained vectors (nlp::embeddings, .cache/lexicon/vectors.bin) that the model's
/// source vocabulary lacks, the known word nearest in cosine, when it is near enough. Baked into
/// the weights file (metadata `oov_map`), so inference needs neither the vectors nor libtorch:
/// an unseen word ("consecutively") is read as its nearest known word ("successively") instead
/// of <unk>.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "lang2ltl/model/weights.hh"
#include "lang2ltl/nlp/embeddings.hh"
#include "lang2ltl/nlp/tokenizer.hh"

namespace lang2ltl::training {

struct oov_map_options {
  std::size_t max_words = 30000;  ///< consider the vectors' most frequent words only
  float min_cosine = 0.5f;        ///< nearer than this or no entry (the word stays <unk>)
};

/// (unknown word, known word) pairs, sorted by the unknown word.
std::vector<std::pair<std::string, std::string>> build_oov_map(const nlp::vocabulary& vocab,
                                                               const nlp::embeddings& vectors,
                                                               const oov_map_options& options = {});

/// The `oov_map` metadata value: "word<TAB>known\n" lines.
std::string format_oov_map(const std::vector<std::pair<std::string, std::string>>& map);

/// Adds (or replaces) the map of `w`'s source vocabulary; returns the number of entries.
std::size_t add_oov_map(model::weights& w, const nlp::embeddings& vectors,
                        const oov_map_options& options = {});

}  // namespace lang2ltl::training
