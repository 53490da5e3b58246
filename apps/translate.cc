// SPDX-License-Identifier: MIT
// `lang2ltl translate`: the whole pipeline. `translate [--map M] "COMMAND" [--json]` prints the
// grounded formula, the places and their landmarks, the lifted command and formula, the
// patterns and the read-back; `--batch FILE.jsonl` does the same for one {"command", "map"}
// object per line. `translate --lifted` runs the lifted translator alone (one command per line
// with --batch).
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hh"
#include "common/pipeline_setup.hh"
#include "lang2ltl/ltl/print.hh"
#include "lang2ltl/nlp/lifted_translator.hh"
#include "lang2ltl/pipeline/json.hh"

namespace lang2ltl::apps {

namespace {

struct translate_args {
  bool lifted = false;
  model_choice models;
  std::string map, batch, command;
  unsigned threads = 0;
  float unsure_margin = pipeline::pipeline_options{}.unsure_margin;
  bool json = false;
  nlp::decode_options decode;
};

std::vector<std::string> read_lines(const std::string& path) {
  std::istringstream in(read_file_or_stdin(path));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
  }
  return lines;
}

int run_lifted(const translate_args& a) {
  if (!a.map.empty()) throw usage_error("translate: --lifted takes no --map");
  auto tr = nlp::load_lifted_translator(lifted_model_path(a.models));
  const nlp::decode_options& opt = a.decode;
  auto print = [&](const std::string& cmd, const nlp::lifted_translation& t) {
    if (a.json) {
      auto alternatives = nlohmann::json::array();
      for (const auto& alt : t.alternatives)
        alternatives.push_back({{"ltl", alt.ltl}, {"log_prob", alt.log_prob}});
      nlohmann::json j{{"command", cmd}, {"lifted", {{"command", cmd}, {"ltl", t.ltl}}},
                       {"program", t.program}, {"log_prob", t.log_prob},
                       {"alternatives", alternatives}, {"backed_off", t.backed_off}};
      if (!t.clauses.empty()) {
        j["clauses"] = t.clauses;
        j["sentence_ltl"] = t.sentence_ltl;
        j["sentence_margin"] = t.sentence_margin;
      }
      std::cout << j.dump() << "\n";
    } else {
      std::cout << t.ltl << "\n";
    }
  };
  if (!a.batch.empty()) {
    // One formula per line, in order; a blank line gives a blank line (nothing to translate).
    auto lines = read_lines(a.batch);
    std::vector<std::string> cmds;
    for (const auto& l : lines)
      if (l.find_first_not_of(" \t") != std::string::npos) cmds.push_back(l);
    auto out = tr.translate_batch(cmds, a.threads, opt);
    std::size_t k = 0;
    for (const auto& l : lines) {
      if (l.find_first_not_of(" \t") == std::string::npos) {
        std::cout << (a.json ? "{}" : "") << "\n";
      } else {
        print(l, out[k++]);
      }
    }
    return exit_ok;
  }
  if (a.command.empty()) throw usage_error("translate: give a COMMAND or --batch FILE");
  print(a.command, tr.translate(a.command, opt));
  return exit_ok;
}

void print_text(const pipeline::translation& t) {
  if (t.formula) {
    std::cout << "ltl:         " << ltl::to_lbt(*t.formula) << "\n"
              << "infix:       " << ltl::to_infix(*t.formula) << "\n";
  } else {
    std::cout << "ltl:         (none: not every place was grounded)\n";
  }
  for (const auto& p : t.places) {
    std::cout << "place " << p.placeholder << ":     \"" << p.span.text << "\" [" << p.span.begin
              << ", " << p.span.end << ") ";
    if (p.span.kind == nlp::rer::span_kind::pronoun) std::cout << "(pronoun) ";
    switch (p.status) {
      case pipeline::place_status::grounded:
        std::cout << "-> " << p.landmark << " (" << p.proposition << ")";
        if (p.runner_up) {
          std::cout << ", score " << p.score << ", runner-up " << p.runner_up->key << " "
                    << p.runner_up->score;
        }
        break;
      case pipeline::place_status::ambiguous: {
        std::cout << "ambiguous:";
        for (const auto& c : p.candidates) std::cout << " " << c << ";";
        break;
      }
      case pipeline::place_status::unknown: std::cout << "unknown"; break;
    }
    std::cout << "\n";
  }
  std::cout << "lifted:      " << t.lifted_command << "\n"
            << "lifted ltl:  " << t.lifted.ltl << "\n";
  if (!t.patterns.empty()) {
    std::cout << "patterns:   ";
    for (const auto& p : t.patterns) std::cout << " " << p;
    // shape "unknown": some top-level clause is no pattern (a sequence with a counted step, a stay)
    std::cout << " ("
              << (t.pattern_shape == "unknown" ? "with clauses that are no pattern"
                                               : t.pattern_shape)
              << ")\n";
  }
  if (!t.explanation.empty()) std::cout << "read-back:   " << t.explanation << "\n";
  for (const auto& w : t.warnings) std::cout << "warning:     " << w << "\n";
}

/// Maps read once per path, prepared for grounding.
class map_cache {
 public:
  explicit map_cache(const pipeline::components& parts) : parts_(parts) {}
  const pipeline::prepared_map* get(const std::string& path) {
    auto it = maps_.find(path);
    if (it != maps_.end()) return it->second.get();
    auto m = std::make_unique<pipeline::prepared_map>(read_semantic_map(path), parts_.grounding);
    return maps_.emplace(path, std::move(m)).first->second.get();
  }

