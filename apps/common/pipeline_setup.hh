// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// What the subcommands that run the whole pipeline share (translate, plan, serve): the
/// options that pick the models, loading them, and reading a map ready for grounding.

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "lang2ltl/pipeline/pipeline.hh"

namespace lang2ltl::apps {

/// Which models and resources to load (defaults: the shipped ones under project_home()).
struct model_choice {
  std::string model;    ///< lifted translator weights
  std::string split;    ///< or: the shipped lifted model trained on this split
  std::string tagger;   ///< RER weights
  std::string lexicon;  ///< folder of lexicon.txt and vectors.bin
};

/// Adds --model, --split, --tagger and --lexicon to `app`.
void add_model_options(CLI::App* app, model_choice& choice);

/// The lifted model file `choice` names; throws usage_error when it does not exist.
std::string lifted_model_path(const model_choice& choice);

/// Loads the pipeline's components; resource warnings are printed on stderr once.
std::shared_ptr<const pipeline::components> load_pipeline_components(const model_choice& choice);

/// Reads a semantic map (DESIGN §3 or a plain landmark database); throws usage_error naming
/// the file and the problem. Map warnings are printed on stderr.
maps::semantic_map read_semantic_map(const std::string& path);

}  // namespace lang2ltl::apps
