// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/lifted_translator.hh"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <functional>
#include <mutex>
#include <numeric>
#include <thread>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/nlp/clauses.hh"
#include "lang2ltl/nlp/program.hh"

namespace lang2ltl::nlp {

namespace {

word_table source_words(const model::weights& w) {
  if (w.meta.count("model") == 0 || w.meta_at("model") != "lifted_translator")
    throw error(error::kind::model, "weights: not a lifted-translator model");
  check_program_vocabulary(w, "vocab_out");
  return word_table::read(w, "source_vocab", w.meta_int("vocab_in"));
}

// The members of an ensemble file (moved out of `w`), shared.
std::vector<std::shared_ptr<const model::weights>> split_members(model::weights&& w) {
  std::vector<std::shared_ptr<const model::weights>> out;
  for (auto& m : model::ensemble_members(std::move(w)))
    out.push_back(std::make_shared<const model::weights>(std::move(m)));
  return out;
}

std::vector<std::shared_ptr<const model::weights>> split_members(std::shared_ptr<const model::weights> w) {
  if (w->meta.find("ensemble") == w->meta.end()) return {std::move(w)};
  return split_members(model::weights(*w));
}

}  // namespace

lifted_translator::member::member(std::shared_ptr<const model::weights> weights)
    : w(std::move(weights)), net(w), words(source_words(*w)) {}

lifted_translator::lifted_translator(std::shared_ptr<const model::weights> w) {
  add_networks(split_members(std::move(w)));
}

lifted_translator::lifted_translator(model::weights&& w) {
  add_networks(split_members(std::move(w)));
}

// Members are decoded together, so they must write the same program tokens: a member trained
// before a token was appended cannot join one trained after.
void lifted_translator::add_networks(std::vector<std::shared_ptr<const model::weights>> parts) {
  for (auto& part : parts) {
    if (is_channel_model(*part)) {
      channels_.emplace_back(std::move(part));
    } else if (is_pattern_classifier(*part)) {
      if (classifier_)
        throw error(error::kind::model, "weights: more than one pattern classifier");
      classifier_.emplace(*part);
    } else {
      members_.emplace_back(std::move(part));
    }
  }
  if (members_.empty())
    throw error(error::kind::model,
                "weights: a channel network or a pattern classifier alone translates nothing");
  for (const auto& m : members_)
    if (m.net.config().vocab_out != members_.front().net.config().vocab_out)
      throw error(error::kind::model,
                  "weights: the ensemble's members differ in program vocabulary (trained with "
                  "builds of different program tokens)");
}

tokenized_command lifted_translator::tokenize(std::string_view command) {
  auto cmd = tokenize_lifted(command);
  if (cmd.tokens.size() > 1024) report_limit_error("lifted command longer than 1024 tokens");
  return cmd;
}

lifted_translation lifted_translator::translate(std::string_view command,
                                                const decode_options& options) const {
  const std::string one[] = {std::string(command)};
  return std::move(translate_group(one, options).front());
}

lifted_translator::clause_split lifted_translator::split_command(std::string_view command) {
  clause_split split;
  split.parts = split_clauses(command, clause_boundaries::strong);
  split.strong = split.parts.size() > 1;
  if (!split.strong) split.parts = split_clauses(command);
  if (split.parts.size() < 2) split.parts.clear();
  for (const auto part : split.parts) split.clauses.push_back(tokenize_lifted(part));
  return split;
}

lifted_translation lifted_translator::translate_encoded(
    std::string_view command, const tokenized_command& cmd, const encoded_sources& encoded,
    const clause_split& split, std::span<const encoded_sources> clause_encodings,
    const decode_options& options) const {
  auto whole = translate_whole(cmd, options, encoded);
  if (options.clause_margin > 0) {
    if (auto by_clauses =
            read_by_clauses(command, cmd, whole, options, encoded, split, clause_encodings))
      return std::move(*by_clauses);
  }
  return whole;
}

std::vector<encoded_sources> lifted_translator::encode_group(
    std::span<const tokenized_command> cmds) const {
  std::vector<std::vector<std::vector<std::int32_t>>> ids;
  for (const auto& c : cmds) ids.push_back(source_ids(c));
  std::vector<std::vector<ensemble_member>> nets;
  for (const auto& x : ids) nets.push_back(networks(x));
  return encode_sources(std::span<const std::vector<ensemble_member>>(nets));
}

namespace {

// A clause's program in the sentence's slot and count numbering: slot @k of the clause is the
// sentence's slot of the same letter, count #k the sentence's #(k + count_offset). False when
// a letter has no slot in the sentence (past its 16th).
bool renumber(const std::vector<std::string>& program, const tokenized_command& clause,
              const tokenized_command& sentence, std::size_t count_offset,
              std::vector<std::string>& out) {
  for (const auto& t : program) {
    const bool numbered = t.size() > 1 && (t[0] == '@' || t[0] == '#') &&
                          std::isdigit(static_cast<unsigned char>(t[1]));
    if (!numbered) {
      out.push_back(t);
      continue;
    }
    const auto k = static_cast<std::size_t>(std::stoi(t.substr(1)));
    if (t[0] == '#') {
      out.push_back("#" + std::to_string(k + count_offset));
      continue;
    }
    const auto& letter = clause.letters.at(k);
    const auto it = std::find(sentence.letters.begin(), sentence.letters.end(), letter);
    if (it == sentence.letters.end()) return false;
    out.push_back("@" + std::to_string(it - sentence.letters.begin()));
  }
  return true;
}

}  // namespace

std::optional<lifted_translation> lifted_translator::conjoin(
    std::span<const std::string_view> parts, std::span<const tokenized_command> clauses,
    const tokenized_command& cmd, const std::function<lifted_translation(std::size_t)>& read) const {
  lifted_translation c;
  // a left-nested conjunction: & & p1 p2 p3
  c.program.assign(parts.size() - 1, "&");
  std::size_t counts = 0;  // the count tokens of the parts before
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& clause = clauses[i];
    const auto t = read(i);
    if (!renumber(t.program, clause, cmd, counts, c.program)) return std::nullopt;
    counts += clause.counts.size();
    c.log_prob += t.log_prob;
    if (t.clauses.empty())
      c.clauses.emplace_back(parts[i]);
    else
      c.clauses.insert(c.clauses.end(), t.clauses.begin(), t.clauses.end());
  }
  if (counts != cmd.counts.size()) return std::nullopt;  // a count past the 8th: keep whole
  auto f = expand_program(c.program, cmd);
  if (!f.ok()) throw error(error::kind::internal, "clause program does not expand: " + f.message());
  c.ltl = std::move(f.value);
  return c;
}

