// SPDX-License-Identifier: MIT
// `lang2ltl train rer`: retrains the referring-expression tagger (models/rer/tagger.bin) on
// grounded commands generated over the training half of the city databases and the indoor
// maps, then reports its accuracy on the held-out half. Needs no training build (the tagger is
// an averaged perceptron of our own).
#include <chrono>
#include <filesystem>
#include <iostream>

#include "commands.hh"
#include "lang2ltl/nlp/reg.hh"
#include "lang2ltl/nlp/rer_corpus.hh"

namespace lang2ltl::apps {

namespace {

struct rer_args {
  std::string data, out, lexicon;
  int epochs = 10;
  unsigned long seed = 1;
  int eval_passes = 2;
};

int run_train_rer(const rer_args& a) {
  namespace rer = nlp::rer;
  const std::string data = a.data.empty() ? project_home() + "/../shared/data" : a.data;
  const std::string out = a.out.empty() ? project_home() + "/models/rer/tagger.bin" : a.out;
  const std::string lexdir = a.lexicon.empty() ? project_home() + "/.cache/lexicon" : a.lexicon;
  std::vector<std::string> warnings;
  const auto res = nlp::reg::load_resources(lexdir, &warnings);
  for (const auto& w : warnings) std::cerr << "lang2ltl: warning: " << w << "\n";
  const nlp::lexicon no_lexicon;
  const nlp::embeddings no_vectors;
  rer::city_tagger_recipe recipe;
  recipe.seed = a.seed;
  recipe.training.epochs = a.epochs;
  recipe.training.on_epoch = [&](int e, double err) {
    std::cerr << "\rtrain rer: epoch " << e << "/" << a.epochs << "  token error "
              << err << std::flush;
  };
  const auto t0 = std::chrono::steady_clock::now();
  rer::city_tagger_report report;
  const std::string csv = data + "/lang2ltl_lifted/symbolic_batch12_noperm_pun.csv";
  auto t = rer::train_city_tagger(data + "/osm_landmarks", data + "/maps", csv,
                                  res.vectors ? *res.vectors : no_vectors,
                                  res.lex ? *res.lex : no_lexicon, recipe, &report);
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cerr << "\n";
  std::filesystem::create_directories(std::filesystem::path(out).parent_path());
  rer::save_tagger(t, out);
  std::cout << "trained on " << report.commands << " commands over " << report.databases.size()
            << " databases in " << secs << " s; " << t.num_weights() << " weights -> " << out
            << "\n";

  // Held-out check: evaluation sentences over the held-out cities, with the map check.
  const auto dbs = rer::load_databases(data + "/osm_landmarks");
  const auto cmds = rer::held_out_commands(dbs, csv, a.eval_passes, 4242);
  const auto acc = rer::score_tagger(t, cmds, dbs, res);
  std::cout << "held-out cities (" << acc.commands << " commands): RER " << 100.0 * acc.alone
            << " % alone, " << 100.0 * acc.with_map_check << " % with the map check\n";
  return exit_ok;
}

}  // namespace

command add_train_rer(CLI::App& train) {
  command c;
  auto a = std::make_shared<rer_args>();
  c.app = train.add_subcommand(
      "rer",
      "Retrain the referring-expression tagger (models/rer/tagger.bin) on generated grounded "
      "commands over the training half of the city databases and the indoor maps; prints its "
      "accuracy on the held-out half. A few minutes on one core; no training build needed.");
  c.app->add_option("--data", a->data, "the shared data folder (default ../shared/data)");
  c.app->add_option("--out", a->out, "the weights file to write (default models/rer/tagger.bin)");
  c.app->add_option("--lexicon", a->lexicon, "folder of lexicon.txt and vectors.bin");
  c.app->add_option("--epochs", a->epochs, "perceptron epochs (default 10)")->check(CLI::Range(1, 100));
  c.app->add_option("--seed", a->seed, "random seed (default 1)");
  c.app->add_option("--eval-passes", a->eval_passes, "groundings per held-out sentence and city")
      ->check(CLI::Range(1, 20));
  c.run = [a]() -> int { return run_train_rer(*a); };
  return c;
}

}  // namespace lang2ltl::apps