 private:
  const pipeline::components& parts_;
  std::map<std::string, std::unique_ptr<pipeline::prepared_map>> maps_;
};

int run_batch(const translate_args& a, const pipeline::pipeline& pl, map_cache& maps) {
  // Map paths inside the batch file are read relative to the batch file's folder.
  const std::filesystem::path base =
      a.batch == "-" ? std::filesystem::path() : std::filesystem::path(a.batch).parent_path();
  const auto lines = read_lines(a.batch);
  std::vector<pipeline::pipeline::request> requests;
  std::vector<std::size_t> request_line;     // requests[k] came from lines[request_line[k]]
  std::map<std::size_t, std::string> errors;  // line index -> message
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(" \t") == std::string::npos) continue;
    const std::string where = a.batch + ":" + std::to_string(i + 1) + ": ";
    auto j = nlohmann::json::parse(lines[i], nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
      errors[i] = where + "not a JSON object";
      continue;
    }
    const char* field = j.contains("command") ? "command" : "text";
    if (!j.contains(field) || !j[field].is_string()) {
      errors[i] = where + "missing string field \"command\"";
      continue;
    }
    const pipeline::prepared_map* map = nullptr;
    try {
      if (j.contains("map")) {
        if (!j["map"].is_string()) throw usage_error("field \"map\" is not a string");
        std::filesystem::path p = j["map"].get<std::string>();
        if (p.is_relative() && !base.empty()) p = base / p;
        map = maps.get(p.string());
      } else if (!a.map.empty()) {
        map = maps.get(a.map);
      }
    } catch (const std::exception& e) {
      errors[i] = where + e.what();
      continue;
    }
    requests.push_back({j[field].get<std::string>(), map});
    request_line.push_back(i);
  }
  std::vector<bool> failed;
  auto out = pl.translate_batch(requests, a.threads, &failed);
  for (std::size_t k = 0; k < out.size(); ++k)
    if (failed[k]) errors[request_line[k]] = a.batch + ":" + std::to_string(request_line[k] + 1) +
                                             ": " + out[k].warnings.front();
  // Every input line gets one output line, in order; bad lines get an error object.
  std::size_t k = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(" \t") == std::string::npos) continue;
    if (auto e = errors.find(i); e != errors.end()) {
      std::cout << pipeline::error_json(e->second) << "\n";
      if (k < request_line.size() && request_line[k] == i) ++k;
      continue;
    }
    std::cout << pipeline::translation_json(out[k++]) << "\n";
  }
  for (const auto& [i, msg] : errors) std::cerr << "lang2ltl: " << msg << "\n";
  return errors.empty() ? exit_ok : exit_error;
}

int run_pipeline(const translate_args& a) {
  if (a.decode.beam < 1) throw usage_error("--beam: must be at least 1");
  auto parts = load_pipeline_components(a.models);
  pipeline::pipeline pl(parts, {.decode = a.decode, .unsure_margin = a.unsure_margin});
  map_cache maps(*parts);
  if (!a.batch.empty()) {
    if (!a.command.empty()) throw usage_error("translate: give a COMMAND or --batch, not both");
    return run_batch(a, pl, maps);
  }
  if (a.command.empty()) throw usage_error("translate: give a COMMAND or --batch FILE.jsonl");
  const pipeline::prepared_map* map = a.map.empty() ? nullptr : maps.get(a.map);
  const auto t = pl.translate(a.command, map);
  if (a.json) {
    std::cout << pipeline::translation_json(t) << "\n";
  } else {
    print_text(t);
  }
  return t.grounded() ? exit_ok : exit_negative;
}

}  // namespace

command add_translate(CLI::App& root) {
  command c;
  auto a = std::make_shared<translate_args>();
  c.app = root.add_subcommand(
      "translate",
      "Translate a navigation command to LTL: find the places it names, ground them to the "
      "map's landmarks, translate the lifted command, and print the grounded formula with a "
      "read-back. Without --map, places become propositions named after their text.");
  c.app->add_option("--map", a->map, "semantic map or landmark database (JSON), '-' for stdin");
  c.app->add_flag("--lifted", a->lifted,
                  "the command is lifted (places are the letters a b c d h j k l n o p q r s y z): "
                  "print the lifted formula in LBT");
  add_model_options(c.app, a->models);
  c.app->add_option("--batch", a->batch,
                    "translate every line of FILE (- for stdin): JSONL {\"command\", \"map\"} "
                    "objects, one JSON answer per line; with --lifted, one lifted command per "
                    "line and one formula per line");
  c.app->add_option("--threads", a->threads, "threads for --batch (0: all cores)");
  c.app->add_option("--unsure-margin", a->unsure_margin,
                    "warn, and give the other reading (JSON \"other_reading\"), when the lifted "
                    "translator found a reading of another meaning less than this many nats "
                    "below the best (0: never)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  add_reading_options(c.app, a->decode);
  c.app->add_flag("--json", a->json, "one JSON object per command (DESIGN §4 fields)");
  c.app->add_option("command", a->command, "the command");
  c.app->footer([] {
    return std::string(
        "Without --lifted, exit status 1 means some place could not be grounded (ambiguous or "
        "unknown), so no grounded formula was given.");
  });
  c.run = [a]() -> int { return a->lifted ? run_lifted(*a) : run_pipeline(*a); };
  return c;
}

}  // namespace lang2ltl::apps
