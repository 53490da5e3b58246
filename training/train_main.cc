// SPDX-License-Identifier: MIT
// l2l-train: a minimal driver of training/ that builds without the rest of the app (for
// training machines); `lang2ltl train lifted` is the user-facing command with the same options.
//   l2l-train lifted DATA_DIR OUT WORK_DIR [SPLIT|-] [EPOCHS] [THREADS] [SEED] [resume] [raw] [KEY=VALUE...]
//   l2l-train tiny-fixture DIR
#include <iostream>
#include <string>

#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <unordered_map>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/data/splits.hh"
#include "lang2ltl/nlp/lifted_translator.hh"
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <vector>

#include "lang2ltl/automata/equivalence.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/recognize.hh"
#include "lang2ltl/model/weights.hh"
#include "lang2ltl/nlp/embeddings.hh"
#include "lang2ltl/nlp/pattern_classifier.hh"
#include "macro_factors.hh"
#include "oov_map.hh"
#include "train_lifted.hh"

namespace {

// The test rows of a split (DATA/lang2ltl_lifted/splits/SPLIT.test.tsv.gz).
std::vector<lang2ltl::data::split_row> test_rows(const std::string& data_dir, const std::string& split) {
  using namespace lang2ltl;
  const std::string path = data_dir + "/lang2ltl_lifted/splits/" + split + ".test.tsv.gz";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  auto rows = data::parse_split_tsv(data::gunzip(s.str()));
  if (!rows.ok()) throw std::runtime_error(path + ": " + rows.message());
  return std::move(rows.value);
}

// Exact-match accuracy (a lower bound of equivalence accuracy) of a model on a split's test rows.
int score(const std::string& data_dir, const std::string& model, const std::string& split, int beam) {
  using namespace lang2ltl;
  const auto rows = test_rows(data_dir, split);
  auto tr = nlp::load_lifted_translator(model);
  std::unordered_map<std::string, std::string> memo;
  std::map<std::string, std::pair<int, int>> by_pattern;
  int ok = 0, paper = 0;
  for (const auto& r : rows) {
    auto it = memo.find(r.utterance);
    if (it == memo.end()) it = memo.emplace(r.utterance, tr.translate(r.utterance, {.beam = beam}).ltl).first;
    bool good = it->second == r.ltl;
    ok += good;
    paper += r.t5_tcd_correct;
    auto& p = by_pattern[r.pattern_type + "/" + std::to_string(r.nprops)];
    p.first += good;
    p.second += 1;
    if (!good && std::getenv("L2L_SHOW_ERRORS"))
      std::cout << "WRONG\t" << r.utterance << "\t" << it->second << "\t" << r.ltl << "\n";
  }
  for (const auto& [k, v] : by_pattern)
    std::cout << k << "\t" << v.first << "/" << v.second << "\n";
  std::cout << split << ": exact match " << ok << "/" << rows.size() << " = "
            << 100.0 * ok / rows.size() << " %  (paper model, equivalence: "
            << 100.0 * paper / rows.size() << " %)\n";
  return 0;
}


using verdict_cache = std::map<std::pair<std::string, std::string>, bool>;

// Whether two LBT formulas have the same language (false when one does not parse), cached.
bool equivalent(lang2ltl::automata::language_checker& checker, verdict_cache& verdicts,
                const std::string& a, const std::string& b) {
  if (a == b) return true;
  const auto key = std::make_pair(a, b);
  if (auto v = verdicts.find(key); v != verdicts.end()) return v->second;
  auto f = lang2ltl::ltl::parse_lbt(a), g = lang2ltl::ltl::parse_lbt(b);
  const bool same = f.ok() && g.ok() && checker.are_equivalent(f.value, g.value);
  verdicts.emplace(key, same);
  if (checker.cache_size() > 20000) checker.clear_cache();
  return same;
}

// Equivalence accuracy of models on splits' test rows, as `lang2ltl eval lifted` scores them
// (semantic equivalence to the gold formula; a prediction that does not parse is a syntax
// error), by pattern and number of propositions, beside the paper model on the same rows.
// MODEL may contain {split}, replaced by each split's name.
int eval_splits(const std::string& data_dir, const std::string& model_pattern,
                const std::vector<std::string>& splits, const lang2ltl::nlp::decode_options& decoding) {
  using namespace lang2ltl;
  automata::language_checker checker;
  verdict_cache verdicts;
  struct tally { long ok = 0, paper = 0, n = 0; };
  std::map<std::string, tally> by_pattern, by_nprops;
  tally all;
  long syntax = 0;
  std::vector<double> accs;
  for (const auto& split : splits) {
    std::string model = model_pattern;
    if (auto at = model.find("{split}"); at != std::string::npos) model.replace(at, 7, split);
    const auto rows = test_rows(data_dir, split);
    auto tr = nlp::load_lifted_translator(model);
    std::unordered_map<std::string, nlp::lifted_translation> memo;
    tally t;
    const bool stats = std::getenv("L2L_BEAM_STATS") != nullptr;
    const bool show_beam = stats && std::getenv("L2L_SHOW_BEAM") != nullptr;
    long in_beam = 0;
    std::unique_ptr<std::ofstream> dump;
    if (const char* d = std::getenv("L2L_DUMP_BEAMS"))
      dump = std::make_unique<std::ofstream>(std::string(d) + "/" + split + ".tsv");
    for (const auto& r : rows) {
      auto it = memo.find(r.utterance);
      if (it == memo.end())
        it = memo.emplace(r.utterance, tr.translate(r.utterance, decoding)).first;
      const auto& reading = it->second;
      const auto same = [&](const std::string& ltl) {
        return equivalent(checker, verdicts, ltl, r.ltl);
      };
      const bool good = same(reading.ltl);
      if (!good && !ltl::parse_lbt(reading.ltl).ok()) ++syntax;  // a prediction that does not parse
      if (stats) {
        bool found = good;
        for (const auto& a : reading.alternatives) found = found || same(a.ltl);
        in_beam += found;
        if (!good && show_beam) {
          std::cout << "MISS\t" << r.pattern_type << "\t" << r.utterance << "\tgold " << r.ltl
                    << "\n    " << reading.log_prob << "\t" << reading.ltl << "\n";
          for (const auto& a : reading.alternatives)
            std::cout << "  " << (same(a.ltl) ? "* " : "  ") << a.log_prob << "\t" << a.ltl << "\n";
        }
      }
      for (auto* x : {&t, &all, &by_pattern[r.pattern_type], &by_nprops[std::to_string(r.nprops)]}) {
        x->ok += good;
        x->paper += r.t5_tcd_correct;
        x->n += 1;
      }
      if (dump) {
        // Every row's readings, for offline studies (training/studies/): split, csv_row,
        // pattern, nprops, utterance, clauses;backed_off;sentence_margin;sentence_correct;
        // sentence_ltl, then per reading log_prob;correct;patterns;formula, best first.
        auto kinds = [&](const std::string& ltl) {
          std::string k;
          auto f = ltl::parse_lbt(ltl);
          if (f.ok())
            for (const auto& in : ltl::recognize_single(f.value)) {
              auto s = ltl::to_string(in);
              s = s.substr(0, s.find('('));
              if (k.find(s) == std::string::npos) k += (k.empty() ? "" : ",") + s;
            }
          return k.empty() ? std::string("other") : k;
        };
        *dump << split << "\t" << r.csv_row << "\t" << r.pattern_type << "\t" << r.nprops << "\t"
              << r.utterance << "\t" << reading.clauses.size() << ";" << reading.backed_off << ";"
              << reading.sentence_margin << ";"
              << (reading.clauses.empty() ? 0 : int(same(reading.sentence_ltl))) << ";"
              << reading.sentence_ltl;
        *dump << "\t" << reading.log_prob << ";" << good << ";" << kinds(reading.ltl) << ";"
              << reading.ltl;
        for (const auto& a : reading.alternatives)
          *dump << "\t" << a.log_prob << ";" << same(a.ltl) << ";" << kinds(a.ltl) << ";" << a.ltl;
        *dump << "\n";
      }
      if (!good && std::getenv("L2L_SHOW_ERRORS"))
        std::cout << "WRONG\t" << r.pattern_type << "\t" << r.utterance << "\t" << reading.ltl
                  << "\t" << r.ltl << "\n";
    }
    if (stats)
      std::printf("%-26s gold among the beam's readings %6.2f %%\n", split.c_str(),
                  100.0 * in_beam / t.n);
    accs.push_back(100.0 * t.ok / t.n);
    std::printf("%-26s %6ld rows  ours %6.2f %%  paper %6.2f %%  (%s)\n", split.c_str(), t.n,
                100.0 * t.ok / t.n, 100.0 * t.paper / t.n, model.c_str());
    std::fflush(stdout);
  }
  auto show = [](const char* what, const std::map<std::string, tally>& m) {
    for (const auto& [k, v] : m)
      std::printf("  %-8s %-28s %6ld rows  ours %6.2f %%  paper %6.2f %%\n", what, k.c_str(), v.n,
                  100.0 * v.ok / v.n, 100.0 * v.paper / v.n);
  };
  show("pattern", by_pattern);
  show("nprops", by_nprops);
  double mean = 0;
  for (double a : accs) mean += a;
  mean /= static_cast<double>(accs.size());
  std::printf("ALL %zu splits: mean %.2f %%, row-weighted %.2f %% (paper %.2f %%), %ld rows, "
              "%ld syntax errors\n", splits.size(), mean, 100.0 * all.ok / all.n,
              100.0 * all.paper / all.n, all.n, syntax);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace lang2ltl;
  try {
    std::string what = argc > 1 ? argv[1] : "";
    if (what == "tiny-fixture" && argc == 3) {
      training::write_tiny_fixture(argv[2]);
      return 0;
    }
    if (what == "add-oov" && argc >= 5) {
      // add-oov IN OUT VECTORS [MAX_WORDS] [MIN_COSINE]
      auto w = model::load_weights(argv[2]);
      training::oov_map_options oo;
      if (argc > 5) oo.max_words = std::stoul(argv[5]);
      if (argc > 6) oo.min_cosine = std::stof(argv[6]);
      auto n = training::add_oov_map(w, nlp::load_embeddings(argv[4]), oo);
      model::save_weights(w, argv[3]);
      std::cerr << "wrote " << argv[3] << " with " << n << " oov_map entries\n";
      return 0;
    }
    if (what == "eval" && argc >= 5) {
      // eval DATA MODEL[{split}] SPLIT... [beam=N] [channel=W]
      std::vector<std::string> splits;
      nlp::decode_options decoding;
      for (int i = 4; i < argc; ++i) {
        std::string a = argv[i];
        if (a.rfind("beam=", 0) == 0) decoding.beam = std::stoi(a.substr(5));
        else if (a.rfind("channel=", 0) == 0) decoding.channel_weight = std::stof(a.substr(8));
        else if (a.rfind("pattern=", 0) == 0) decoding.pattern_weight = std::stof(a.substr(8));
        else splits.push_back(a);
      }
      return eval_splits(argv[2], argv[3], splits, decoding);
    }
    if (what == "bench" && argc >= 4) {
      // bench MODEL FILE [BEAM] [CHANNEL_WEIGHT]: per-command wall time of translate() on one thread over the
      // utterances of FILE (evalfile format or one command per line), after one warm-up pass
      auto t0 = std::chrono::steady_clock::now();
      auto tr = nlp::load_lifted_translator(argv[2]);
      double load_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      std::vector<std::string> cmds;
      std::ifstream in(argv[3]);
      for (std::string l; std::getline(in, l);) {
        std::vector<std::string> f;
        std::istringstream ls(l);
        for (std::string x; std::getline(ls, x, '\t');) f.push_back(x);
        if (!f.empty()) cmds.push_back(f.size() >= 3 ? f[2] : f[0]);
      }
      const nlp::decode_options decoding{
          .beam = argc > 4 ? std::stoi(argv[4]) : nlp::decode_options{}.beam,
          .channel_weight = argc > 5 ? std::stof(argv[5]) : nlp::decode_options{}.channel_weight};
      const int beam = decoding.beam;
      for (const auto& c : cmds) (void)tr.translate(c, decoding);
      std::vector<double> ms;
      std::clock_t c0 = std::clock();
      for (const auto& c : cmds) {
        auto a = std::chrono::steady_clock::now();
        (void)tr.translate(c, decoding);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
      }
      double cpu_ms = 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / static_cast<double>(cmds.size());
      std::sort(ms.begin(), ms.end());
      std::printf("%s: %zu commands, ensemble %zu, channel weight %g, beam %d: wall p50 %.3f ms, p99 %.3f ms, CPU %.3f ms/command, load %.1f ms\n",
                  argv[2], ms.size(), tr.ensemble_size(), static_cast<double>(decoding.channel_weight),
                  beam, ms[ms.size() / 2],
                  ms[std::min(ms.size() - 1, ms.size() * 99 / 100)], cpu_ms, load_ms);
      return 0;
    }
    if (what == "ensemble" && argc >= 4) {
      // ensemble OUT IN... : one file whose members are the given models (decoded together);
      // an input that is itself an ensemble contributes each of its members
      // (a file holds one pattern classifier: the first input's is kept)
      std::vector<model::weights> members;
      bool classifier = false;
      for (int i = 3; i < argc; ++i)
        for (auto& m : model::ensemble_members(model::load_weights(argv[i]))) {
          if (nlp::is_pattern_classifier(m)) {
            if (classifier) {
              std::cerr << "left out the pattern classifier of " << argv[i] << "\n";
              continue;
            }
            classifier = true;
          }
          members.push_back(std::move(m));
        }
      const model::weights out = model::make_ensemble(std::move(members));
      model::save_weights(out, argv[2]);
      auto tr = nlp::load_lifted_translator(argv[2]);  // checks it loads
      std::cerr << "wrote " << argv[2] << ": ensemble of " << tr.ensemble_size() << ", "
                << tr.channel_size() << " channel network(s)\n";
      return 0;
    }
    if (what == "classifier" && argc >= 5) {
      // classifier OUT MODEL CORPUS [EPOCHS] : MODEL with an arity-free pattern classifier
      // (nlp/pattern_classifier.hh) trained on CORPUS (a training run's WORK/corpus.tsv: pattern,
      // n, command tokens, program tokens) in place of any it had
      std::vector<nlp::pattern_example> examples;
      std::ifstream in(argv[4]);
      if (!in) throw std::invalid_argument(std::string("cannot read ") + argv[4]);
      auto words = [](const std::string& text) {
        std::vector<std::string> v;
        std::istringstream ws(text);
        for (std::string x; ws >> x;) v.push_back(x);
        return v;
      };
      std::size_t line = 0;
      for (std::string l; std::getline(in, l);) {
        ++line;
        std::vector<std::string> f;
        std::istringstream ls(l);
        for (std::string x; std::getline(ls, x, '\t');) f.push_back(x);
        if (f.size() != 4)
          throw std::invalid_argument(std::string(argv[4]) + ":" + std::to_string(line) +
                                      ": " + std::to_string(f.size()) +
                                      " tab-separated fields, expected 4 (pattern, n, "
                                      "command tokens, program tokens)");
        examples.push_back({words(f[2]), words(f[3])});
      }
      nlp::pattern_classifier_options co;
      if (argc > 5) co.epochs = std::stoi(argv[5]);
      const auto cls = nlp::train_pattern_classifier(examples, co);
      std::vector<model::weights> members;
      for (auto& m : model::ensemble_members(model::load_weights(argv[3])))
        if (!nlp::is_pattern_classifier(m)) members.push_back(std::move(m));
      members.push_back(cls.to_weights());
      model::save_weights(model::make_ensemble(std::move(members)), argv[2]);
      auto tr = nlp::load_lifted_translator(argv[2]);  // checks it loads
      if (!tr.has_pattern_classifier())
        throw std::logic_error(std::string(argv[2]) + " lost its pattern classifier");
      std::cerr << "wrote " << argv[2] << ": ensemble of " << tr.ensemble_size() << " and a pattern "
                << "classifier of " << cls.classes().size() << " classes, trained on "
                << examples.size() << " examples\n";
      return 0;
    }
    if (what == "member" && argc == 5) {
      // member OUT IN K : member K (0-based) of ensemble IN as a file of its own
      auto members = model::ensemble_members(model::load_weights(argv[3]));
      const auto k = static_cast<std::size_t>(std::stoul(argv[4]));
      if (k >= members.size())
        throw std::invalid_argument(std::string(argv[3]) + " has " + std::to_string(members.size()) + " members");
      model::save_weights(members[k], argv[2]);
      if (!nlp::is_channel_model(members[k]) && !nlp::is_pattern_classifier(members[k]))
        (void)nlp::load_lifted_translator(argv[2]);  // checks it loads
      std::cerr << "wrote " << argv[2] << ": member " << k << " of " << argv[3] << "\n";
      return 0;
    }
    if (what == "average" && (argc == 5 || argc == 6)) {
      // average OUT A B [T] : the network (1-T)·A + T·B (T 0.5 by default) for B fine-tuned
      // from A (model::average_networks)
      const float t = argc == 6 ? std::stof(argv[5]) : 0.5f;
      auto w = model::average_networks(model::load_weights(argv[3]), model::load_weights(argv[4]), t);
      model::save_weights(w, argv[2]);
      (void)nlp::load_lifted_translator(argv[2]);  // checks it loads
      std::cerr << "wrote " << argv[2] << ": " << (1 - t) << " of " << argv[3] << " and " << t << " of " << argv[4] << "\n";
      return 0;
    }
    if (what == "open-bias" && argc >= 6) {
      // open-bias OUT IN DELTA TOKEN... : IN with DELTA added to the output bias of the named
      // program tokens (the macros a factored type-fold model never saw), macro_factors.hh
      auto w = model::load_weights(argv[3]);
      std::vector<std::string> tokens(argv + 5, argv + argc);
      training::add_open_bias(w, std::stof(argv[4]), tokens);
      model::save_weights(w, argv[2]);
      (void)nlp::load_lifted_translator(argv[2]);  // checks it loads
      std::cerr << "wrote " << argv[2] << ": open bias " << argv[4] << " on " << tokens.size() << " token(s)\n";
      return 0;
    }
    if (what == "float16" && argc == 4) {
      // float16 OUT IN : IN with every tensor stored as float16 (half the bytes; docs/formats/weights.md)
      auto w = model::load_weights(argv[3]);
      model::store_as(w, model::tensor_storage::float16);
      model::save_weights(w, argv[2]);
      if (nlp::is_channel_model(w)) {
        (void)nlp::channel_model(std::make_shared<const model::weights>(model::load_weights(argv[2])));
        std::cerr << "wrote " << argv[2] << ": a channel network stored as float16\n";
        return 0;
      }
      auto tr = nlp::load_lifted_translator(argv[2]);  // checks it loads
      std::cerr << "wrote " << argv[2] << ": " << tr.ensemble_size() << " member(s) stored as float16\n";
      return 0;
    }
    if (what == "evalfile" && argc >= 4) {
      // evalfile MODEL FILE [BEAM] [CHANNEL_WEIGHT...]: FILE has PATTERN<TAB>N<TAB>UTTERANCE<TAB>LTL
      // lines (LTL may list readings that all count as right, joined by " || "); one score per
      // channel weight (the translator's default when none is given)
      auto tr = nlp::load_lifted_translator(argv[2]);
      std::vector<float> weights;
      for (int i = 5; i < argc; ++i) weights.push_back(std::stof(argv[i]));
      if (weights.empty()) weights.push_back(nlp::decode_options{}.channel_weight);
      for (const float weight : weights) {
        automata::language_checker checker;
        verdict_cache verdicts;
        std::ifstream in(argv[3]);
        int ok = 0, n = 0;
        for (std::string l; std::getline(in, l);) {
          std::vector<std::string> f;
          std::istringstream ls(l);
          for (std::string x; std::getline(ls, x, '\t');) f.push_back(x);
          if (f.size() < 4) continue;
          auto pred = tr.translate(f[2], {.beam = argc > 4 ? std::stoi(argv[4]) : nlp::decode_options{}.beam,
                                          .channel_weight = weight});
          bool good = false;
          for (std::size_t at = 0; !good && at != std::string::npos;) {
            const std::size_t bar = f[3].find(" || ", at);
            const std::string gold = f[3].substr(at, bar == std::string::npos ? bar : bar - at);
            good = equivalent(checker, verdicts, pred.ltl, gold);
            at = bar == std::string::npos ? bar : bar + 4;
          }
          ok += good;
          ++n;
          if (!good && std::getenv("L2L_SHOW_ERRORS")) {
            std::cout << "WRONG\t" << f[0] << "/" << f[1] << "\t" << f[2] << "\t";
            for (const auto& t : pred.program) std::cout << t << " ";
            std::cout << "\n";
          }
        }
        std::printf("%s: %d/%d = %.2f %% (channel weight %g)\n", argv[3], ok, n,
                    100.0 * ok / std::max(1, n), static_cast<double>(weight));
        std::fflush(stdout);
      }
      return 0;
    }
    if (what == "score" && argc >= 5)
      return score(argv[2], argv[3], argv[4], argc > 5 ? std::stoi(argv[5]) : 1);
    if (what == "lifted" && argc >= 5) {
      training::train_options o;
      o.data_dir = argv[2];
      o.out = argv[3];
      o.work_dir = argv[4];
      if (argc > 5 && std::string(argv[5]) != "-") o.split = argv[5];
      if (argc > 6) o.epochs = std::stoi(argv[6]);
      if (argc > 7) o.threads = std::stoi(argv[7]);
      if (argc > 8) o.seed = std::stoull(argv[8]);
      for (int i = 9; i < argc; ++i) {
        if (std::string(argv[i]) == "resume") o.resume = true;
        if (std::string(argv[i]) == "raw") o.style = nlp::target_style::raw;
        std::string a = argv[i];
        auto eq = a.find('=');
        if (eq == std::string::npos) continue;
        auto k = a.substr(0, eq);
        if (k == "synth_rate") { o.synthetic_composition_rate = std::stof(a.substr(eq + 1)); continue; }
        if (k == "reused_places") { o.synthetic_reused_places = std::stof(a.substr(eq + 1)); continue; }
        if (k == "choice_parts") { o.synthetic_choice_parts = std::stof(a.substr(eq + 1)); continue; }
        if (k == "counted_steps") { o.synthetic_counted_steps = std::stof(a.substr(eq + 1)); continue; }
        if (k == "stays") { o.synthetic_stays = std::stof(a.substr(eq + 1)); continue; }
        if (k == "revisits") { o.synthetic_revisits = std::stof(a.substr(eq + 1)); continue; }
        if (k == "afterthoughts") { o.synthetic_afterthoughts = std::stof(a.substr(eq + 1)); continue; }
        if (k == "short_parts") { o.short_parts = std::stof(a.substr(eq + 1)); continue; }
        if (k == "shared_places") { o.shared_places = std::stof(a.substr(eq + 1)); continue; }
        if (k == "either") { o.either = std::stof(a.substr(eq + 1)); continue; }
        if (k == "clause_lists") { o.clause_lists = std::stoi(a.substr(eq + 1)) != 0; continue; }
        if (k == "period_lists") { o.period_lists = std::stoi(a.substr(eq + 1)) != 0; continue; }
        if (k == "postposed") { o.postposed_clauses = std::stoi(a.substr(eq + 1)) != 0; continue; }
        if (k == "reversed_lists") { o.reversed_lists = std::stoi(a.substr(eq + 1)) != 0; continue; }
        if (k == "factored") {
          const auto v = a.substr(eq + 1);
          using f = training::train_options::factoring;
          if (v != "average" && v != "sum" && v != "none")
            throw std::invalid_argument("factored=" + v + ": expected average, sum or none");
          o.factored_output = v == "average" ? f::average : v == "sum" ? f::sum : f::none;
          continue;
        }
        if (k == "validation_types") {
          std::istringstream types(a.substr(eq + 1));
          for (std::string t; std::getline(types, t, ',');) o.validation_types.push_back(t);
          continue;
        }
        if (k == "operator_factors") { o.operator_factors = std::stoi(a.substr(eq + 1)) != 0; continue; }
        if (k == "open_untargeted") { o.open_untargeted = std::stoi(a.substr(eq + 1)) != 0; continue; }
        if (k == "channel") { o.channel = std::stoi(a.substr(eq + 1)) != 0; continue; }
        if (k == "classifier") { o.pattern_classifier = std::stoi(a.substr(eq + 1)) != 0; continue; }
        if (k == "open_bias") { o.open_bias = std::stof(a.substr(eq + 1)); continue; }
        if (k == "label_smoothing") { o.label_smoothing = std::stof(a.substr(eq + 1)); continue; }
        if (k == "dropout") { o.dropout = std::stof(a.substr(eq + 1)); continue; }
        if (k == "word_dropout") { o.word_dropout = std::stof(a.substr(eq + 1)); continue; }
        if (k == "lr") { o.lr = std::stof(a.substr(eq + 1)); continue; }
        if (k == "vectors") { o.vectors = a.substr(eq + 1); continue; }
        if (k == "init") { o.init = a.substr(eq + 1); continue; }
        if (k == "extra") { o.extra_csv.push_back(a.substr(eq + 1)); continue; }
        if (k == "oov_min_cosine") { o.oov_min_cosine = std::stof(a.substr(eq + 1)); continue; }
        int v = std::stoi(a.substr(eq + 1));
        if (k == "emb") o.emb = v;
        else if (k == "enc_hidden") o.enc_hidden = v;
        else if (k == "dec_hidden") o.dec_hidden = v;
        else if (k == "enc_layers") o.enc_layers = v;
        else if (k == "dec_layers") o.dec_layers = v;
        else if (k == "compositions") o.compositions = v;
        else if (k == "repeat") o.human_repeat = v;
        else if (k == "batch") o.batch = v;
        else if (k == "synthetic") o.synthetic = v;
        else if (k == "min_type") o.min_type_examples = v;
        else if (k == "validation") o.validation = v;
        else if (k == "oov_words") o.oov_words = v;
        else if (k == "init_member") o.init_member = v;
        else throw std::invalid_argument("unknown option " + k);
      }
      return training::train_lifted(o, std::cerr);
    }
    std::cerr << "usage: l2l-train lifted DATA OUT WORK [SPLIT|-] [EPOCHS] [THREADS] [SEED] "
                 "[resume] [raw] [KEY=VALUE...] | l2l-train tiny-fixture DIR\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "l2l-train: " << e.what() << "\n";
    return 2;
  }
}
