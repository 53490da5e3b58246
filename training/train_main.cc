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
#include <sstream>
#include <unordered_map>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/data/splits.hh"
#include "lang2ltl/nlp/lifted_translator.hh"
#include "train_lifted.hh"

namespace {

// Exact-match accuracy (a lower bound of equivalence accuracy) of a model on a split's test rows.
int score(const std::string& data_dir, const std::string& model, const std::string& split, int beam) {
  using namespace lang2ltl;
  std::ifstream in(data_dir + "/lang2ltl_lifted/splits/" + split + ".test.tsv.gz", std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  auto rows = data::parse_split_tsv(data::gunzip(s.str()));
  if (!rows.ok()) throw std::runtime_error(rows.message());
  auto tr = nlp::load_lifted_translator(model);
  std::unordered_map<std::string, std::string> memo;
  std::map<std::string, std::pair<int, int>> by_pattern;
  int ok = 0, paper = 0;
  for (const auto& r : rows.value) {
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
  std::cout << split << ": exact match " << ok << "/" << rows.value.size() << " = "
            << 100.0 * ok / rows.value.size() << " %  (paper model, equivalence: "
            << 100.0 * paper / rows.value.size() << " %)\n";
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
        int v = std::stoi(a.substr(eq + 1));
        if (k == "emb") o.emb = v;
        else if (k == "enc_hidden") o.enc_hidden = v;
        else if (k == "dec_hidden") o.dec_hidden = v;
        else if (k == "enc_layers") o.enc_layers = v;
        else if (k == "dec_layers") o.dec_layers = v;
        else if (k == "compositions") o.compositions = v;
        else if (k == "repeat") o.human_repeat = v;
        else if (k == "batch") o.batch = v;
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
