// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/channel.hh"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/nlp/program.hh"
#include "lang2ltl/nlp/word_table.hh"

namespace lang2ltl::nlp {

bool is_channel_model(const model::weights& w) {
  const auto it = w.meta.find("model");
  return it != w.meta.end() && it->second == "lifted_channel";
}

namespace {

std::shared_ptr<const model::weights> checked(std::shared_ptr<const model::weights> w) {
  if (!w || !is_channel_model(*w))
    throw error(error::kind::model, "weights: not a channel network");
  check_program_vocabulary(*w, "vocab_in");
  return w;
}

}  // namespace

channel_model::channel_model(std::shared_ptr<const model::weights> w)
    : w_(checked(std::move(w))),
      net_(w_),
      words_(word_table::read(*w_, "command_vocab", w_->meta_int("vocab_out") - 2)) {
  bos_ = static_cast<std::int32_t>(words_.vocab.size());
  eos_ = bos_ + 1;
  const auto it = w_->meta.find("reversed_lists");
  reversed_lists_ = it != w_->meta.end() && it->second == "1";
}

float channel_model::log_likelihood(const tokenized_command& cmd,
                                    std::span<const std::int32_t> program) const {
  const auto& c = net_.config();
  std::vector<std::int32_t> source;
  source.reserve(program.size() + 1);
  if (reversed_lists_) {  // as the network was trained: falling lists marked
    const auto names = program_tokens();
    std::vector<std::string> tokens;
    for (auto id : program)
      if (id > 0 && static_cast<std::size_t>(id) < names.size())
        tokens.emplace_back(names[static_cast<std::size_t>(id)]);
    for (const auto& t : mark_reversed_lists(tokens)) source.push_back(program_token_id(t));
  } else {
    source.assign(program.begin(), program.end());
  }
  std::erase_if(source, [&](std::int32_t id) { return id <= 0 || id >= c.vocab_in; });
  if (source.empty())
    source.push_back(vocabulary::unk_id);  // never: programs are not empty
  model::decoder_state state;
  const auto memory = net_.encode(source, state);
  std::vector<float> logits(static_cast<std::size_t>(c.vocab_out));
  double total = 0;
  std::int32_t fed = bos_;
  auto next = [&](std::int32_t expected) {
    net_.step(memory, state, fed, logits);
    const float top = *std::max_element(logits.begin(), logits.end());
    double z = 0;
    for (float x : logits) z += std::exp(static_cast<double>(x - top));
    total += static_cast<double>(logits[static_cast<std::size_t>(expected)] - top) - std::log(z);
    fed = expected;
  };
  for (const auto& t : cmd.tokens) next(words_.id(t));
  next(eos_);
  return static_cast<float>(total);
}

}  // namespace lang2ltl::nlp
