// SPDX-License-Identifier: MIT
#include "lang2ltl/pipeline/pipeline.hh"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>

#include "lang2ltl/automata/equivalence.hh"
#include "lang2ltl/core/error.hh"
#include "lang2ltl/core/utf8.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/recognize.hh"
#include "lang2ltl/ltl/substitute.hh"
#include "lang2ltl/model/weights.hh"
#include "lang2ltl/nlp/negation.hh"
#include "lang2ltl/nlp/tokenizer.hh"
#include "lang2ltl/pipeline/explain.hh"

namespace lang2ltl::pipeline {

namespace {

// A log-probability difference as the warnings write it: two decimals.
std::string nats(float x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", static_cast<double>(x));
  return buf;
}

/// The longest command accepted (bytes): far above any real instruction, low enough that a
/// pasted file is refused instead of being tagged.
constexpr std::size_t max_command_bytes = 4096;

bool is_word_byte(char c) {
  const auto u = static_cast<unsigned char>(c);
  return std::isalnum(u) || u >= 0x80 || c == '\'' || c == '-';
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// The expression without a leading article ("the bank" -> "bank").
std::string_view strip_article(std::string_view text) {
  for (std::string_view art : {"the ", "a ", "an "}) {
    if (text.size() > art.size() && lower(text.substr(0, art.size())) == art)
      return text.substr(art.size());
  }
  return text;
}

/// The words of `gap` (text between places) copied into the lifted command, without
/// standalone placeholder letters (the article "a" would otherwise read as a place); when
/// `before_place`, a final "a"/"an" article is dropped too (the place's letter replaces it).
std::string lift_gap(std::string_view gap, bool before_place, bool* dropped_letter) {
  std::string out;
  std::size_t i = 0;
  while (i < gap.size()) {
    if (!is_word_byte(gap[i])) {
      out.push_back(gap[i++]);
      continue;
    }
    std::size_t j = i;
    while (j < gap.size() && is_word_byte(gap[j])) ++j;
    const std::string_view w = gap.substr(i, j - i);
    const std::string lw = lower(w);
    if (nlp::is_placeholder(lw)) {
      // "a" right before a place is its article; elsewhere a stray letter.
      const bool rest_blank =
          gap.find_first_not_of(" \t", j) == std::string_view::npos;
      if (!(before_place && rest_blank && lw == "a")) *dropped_letter = true;
    } else if (before_place && lw == "an" &&
               gap.find_first_not_of(" \t", j) == std::string_view::npos) {
      // the article of the place
    } else {
      out.append(w);
    }
    i = j;
  }
  // collapse the double spaces that dropping words leaves
  std::string tidy;
  for (char c : out) {
    if (c == ' ' && !tidy.empty() && tidy.back() == ' ') continue;
    tidy.push_back(c);
  }
  return tidy;
}

}  // namespace

const char* to_string(place_status s) noexcept {
  switch (s) {
    case place_status::grounded: return "grounded";
    case place_status::ambiguous: return "ambiguous";
    case place_status::unknown: return "unknown";
  }
  return "unknown";
}

component_paths default_component_paths(const std::string& home) {
  return {.tagger = home + "/models/rer/tagger.bin",
          .lifted_model = home + "/models/lifted_default.l2lw",
          .lexicon_dir = home + "/.cache/lexicon"};
}

components load_components(const component_paths& paths) {
  components c;
  c.tagger = nlp::rer::load_tagger(paths.tagger);
  auto lifted_weights = model::load_weights(paths.lifted_model);
  c.lifted_model = nlp::describe_model(lifted_weights);
  c.lifted = std::make_shared<const nlp::lifted_translator>(std::move(lifted_weights));
  if (!paths.lexicon_dir.empty()) {
    c.grounding = nlp::reg::load_resources(paths.lexicon_dir, &c.warnings);
  } else {
    c.warnings.push_back("no grounding resources given: lexical and vector matching are off");
  }
  return c;
}

prepared_map::prepared_map(maps::semantic_map map, const nlp::reg::resources& resources,
                           nlp::reg::grounder_options options)
    : map_(std::move(map)), grounder_(map_, resources, options) {}

pipeline::pipeline(std::shared_ptr<const components> parts, pipeline_options options)
    : parts_(std::move(parts)), options_(options) {
  if (!parts_ || !parts_->lifted) throw error(error::kind::model, "pipeline: no lifted translator");
}

translation pipeline::translate(std::string_view command, const prepared_map* map) const {
  translation t = lift(command, map);
  t.lifted = parts_->lifted->translate(t.lifted_command, options_.decode);
  ground_formula(t, map);
  return t;
}

translation pipeline::lift(std::string_view command, const prepared_map* map) const {
  if (command.size() > max_command_bytes) {
    report_input_error("command: " + std::to_string(command.size()) + " bytes, more than the " +
                       std::to_string(max_command_bytes) + " accepted");
  }
  if (auto bad = find_invalid_utf8(command)) {
    report_input_error("command: invalid UTF-8 at byte " + std::to_string(*bad));
  }
  if (command.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    report_input_error("command: empty");
  }

  translation t;
  t.command = std::string(command);

  // 1. Referring expressions, checked against the map's vocabulary.
  std::vector<nlp::rer::span> spans = parts_->tagger.find(command);
  if (map && options_.use_map_check) {
    const std::vector<nlp::rer::span> tagged = spans;
    nlp::reg::cross_check(command, spans, map->grounder(), options_.check);
    for (const auto& s : tagged) {  // say which expressions the check removed
      const bool kept = std::any_of(spans.begin(), spans.end(), [&](const nlp::rer::span& k) {
        return k.begin < s.end && s.begin < k.end;
      });
      if (!kept && s.kind == nlp::rer::span_kind::expression) {
        t.warnings.push_back("left out \"" + s.text +
                             "\": nothing of the map matches it, so it is not read as a place");
      }
    }
  }
  std::sort(spans.begin(), spans.end(),
            [](const auto& x, const auto& y) { return x.begin < y.begin; });

  // 2. Grounding, and one letter per distinct place in order of first mention.
  const std::string_view letters = nlp::placeholder_letters();
  std::unordered_map<std::string, std::size_t> letter_of;  // place identity -> letter index
  for (std::size_t i = 0; i < spans.size(); ++i) {
    place p;
    p.span = spans[i];
    std::string identity;
    if (p.span.kind == nlp::rer::span_kind::pronoun && p.span.antecedent >= 0 &&
        static_cast<std::size_t>(p.span.antecedent) < t.places.size()) {
      const place& a = t.places[static_cast<std::size_t>(p.span.antecedent)];
      p.status = a.status;
      p.landmark = a.landmark;
      p.proposition = a.proposition;
      p.score = a.score;
      p.candidates = a.candidates;
      p.placeholder = a.placeholder;
      t.places.push_back(std::move(p));
      continue;
    }
    const std::string_view text = strip_article(p.span.text);
    if (map) {
      const nlp::reg::grounding g = map->grounder().ground(p.span.text);
      p.score = g.best.score;
      p.margin = g.margin;
      if (map->map().num_landmarks() > 1) p.runner_up = g.runner_up;
      switch (g.result) {
        case nlp::reg::outcome::grounded:
          p.status = place_status::grounded;
          p.landmark = g.best.key;
          p.proposition = g.best.proposition;
          identity = "landmark:" + g.best.key;
          break;
        case nlp::reg::outcome::ambiguous:
          p.status = place_status::ambiguous;
          for (const auto& c : g.ambiguous) p.candidates.push_back(c.key);
          identity = "text:" + lower(text);
          t.warnings.push_back("\"" + p.span.text + "\" is ambiguous: it fits " +
                               std::to_string(p.candidates.size()) + " landmarks equally well");
          break;
        case nlp::reg::outcome::unknown:
          p.status = place_status::unknown;
          identity = "text:" + lower(text);
          t.warnings.push_back("\"" + p.span.text + "\" matches no landmark of the map well enough" +
                               (map->map().num_landmarks() ? " (closest: " + g.best.key + ")" : ""));
          break;
      }
    } else {
      p.status = place_status::grounded;
      p.landmark = std::string(text);
      p.proposition = maps::base_proposition_name(text);
      p.score = 1;
      if (p.proposition.empty()) {
        p.status = place_status::unknown;
        t.warnings.push_back("\"" + p.span.text + "\" gives no proposition name");
      }
      identity = "proposition:" + p.proposition;
    }
    auto [it, fresh] = letter_of.emplace(identity, letter_of.size());
    if (it->second >= letters.size()) {
      report_input_error("command: more than " + std::to_string(letters.size()) +
                         " different places");
    }
    p.placeholder = std::string(1, letters[it->second]);
    t.places.push_back(std::move(p));
  }
  if (t.places.empty()) t.warnings.push_back("found no place in the command");

  // 3. The lifted command: every place replaced by its letter.
  bool dropped_letter = false;
  std::size_t at = 0;
  for (const auto& p : t.places) {
    t.lifted_command += lift_gap(command.substr(at, p.span.begin - at), true, &dropped_letter);
    t.lifted_command += p.placeholder;
    at = p.span.end;
  }
  t.lifted_command += lift_gap(command.substr(at), false, &dropped_letter);
  if (dropped_letter) {
    t.warnings.push_back("single letters outside the places were left out of the lifted command");
  }
  return t;
}

void pipeline::ground_formula(translation& t, const prepared_map* map) const {
  // (4. The lifted formula is `t.lifted`.)
  // 5. Grounding the formula, when every place is grounded.
  const bool all_grounded = !t.places.empty() &&
                            std::all_of(t.places.begin(), t.places.end(), [](const place& p) {
                              return p.status == place_status::grounded;
                            });
  if (!all_grounded) {
    if (!t.places.empty()) {
      t.warnings.push_back("no grounded formula: some place is ambiguous or unknown");
    }
    return;
  }
  auto lifted_formula = ltl::parse_lbt(t.lifted.ltl);
  if (!lifted_formula.ok()) {  // cannot happen with constrained decoding; say so if it does
    t.warnings.push_back("the lifted formula does not parse: " + lifted_formula.message());
    return;
  }
  std::unordered_map<std::string, ltl::formula> by_letter;
  for (const auto& p : t.places) {
    by_letter.emplace(p.placeholder, ltl::formula::ap(p.proposition));
    t.propositions.emplace(p.proposition, p.landmark);
  }
  for (auto ap : lifted_formula.value.atomic_propositions()) {
    if (!by_letter.count(ap.ap_name())) {
      t.warnings.push_back("the lifted formula names \"" + ap.ap_name() + "\", which is no place");
      return;
    }
  }
  t.formula = ltl::substitute(lifted_formula.value, by_letter);

  // 6. Patterns and the read-back.
  const ltl::recognition r = ltl::recognize(*t.formula);
  t.pattern_shape = std::string(ltl::shape_name(r.shape));
  for (const auto& inst : r.parts) t.patterns.push_back(ltl::to_string(inst));
  // Places are read back by their landmark names; without a map, by the words of the command.
  std::unordered_map<std::string, std::string> name_of;
  for (const auto& p : t.places) {
    if (p.span.kind == nlp::rer::span_kind::pronoun) continue;
    name_of.emplace(p.proposition, map ? p.landmark : p.span.text);
  }
  explain_options eo;
  eo.name_of = [&name_of](ltl::formula prop) {
    auto it = name_of.find(prop.ap_name());
    return it == name_of.end() ? prop.ap_name() : it->second;
  };
  t.explanation = explain(*t.formula, eo);
  if (!t.lifted.clauses.empty()) {
    if (auto whole = ltl::parse_lbt(t.lifted.sentence_ltl); whole.ok()) {
      const float m = t.lifted.sentence_margin;
      const std::string likelihood =
          m > 0 && std::isfinite(m) ? nats(m) + " nats more likely to the sentence model"
          : m > 0                   ? "the sentence model cannot read it clause by clause"
                                    : "its search had missed the clause reading";
      t.warnings.push_back("read clause by clause; read as one sentence, the command would mean: " +
                           explain(ltl::substitute(whole.value, by_letter), eo) + " (" +
                           likelihood + "); confirm before acting");
    }
  }

  // 7. How sure the reading is: the best other reading the beam finished within
  // `unsure_margin` nats whose grounded formula has another language.
  std::optional<automata::language_checker> checker;  // built only for a close alternative
  for (const auto& alt : t.lifted.alternatives) {
    const float margin = t.lifted.log_prob - alt.log_prob;
    if (!(margin < options_.unsure_margin)) break;  // best first: the rest are further
    auto parsed = ltl::parse_lbt(alt.ltl);
    if (!parsed.ok()) continue;
    const auto aps = parsed.value.atomic_propositions();
    if (!std::all_of(aps.begin(), aps.end(),
                     [&](ltl::formula ap) { return by_letter.count(ap.ap_name()) > 0; }))
      continue;
    const ltl::formula other = ltl::substitute(parsed.value, by_letter);
    if (!checker) checker.emplace();
    try {
      if (checker->are_equivalent(other, *t.formula)) continue;
    } catch (const error& e) {
      if (e.which() != error::kind::limit) throw;  // too large to compare: not flagged
      continue;
    }
    t.other_reading = translation::reading{other, explain(other, eo), margin};
    const std::string likelihood =
        margin >= 0 ? nats(margin) + " nats less likely"
                    : "as one program " + nats(-margin) +
                          " nats more likely, but the reading taken has more probability over "
                          "all its programs";
    t.warnings.push_back("the command may also mean: " + t.other_reading->explanation + " (" +
                         likelihood + "); confirm before acting");
    break;
  }

  // 8. A reading that only forbids places, of a command with no word that forbids anything:
  // what a misread permission becomes ("you can go to a or b" read as the avoidance of both).
  // The lifted command is checked, so that no landmark name ("No Frills") counts as a word.
  // Every top-level operand must be a recognized avoidance (an `unknown` shape lists only the
  // operands that are patterns).
  const bool only_forbids =
      r.shape != ltl::recognition::shape_kind::unknown && !r.parts.empty() &&
      std::all_of(r.parts.begin(), r.parts.end(), [](const auto& part) {
        return part.p == ltl::pattern::global_avoidance;
      });
  if (only_forbids && !nlp::says_negation(t.lifted_command))
    t.warnings.push_back("the reading only forbids places, but the command has no word of "
                         "negation or avoidance; confirm before acting");
}

void pipeline::translate_group(std::span<const request> requests, std::size_t first,
                               std::size_t n, std::vector<translation>& out,
                               std::vector<char>& bad) const {
  // A request fails alone when its input is bad; any other error ends the batch.
  auto attempt = [&](std::size_t i, auto&& step) {
    try {
      step();
      return true;
    } catch (const error& e) {
      if (e.which() != error::kind::input) throw;
      out[i] = translation{};
      out[i].command = requests[i].command;
      out[i].warnings.push_back(e.what());
      bad[i] = 1;
      return false;
    }
  };
  std::vector<std::size_t> lifted;  // the requests whose places were found and lettered
  std::vector<std::string> lifted_commands;
  for (std::size_t i = first; i < first + n; ++i)
    if (attempt(i, [&] { out[i] = lift(requests[i].command, requests[i].map); })) {
      lifted.push_back(i);
      lifted_commands.push_back(out[i].lifted_command);
    }
  auto readings = parts_->lifted->translate_group(lifted_commands, options_.decode);
  for (std::size_t k = 0; k < lifted.size(); ++k) {
    const std::size_t i = lifted[k];
    out[i].lifted = std::move(readings[k]);
    attempt(i, [&] { ground_formula(out[i], requests[i].map); });
  }
}

std::vector<translation> pipeline::translate_batch(std::span<const request> requests,
                                                   unsigned threads,
                                                   std::vector<bool>* failed) const {
  const auto& commands = requests;
  std::vector<translation> out(commands.size());
  std::vector<char> bad(commands.size(), 0);
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(
      std::min<std::size_t>(threads, std::max<std::size_t>(1, commands.size())));
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  // requests lifted, then translated as one group of the lifted translator's
  constexpr std::size_t group = nlp::lifted_translator::group_size;
  auto work = [&] {
    try {
      for (std::size_t first; (first = next.fetch_add(group)) < commands.size();)
        translate_group(commands, first, std::min(group, commands.size() - first), out, bad);
    } catch (...) {
      std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = commands.size();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
  if (failed) failed->assign(bad.begin(), bad.end());
  return out;
}

}  // namespace lang2ltl::pipeline
