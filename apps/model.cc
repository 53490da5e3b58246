// SPDX-License-Identifier: MIT
// `lang2ltl model`: what a lifted model file holds (nlp/model_summary.hh): its members, their
// sizes and storage, and the recipe each network was trained with.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hh"
#include "common/pipeline_setup.hh"
#include "lang2ltl/core/error.hh"
#include "lang2ltl/model/weights.hh"
#include "lang2ltl/nlp/model_summary.hh"
#include "lang2ltl/pipeline/json.hh"

namespace lang2ltl::apps {

namespace {

struct model_args {
  model_choice choice;
  bool json = false;
};

std::string millions(std::int64_t n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f M", static_cast<double>(n) / 1e6);
  return buf;
}

std::string megabytes(std::uintmax_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MB", static_cast<double>(bytes) / 1e6);
  return buf;
}

std::string count_of(std::size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

void print_text(std::ostream& out, const std::string& path, std::uintmax_t bytes,
                const nlp::model_summary& s) {
  out << path << " (" << megabytes(bytes) << "): trained on "
      << (s.split == "all" ? std::string("every human row") : "split " + s.split) << "; "
      << count_of(s.translators, "translator network", "translator networks");
  if (s.channels > 0) out << ", " << count_of(s.channels, "channel network", "channel networks");
  out << (s.pattern_classifier ? ", a pattern classifier" : ", no pattern classifier") << "; "
      << millions(s.parameters) << " parameters\n";
  for (std::size_t i = 0; i < s.members.size(); ++i) {
    const auto& m = s.members[i];
    out << "member " << i << ": " << nlp::to_string(m.role) << ", " << millions(m.parameters)
        << " parameters (" << m.storage << ")\n";
    std::ostringstream line;
    for (const auto& [key, value] : m.metadata)
      if (key != "model") line << ' ' << key << '=' << value;
    for (const auto& [key, lines] : m.tables) line << ' ' << key << "=[" << lines << " lines]";
    out << " " << line.str() << "\n";
  }
}

}  // namespace

command add_model(CLI::App& root) {
  command c;
  auto a = std::make_shared<model_args>();
  c.app = root.add_subcommand(
      "model",
      "Describes a lifted model file: its members (translator networks, channel networks, the "
      "pattern classifier), their parameters and tensor storage, and each network's training "
      "recipe (split, seed, epochs, sizes, corpus options, training time), as written in the "
      "file. Without --model or --split: the shipped default model.");
  c.app->add_option("--model", a->choice.model, "a lifted model file (.l2lw)");
  c.app->add_option("--split", a->choice.split,
                    "the shipped model trained on this split's training set (e.g. utt_0.2_0)");
  c.app->add_flag("--json", a->json,
                  "one JSON object: {\"file\", \"bytes\", \"split\", \"parameters\", "
                  "\"translators\", \"channels\", \"pattern_classifier\", \"members\": [{\"kind\", "
                  "\"parameters\", \"storage\", \"metadata\", \"tables\"}]}");
  c.run = [a]() -> int {
    const std::string path = lifted_model_path(a->choice);
    nlp::model_summary s;
    std::uintmax_t bytes = 0;
    model::weights w;
    try {
      bytes = std::filesystem::file_size(path);
      w = model::load_weights(path);  // its errors name the file
    } catch (const std::filesystem::filesystem_error& e) {
      throw usage_error(path + ": " + e.code().message());
    }
    try {
      s = nlp::describe_model(w);
    } catch (const error& e) {
      throw usage_error(path + ": " + e.what());
    }
    if (a->json) {
      auto j = nlohmann::json::parse(pipeline::model_json(s));
      j["file"] = path;
      j["bytes"] = bytes;
      std::cout << j.dump() << "\n";
    } else {
      print_text(std::cout, path, bytes, s);
    }
    return exit_ok;
  };
  return c;
}

}  // namespace lang2ltl::apps
