// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/word_table.hh"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/nlp/program.hh"

namespace lang2ltl::nlp {

std::vector<std::string> metadata_lines(const std::string& value) {
  std::vector<std::string> out;
  std::istringstream in(value);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

void check_program_vocabulary(const model::weights& w, const std::string& size_key) {
  const auto theirs = metadata_lines(w.meta_at("program_vocab"));
  const auto mine = program_tokens();
  if (theirs.size() > mine.size() || !std::equal(theirs.begin(), theirs.end(), mine.begin()))
    throw error(error::kind::model, "weights: the model's program vocabulary is not this build's");
  if (static_cast<int>(theirs.size()) != w.meta_int(size_key))
    throw error(error::kind::model, "weights: program vocabulary size differs from " + size_key);
}

word_table word_table::read(const model::weights& w, const std::string& key, int size) {
  word_table t;
  try {
    t.vocab = vocabulary(metadata_lines(w.meta_at(key)));
  } catch (const std::invalid_argument& e) {
    throw error(error::kind::model, std::string("weights: ") + e.what());
  }
  if (static_cast<int>(t.vocab.size()) != size)
    throw error(error::kind::model, "weights: the " + key + " size differs from the network's");
  if (auto it = w.meta.find("oov_map"); it != w.meta.end()) {
    for (const auto& l : metadata_lines(it->second)) {
      auto tab = l.find('\t');
      if (tab == std::string::npos)
        throw error(error::kind::model, "weights: bad oov_map line");
      auto id = t.vocab.exact_id(l.substr(tab + 1));
      if (id < 0)
        throw error(error::kind::model, "weights: oov_map names an unknown word");
      t.oov.emplace(l.substr(0, tab), id);
    }
  }
  return t;
}

std::int32_t word_table::id(const std::string& token) const {
  auto id = vocab.id(token);
  if (id == vocabulary::unk_id && !oov.empty()) {
    if (auto it = oov.find(token); it != oov.end())
      return it->second;
  }
  return id;
}

}  // namespace lang2ltl::nlp