std::optional<lifted_translation> lifted_translator::read_by_clauses(
    std::string_view command, const tokenized_command& cmd, const lifted_translation& whole,
    const decode_options& options, const encoded_sources& encoded, const clause_split& split,
    std::span<const encoded_sources> clause_encodings) const {
  if (split.parts.empty()) return std::nullopt;
  std::optional<lifted_translation> c;
  const auto& [strong, parts, clauses] = split;
  if (strong) {
    // "A , and in addition B": A and B are read each on its own (clause by clause in turn if
    // that is how they read best) and conjoined, whatever the sentence model thinks of it.
    c = conjoin(parts, clauses, cmd, [&](std::size_t i) {
      auto t = translate_whole(clauses[i], options, clause_encodings[i]);
      const auto inner = split_command(parts[i]);
      if (auto by_clauses = read_by_clauses(parts[i], clauses[i], t, options, clause_encodings[i],
                                            inner, encode_group(inner.clauses)))
        return std::move(*by_clauses);
      return t;
    });
  } else {
    c = conjoin(parts, clauses, cmd, [&](std::size_t i) {
      return translate_whole(clauses[i], options, clause_encodings[i]);
    });
  }
  if (!c || c->ltl == whole.ltl) return std::nullopt;
  float c_score = score(cmd, encoded, c->program, options);
  if (const float w = pattern_weight(whole.backed_off, options); w != 0)
    // scored as the sentence's readings were
    c_score += w * classifier_->log_probability(classifier_->probabilities(cmd.tokens), c->program);
  c->sentence_margin = whole.log_prob - c_score;
  // unless a strong connective joins them, the sentence model must find it nearly as likely
  if (!strong && !(c->sentence_margin <= options.clause_margin)) return std::nullopt;
  c->sentence_ltl = whole.ltl;
  return c;
}

std::vector<std::vector<std::int32_t>> lifted_translator::source_ids(
    const tokenized_command& cmd) const {
  std::vector<std::vector<std::int32_t>> ids(members_.size());
  for (std::size_t m = 0; m < members_.size(); ++m) {
    ids[m].reserve(cmd.tokens.size() + 1);
    for (const auto& t : cmd.tokens) ids[m].push_back(members_[m].words.id(t));
    if (ids[m].empty()) ids[m].push_back(vocabulary::unk_id);
  }
  return ids;
}

std::vector<ensemble_member> lifted_translator::networks(
    const std::vector<std::vector<std::int32_t>>& ids) const {
  std::vector<ensemble_member> nets;
  nets.reserve(members_.size());
  for (std::size_t m = 0; m < members_.size(); ++m) nets.push_back({&members_[m].net, ids[m]});
  return nets;
}

