// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/lifted_translator.hh"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <sstream>
#include <thread>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/nlp/program.hh"

namespace lang2ltl::nlp {

namespace {

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

vocabulary source_vocab(const model::weights& w) {
  if (w.meta.count("model") == 0 || w.meta_at("model") != "lifted_translator")
    throw error(error::kind::model, "weights: not a lifted-translator model");
  try {
    auto v = vocabulary(lines(w.meta_at("source_vocab")));
    if (static_cast<int>(v.size()) != w.meta_int("vocab_in"))
      throw error(error::kind::model, "weights: source vocabulary size differs from vocab_in");
    auto out = lines(w.meta_at("program_vocab"));
    auto mine = program_tokens();
    if (!std::equal(out.begin(), out.end(), mine.begin(), mine.end()))
      throw error(error::kind::model, "weights: the model's program vocabulary is not this build's");
    return v;
  } catch (const std::invalid_argument& e) {
    throw error(error::kind::model, std::string("weights: ") + e.what());
  }
}

}  // namespace

lifted_translator::lifted_translator(std::shared_ptr<const model::weights> w)
    : w_(std::move(w)), net_(w_), vocab_(source_vocab(*w_)) {}

lifted_translation lifted_translator::translate(std::string_view command,
                                                const decode_options& options) const {
  auto cmd = tokenize_lifted(command);
  if (cmd.tokens.size() > 1024) report_limit_error("lifted command longer than 1024 tokens");
  std::vector<std::int32_t> ids;
  ids.reserve(cmd.tokens.size() + 1);
  for (const auto& t : cmd.tokens) ids.push_back(vocab_.id(t));
  if (ids.empty()) ids.push_back(vocabulary::unk_id);
  auto dec = decode_program(net_, ids, static_cast<int>(cmd.letters.size()),
                            static_cast<int>(cmd.counts.size()), options);
  lifted_translation r;
  auto toks = program_tokens();
  for (auto id : dec.tokens) r.program.emplace_back(toks[static_cast<std::size_t>(id)]);
  r.log_prob = dec.log_prob;
  auto f = expand_program(r.program, cmd);
  if (!f.ok()) throw error(error::kind::internal, "decoded program does not expand: " + f.message());
  r.ltl = std::move(f.value);
  return r;
}

std::vector<lifted_translation> lifted_translator::translate_batch(
    std::span<const std::string> commands, unsigned threads, const decode_options& options) const {
  std::vector<lifted_translation> out(commands.size());
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, commands.size())));
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    try {
      for (std::size_t i; (i = next.fetch_add(1)) < commands.size();)
        out[i] = translate(commands[i], options);
    } catch (...) {
      std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = commands.size();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return out;
}

lifted_translator load_lifted_translator(const std::string& path) {
  return lifted_translator(std::make_shared<const model::weights>(model::load_weights(path)));
}

}  // namespace lang2ltl::nlp
