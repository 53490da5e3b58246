// SPDX-License-Identifier: MIT
#include "common/pipeline_setup.hh"

#include <filesystem>
#include <iostream>

#include "common/cli.hh"
#include "lang2ltl/core/error.hh"
#include "lang2ltl/maps/parse.hh"

namespace lang2ltl::apps {

void add_model_options(CLI::App* app, model_choice& choice) {
  app->add_option("--model", choice.model,
                  "lifted translator weights (default: models/lifted_default.l2lw)");
  app->add_option("--split", choice.split,
                  "use the shipped lifted model trained on this split's training set "
                  "(utt_0.2_SEED, ...)");
  app->add_option("--tagger", choice.tagger,
                  "referring-expression tagger weights (default: models/rer/tagger.bin)");
  app->add_option("--lexicon", choice.lexicon,
                  "folder with lexicon.txt and vectors.bin (default: .cache/lexicon, made by "
                  "scripts/install-deps.sh)");
}

std::string lifted_model_path(const model_choice& c) {
  if (!c.model.empty() && !c.split.empty()) throw usage_error("give --model or --split, not both");
  if (!c.model.empty()) return c.model;
  const std::string name = c.split.empty() ? "default" : c.split;
  auto path = project_home() + "/models/lifted_" + name + ".l2lw";
  if (!std::filesystem::exists(path)) {
    throw usage_error("no shipped model for " +
                      (c.split.empty() ? std::string("the default") : "split " + c.split) + " (" +
                      path + ")");
  }
  return path;
}

std::shared_ptr<const pipeline::components> load_pipeline_components(const model_choice& c) {
  auto paths = pipeline::default_component_paths(project_home());
  paths.lifted_model = lifted_model_path(c);
  if (!c.tagger.empty()) paths.tagger = c.tagger;
  if (!c.lexicon.empty()) {
    if (!std::filesystem::is_directory(c.lexicon))
      throw usage_error("--lexicon: " + c.lexicon + " is not a folder");
    paths.lexicon_dir = c.lexicon;
  }
  auto parts = std::make_shared<const pipeline::components>(pipeline::load_components(paths));
  for (const auto& w : parts->warnings) std::cerr << "lang2ltl: warning: " << w << "\n";
  return parts;
}

maps::semantic_map read_semantic_map(const std::string& path) {
  auto m = maps::parse_semantic_map(read_file_or_stdin(path));
  if (!m.ok()) throw usage_error(path + ": " + m.message());
  for (const auto& w : m.value.warnings())
    std::cerr << "lang2ltl: " << path << ": warning: " << to_string(w) << "\n";
  return std::move(m.value);
}

}  // namespace lang2ltl::apps