float lifted_translator::score(const tokenized_command& cmd, const encoded_sources& encoded,
                               const std::vector<std::string>& program,
                               const decode_options& options) const {
  const auto ids = source_ids(cmd);
  const auto nets = networks(ids);
  std::vector<std::int32_t> prog;
  for (const auto& t : program) prog.push_back(program_token_id(t));
  const float log_prob = score_program(nets, encoded, static_cast<int>(cmd.letters.size()),
                                       static_cast<int>(cmd.counts.size()), prog, options);
  return log_prob + channel_term(cmd, prog, options);
}

float lifted_translator::channel_term(const tokenized_command& cmd,
                                      std::span<const std::int32_t> program,
                                      const decode_options& options) const {
  if (!reranks(options)) return 0.0f;
  double sum = 0;
  for (const auto& c : channels_) sum += c.log_likelihood(cmd, program);
  return options.channel_weight * static_cast<float>(sum / static_cast<double>(channels_.size()));
}

lifted_translation lifted_translator::translate_whole(const tokenized_command& cmd,
                                                      const decode_options& options,
                                                      const encoded_sources& encoded) const {
  const auto ids = source_ids(cmd);
  const auto nets = networks(ids);
  const auto found = decode_programs(nets, encoded, static_cast<int>(cmd.letters.size()),
                                     static_cast<int>(cmd.counts.size()), options);
  const auto toks = program_tokens();
  // the finished programs, best first, and their formulas
  std::vector<std::vector<std::string>> programs;
  std::vector<scored_formula> readings;
  for (const auto& d : found) {
    auto& program = programs.emplace_back();
    for (auto id : d.tokens) program.emplace_back(toks[static_cast<std::size_t>(id)]);
    auto f = expand_program(program, cmd);
    if (!f.ok()) throw error(error::kind::internal, "decoded program does not expand: " + f.message());
    readings.push_back({std::move(f.value), d.log_prob + channel_term(cmd, d.tokens, options)});
  }
  bool rescored = reranks(options);
  const bool backed_off =
      classifier_ && options.pattern_backoff && classifier_->backs_off(programs);
  if (const float w = pattern_weight(backed_off, options); w != 0) {
    const auto probs = classifier_->probabilities(cmd.tokens);
    for (std::size_t i = 0; i < readings.size(); ++i)
      readings[i].log_prob += w * classifier_->log_probability(probs, programs[i]);
    rescored = true;
  }
  if (rescored) {  // best first by the new scores
    std::vector<std::size_t> order(readings.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](auto x, auto y) {
      return readings[x].log_prob > readings[y].log_prob;
    });
    std::vector<std::vector<std::string>> p;
    std::vector<scored_formula> r;
    for (auto i : order) p.push_back(std::move(programs[i])), r.push_back(std::move(readings[i]));
    programs = std::move(p);
    readings = std::move(r);
  }
  const std::size_t chosen = options.likeliest_language ? likeliest_language(readings) : 0;
  lifted_translation r;
  r.ltl = readings[chosen].ltl;
  r.program = std::move(programs[chosen]);
  r.log_prob = readings[chosen].log_prob;
  r.backed_off = backed_off;
  for (const auto& x : readings) {
    const bool seen = x.ltl == r.ltl || std::any_of(r.alternatives.begin(), r.alternatives.end(),
                                                    [&](const auto& a) { return a.ltl == x.ltl; });
    if (!seen) r.alternatives.push_back(x);
  }
  return r;
}

std::vector<lifted_translation> lifted_translator::translate_group(
    std::span<const std::string> commands, const decode_options& options) const {
  // every command's sentence and clauses, encoded together
  std::vector<clause_split> splits;
  std::vector<tokenized_command> all;  // command i's sentence, then its clauses
  for (const auto& c : commands) {
    all.push_back(tokenize(c));
    splits.push_back(options.clause_margin > 0 ? split_command(c) : clause_split{});
    all.insert(all.end(), splits.back().clauses.begin(), splits.back().clauses.end());
  }
  const auto encoded = encode_group(all);
  std::vector<lifted_translation> out;
  out.reserve(commands.size());
  std::size_t at = 0;  // command i's sentence in `encoded`, its clauses after it
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const std::size_t n = splits[i].clauses.size();
    out.push_back(translate_encoded(commands[i], all[at], encoded[at], splits[i],
                                    std::span(encoded).subspan(at + 1, n), options));
    at += 1 + n;
  }
  return out;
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
      for (std::size_t first; (first = next.fetch_add(group_size)) < commands.size();) {
        auto readings = translate_group(
            commands.subspan(first, std::min(group_size, commands.size() - first)), options);
        std::move(readings.begin(), readings.end(), out.begin() + static_cast<std::ptrdiff_t>(first));
      }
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
  return lifted_translator(model::load_weights(path));
}

}  // namespace lang2ltl::nlp
