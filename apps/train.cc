// SPDX-License-Identifier: MIT
// `lang2ltl train`: trains the lifted translator (training/, built with -DL2L_TRAINING=ON).
// `train lifted [--split NAME]` trains and exports models/lifted_{default,NAME}.l2lw;
// `train tiny-fixture DIR` writes the parity test's fixture.
#include <iostream>

#include "commands.hh"
#include "lang2ltl/data/synthetic.hh"
#ifdef L2L_HAVE_TRAINING
#  include "training/train_lifted.hh"
#endif

namespace lang2ltl::apps {

namespace {

struct train_args {
  std::string split, out, work, data, fixture_dir, style = "macro", factored = "none";
  bool resume = false, no_progress = false, clause_lists = false, period_lists = false,
       postposed_clauses = false, reversed_lists = false, operator_factors = false,
       open_untargeted = false, channel = false,
       no_pattern_classifier = false;
  int threads = 1, epochs = 8, batch = 64, compositions = 1000, repeat = 2;
  int synthetic = 10000, min_type = 120, validation = 0;
  float short_parts = 0, shared_places = 0, either = 0, open_bias = 0,
        reused_places = static_cast<float>(data::synth_options{}.reused_places),
        choice_parts = 0, counted_steps = 0, stays = 0, revisits = 0, afterthoughts = 0;
  std::string vectors, init;
  std::vector<std::string> validation_types, extra;
  int init_member = 0;
  unsigned long seed = 1;
};

#ifndef L2L_HAVE_TRAINING
[[noreturn]] void no_training() {
  throw usage_error(
      "train: this build has no training code; configure with -DL2L_TRAINING=ON (needs "
      "libtorch-dev, see docs/training.md)");
}
#endif

}  // namespace

command add_train(CLI::App& root) {
  command c;
  auto args = std::make_shared<train_args>();
  c.app = root.add_subcommand(
      "train", "Train the learned components (lifted: needs a training build; rer: any build)");
  c.app->require_subcommand(1);
  auto* lifted = c.app->add_subcommand(
      "lifted",
      "Train the lifted translator on the human lifted data plus synthetic variants, and export "
      "it to models/lifted_default.l2lw (or models/lifted_SPLIT.l2lw with --split)");
  lifted->add_option("--split", args->split,
                     "train on this split's training set only (e.g. utt_0.2_0); held-out "
                     "patterns are kept out of the synthetic data too");
  lifted->add_option("--out", args->out, "the weights file to write");
  lifted->add_option("--work", args->work, "checkpoint folder (default build-train/NAME)");
  lifted->add_option("--data", args->data, "the shared data folder (default ../shared/data)");
  lifted->add_option("--threads", args->threads, "intra-op threads")->check(CLI::Range(1, 64));
  lifted->add_option("--epochs", args->epochs, "epochs")->check(CLI::Range(1, 1000));
  lifted->add_option("--batch", args->batch, "batch size")->check(CLI::Range(1, 4096));
  lifted->add_option("--seed", args->seed, "random seed");
  lifted->add_option("--compositions", args->compositions, "synthetic and/or compositions");
  lifted->add_option("--short-parts", args->short_parts,
                     "chance that each part of such a composition is a human row naming one place "
                     "(the default model uses 0.5)")
      ->check(CLI::Range(0.0, 1.0));
  lifted->add_option("--shared-places", args->shared_places,
                     "chance that a composition's second part names a place of the first (default "
                     "model: 0.3)")
      ->check(CLI::Range(0.0, 1.0));
  lifted->add_option("--either", args->either,
                     "chance that a choice composition starts with \"either\" (default model: 0.5)")
      ->check(CLI::Range(0.0, 1.0));
  lifted->add_option("--reused-places", args->reused_places,
                     "chance that a later part of a grammar composition names only earlier places "
                     "(\"go to a then b , and once you have visited a , never go to b after that\")")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  lifted->add_option("--choice-parts", args->choice_parts,
                     "chance that a visit of several places inside a grammar composition is said "
                     "as a choice (\"go to a or b , but never c\"), and the weight of sequences "
                     "with a choice for a step (the default model's last fine-tuning: 0.6)")
      ->check(CLI::Range(0.0, 1.0));
  lifted->add_option("--counted-steps", args->counted_steps,
                     "chance that a grammar sequence of two places is said with a counted last "
                     "step (\"go to a , then b twice\"), alone or inside a composition")
      ->check(CLI::Range(0.0, 1.0));
  lifted->add_option("--stays", args->stays,
                     "chance that a grammar visit of one place is said with the robot staying "
                     "there (\"go to a and stay there\": F G a)")
      ->check(CLI::Range(0.0, 1.0));
  lifted->add_option("--revisits", args->revisits,
                     "chance that a grammar sequence of two or three places comes back to one of "
                     "them (\"go to a , then b , then come back to a\": F & a F & b F a)")
      ->check(CLI::Range(0.0, 1.0));
  lifted->add_option("--afterthoughts", args->afterthoughts,
                     "chance that a grammar order or count is said after the places (\"go to a "
                     "and b , but visit b first\", \"go to a , but only once\")")
      ->check(CLI::Range(0.0, 1.0));
  lifted->add_flag("--clause-lists", args->clause_lists,
                   "also vary the number of places of rows that name one place per clause (\"go to "
                   "a and then go to b\"), not only of plain lists (\"a , b and c\")");
  lifted->add_flag("--period-lists", args->period_lists,
                   "also vary the number of places of rows whose clauses each link two places of "
                   "a chain (\"do not go to c until b is visited and do not go to b until a is "
                   "visited\")");
  lifted->add_flag("--postposed-clauses", args->postposed_clauses,
                   "also train on each row that opens with an adverbial clause (\"as soon as you "
                   "get to a , move to b\") with that clause put last (\"move to b as soon as you "
                   "get to a\"), and have half of such grammar commands come so");
  lifted->add_flag("--reversed-lists", args->reversed_lists,
                   "write each place list that runs against the order of mention in mention "
                   "order behind `reversed` (the formula-fold models' targets)");
  lifted->add_option("--repeat", args->repeat, "copies of each human row per epoch");
  lifted->add_option("--synthetic", args->synthetic,
                     "commands from the synthetic grammar (data/synthetic.hh), held-out material excluded");
  lifted->add_option("--min-type", args->min_type,
                     "repeat human rows of rare pattern types up to this many examples per epoch");
  lifted->add_option("--validation", args->validation,
                     "distinct human training sentences held out and scored after every epoch");
  lifted->add_option("--validation-types", args->validation_types,
                     "pattern types held out as the validation set (an inner type holdout)")
      ->delimiter(',');
  lifted->add_option("--vectors", args->vectors,
                     "pretrained vectors for the unknown-word map (default .cache/lexicon/vectors.bin if present)");
  lifted->add_option("--target", args->style, "program style: macro or raw")
      ->check(CLI::IsMember({"macro", "raw"}));
  lifted->add_option("--factored-output", args->factored,
                     "macro embeddings and output rows made of their formulas' factors: none, "
                     "average or sum (the type-holdout models: average, with --open-untargeted)")
      ->check(CLI::IsMember({"none", "average", "sum"}));
  lifted->add_flag("--operator-factors", args->operator_factors,
                   "a factored macro's operators share the raw operator tokens' factors");
  lifted->add_flag("--open-untargeted", args->open_untargeted,
                   "leave the program tokens no training target uses out of the loss");
  lifted->add_option("--open-bias", args->open_bias,
                     "add this to the output bias of the macros no training target uses, at export "
                     "(calibrated stacking; the type-holdout models: 2 to 7, chosen per fold, with "
                     "--open-untargeted)");
  lifted->add_flag("--channel", args->channel,
                   "train the channel network instead (program -> command, for reranking the "
                   "beam; default output models/channel_NAME.l2lw, joined to a model file with "
                   "`l2l-train ensemble`; docs/training.md, \"Reranking with a channel network\")");
  lifted->add_flag("--no-pattern-classifier", args->no_pattern_classifier,
                   "export the network alone, without the arity-free pattern classifier trained on "
                   "the same corpus (docs/training.md, \"The arity-free pattern classifier\")");
  lifted->add_option("--init", args->init,
                     "fine-tune: start from a network of this model file (its shape, words and "
                     "weights) instead of a fresh one, trained on the same split; give few --epochs "
                     "(docs/training.md, \"Fine-tuning and snapshot members\")")
      ->check(CLI::ExistingFile);
  lifted->add_option("--init-member", args->init_member,
                     "which of the file's networks to start from (0-based; an ensemble file holds "
                     "several)")
      ->check(CLI::Range(0, 63));
  lifted->add_option("--extra", args->extra,
                     "more human rows: CSV files of the dataset's format (pattern_type,props,"
                     "utterance,ltl_formula), e.g. your own phrasings")
      ->check(CLI::ExistingFile);
  lifted->add_flag("--resume", args->resume, "continue from the checkpoint in --work");
  lifted->add_flag("--no-progress", args->no_progress, "no progress bar");
  auto rer = std::make_shared<command>(add_train_rer(*c.app));
  auto* fixture = c.app->add_subcommand(
      "tiny-fixture", "Write the parity test's tiny random model and libtorch's logits");
  fixture->add_option("dir", args->fixture_dir, "output folder (tests/data/tiny_model)")->required();
  c.run = [args, lifted, fixture, rer]() -> int {
    if (rer->app->parsed()) return rer->run();
#ifdef L2L_HAVE_TRAINING
    if (fixture->parsed()) {
      training::write_tiny_fixture(args->fixture_dir);
      std::cout << "wrote " << args->fixture_dir << "/tiny.l2lw and logits.txt\n";
      return exit_ok;
    }
    // fine-tuning writes elsewhere than the default file, which it may start from (the
    // trainer refuses an output that is the starting file)
    if (!args->init.empty() && args->out.empty())
      throw usage_error("train lifted: --init needs --out (the file it starts from is kept)");
    training::train_options o;
    const std::string name = args->split.empty() ? "default" : args->split;
    o.data_dir = args->data.empty() ? project_home() + "/../shared/data" : args->data;
    o.split = args->split;
    const std::string kind = args->channel ? "channel_" : "lifted_";
    o.out = args->out.empty() ? project_home() + "/models/" + kind + name + ".l2lw" : args->out;
    o.work_dir = args->work.empty()
                     ? project_home() + "/build-train/" + (args->channel ? "channel_" : "") + name
                     : args->work;
    o.channel = args->channel;
    o.pattern_classifier = !args->channel && !args->no_pattern_classifier;
    o.resume = args->resume;
    o.init = args->init;
    o.init_member = args->init_member;
    o.extra_csv = args->extra;
    o.threads = args->threads;
    o.epochs = args->epochs;
    o.batch = args->batch;
    o.seed = args->seed;
    o.compositions = args->compositions;
    o.short_parts = args->short_parts;
    o.shared_places = args->shared_places;
    o.either = args->either;
    o.synthetic_reused_places = args->reused_places;
    o.synthetic_choice_parts = args->choice_parts;
    o.synthetic_counted_steps = args->counted_steps;
    o.synthetic_stays = args->stays;
    o.synthetic_revisits = args->revisits;
    o.synthetic_afterthoughts = args->afterthoughts;
    o.clause_lists = args->clause_lists;
    o.period_lists = args->period_lists;
    o.postposed_clauses = args->postposed_clauses;
    o.reversed_lists = args->reversed_lists;
    o.human_repeat = args->repeat;
    o.synthetic = args->synthetic;
    o.min_type_examples = args->min_type;
    o.validation = args->validation;
    o.validation_types = args->validation_types;
    o.vectors = args->vectors.empty() ? project_home() + "/.cache/lexicon/vectors.bin" : args->vectors;
    o.style = args->style == "raw" ? nlp::target_style::raw : nlp::target_style::macro;
    using factoring = training::train_options::factoring;
    o.factored_output = args->factored == "average" ? factoring::average
                        : args->factored == "sum"   ? factoring::sum
                                                    : factoring::none;
    o.operator_factors = args->operator_factors;
    o.open_untargeted = args->open_untargeted;
    o.open_bias = args->open_bias;
    o.progress = !args->no_progress;
    return training::train_lifted(o, std::cerr);
#else
    (void)args;
    (void)lifted;
    (void)fixture;
    no_training();
#endif
  };
  return c;
}

}  // namespace lang2ltl::apps
