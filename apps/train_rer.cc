// SPDX-License-Identifier: MIT
// `lang2ltl train rer`: retrains the referring-expression tagger (models/rer/tagger.bin) on
// grounded commands generated over the training half of the city databases and the indoor
// maps, then reports its accuracy on the held-out half. Needs no training build (the tagger is
// an averaged perceptron of our own).
#include <algorithm>
#include <chrono>
#include <map>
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
  auto dbs = rer::load_databases(data + "/osm_landmarks");
  std::vector<std::string> names;
  for (const auto& d : dbs) names.push_back(d.name);
  const auto halves = rer::split_databases(names);
  std::vector<rer::database> held;
  for (auto& d : dbs)
    if (std::find(halves.held_out.begin(), halves.held_out.end(), d.name) != halves.held_out.end())
      held.push_back(std::move(d));
  const auto cmds = rer::generate_corpus(held, rer::load_lifted_split(csv).eval,
                                         {.passes = a.eval_passes, .seed = 4242});
  std::map<std::string, nlp::reg::grounder> grounders;
  for (const auto& d : held) grounders.emplace("grounded " + d.name, nlp::reg::grounder(d.map, res));
  std::size_t alone = 0, checked = 0;
  for (const auto& c : cmds) {
    const auto gold = rer::to_example(c);
    auto found = t.find(c.rec.text);
    alone += rer::same_spans(found, gold.spans);
    nlp::reg::cross_check(c.rec.text, found, grounders.at(c.rec.source));
    checked += rer::same_spans(found, gold.spans);
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, cmds.size()));
  std::cout << "held-out cities (" << cmds.size() << " commands): RER " << 100.0 * alone / n
            << " % alone, " << 100.0 * checked / n << " % with the map check\n";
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
