// SPDX-License-Identifier: MIT
// `lang2ltl data`: the lifted dataset, the paper's holdout splits, and synthetic commands.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "commands.hh"
#include "lang2ltl/data/jsonl.hh"
#include "lang2ltl/data/lifted_dataset.hh"
#include "lang2ltl/data/splits.hh"
#include "lang2ltl/data/synthetic.hh"
#include "lang2ltl/ltl/patterns.hh"
#include "lang2ltl/nlp/rer_corpus.hh"
#include <filesystem>
#include <nlohmann/json.hpp>

namespace lang2ltl::apps {

namespace {

struct data_args {
  std::string csv;         // the lifted CSV
  std::string splits_dir;  // folder of <split>.test.tsv.gz
  std::string out = "-";
  bool tsv = false;
  // split
  std::string split;
  bool train = false;
  bool test = false;
  bool strict = false;
  bool held_out = false;
  bool punctuated = false;
  // synth
  std::size_t n = 1000;
  std::uint64_t seed = 1;
  std::string exclude_split;
  std::string exclude_types;
  std::string exclude_pairs;
  std::string only_types;
  std::string letters;
  double compositions = 0;
  double choice_parts = 0;
  double counted_steps = 0;
  double stays = 0;
  double revisits = 0;
  double afterthoughts = 0;
  int max_props = 5;
  int max_count = 12;
  bool punct = false;
  bool no_fillers = false;
  bool in_order = false;
  // stats
  std::size_t samples = 2000;
  // ground
  std::string landmarks_dir;
  std::string cities = "held-out";
  std::string sentences = "eval";
  int passes = 2;
};

std::string default_csv() {
  return project_home() + "/../shared/data/lang2ltl_lifted/symbolic_batch12_noperm.csv";
}

std::string default_splits_dir() { return project_home() + "/../shared/data/lang2ltl_lifted/splits"; }

std::vector<data::lifted_example> load_csv(const std::string& path) {
  auto p = data::parse_lifted_csv(read_file_or_stdin(path));
  if (!p.ok()) throw usage_error(path + ": " + p.message());
  return std::move(p.value);
}

std::vector<data::split_row> load_split(const std::string& dir, const std::string& name) {
  const auto names = data::split_names();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
    throw usage_error("unknown split '" + name + "' (one of: " + all + ")");
  }
  const std::string path = dir + "/" + name + ".test.tsv.gz";
  auto p = data::parse_split_tsv(data::gunzip(read_file_or_stdin(path)));
  if (!p.ok()) throw usage_error(path + ": " + p.message());
  return std::move(p.value);
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

/// Writes to --out (or stdout for "-").
class output {
 public:
  explicit output(const std::string& path) {
    if (path != "-") {
      file_.open(path, std::ios::binary);
      if (!file_) throw usage_error(path + ": cannot write");
    }
  }
  std::ostream& os() { return file_.is_open() ? file_ : std::cout; }
  void finish(const std::string& path) {
    os().flush();
    if (!os()) throw usage_error(path + ": write error");
  }

 private:
  std::ofstream file_;
};

std::string join(const std::vector<std::string>& v, char sep) {
  std::string out;
  for (const auto& s : v) {
    if (!out.empty()) out += sep;
    out += s;
  }
  return out;
}

void write_examples(const std::vector<data::lifted_example>& rows, const data_args& a,
                    const std::string& source) {
  output out(a.out);
  auto& os = out.os();
  if (a.tsv) {
    os << "pattern_type\tprops\tutterance\tltl\tcsv_row\n";
    for (const auto& e : rows) {
      os << e.pattern_type << '\t' << join(e.props, ' ') << '\t' << e.utterance << '\t' << e.ltl
         << '\t' << e.csv_row << '\n';
    }
  } else {
    for (const auto& e : rows) os << data::to_json_line(data::to_record(e, source)) << '\n';
  }
  out.finish(a.out);
}

int run_expand(const data_args& a) {
  const auto rows = load_csv(a.csv);
  const auto all = data::expand_permutations(rows);
  write_examples(all, a, "csv");
  std::cerr << "lang2ltl data expand: " << rows.size() << " CSV rows -> " << all.size()
            << " rows\n";
  return exit_ok;
}

int run_split(const data_args& a) {
  const auto rows = load_csv(a.csv);
  const auto test = load_split(a.splits_dir, a.split);
  const auto dups = a.strict ? data::duplicates::drop_all : data::duplicates::as_paper;
  if (a.held_out) {
    const auto h = data::held_out_by(rows, test);
    output out(a.out);
    out.os() << "protocol\t" << data::to_string(data::holdout_of(a.split)) << '\n';
    for (const auto& t : h.pattern_types) out.os() << "type\t" << t << '\n';
    for (const auto& [t, n] : h.pattern_n) out.os() << "pair\t" << t << '\t' << n << '\n';
    out.finish(a.out);
    return exit_ok;
  }
  if (a.train) {
    const auto train = data::training_set(rows, test, dups);
    write_examples(train, a, "split " + a.split + " train");
    std::cerr << "lang2ltl data split: " << a.split << " training set: " << train.size()
              << " rows (test set: " << test.size() << ")\n";
    return exit_ok;
  }
  // The test set, with props rebuilt from the CSV row and prop_perm; with --punctuated, the
  // utterance of the punctuated CSV's row, its letters permuted the same way.
  std::vector<data::lifted_example> punctuated;
  if (a.punctuated) {
    const auto path = (std::filesystem::path(a.csv).parent_path() /
                       "symbolic_batch12_noperm_pun.csv").string();
    punctuated = load_csv(path);
    if (punctuated.size() != rows.size())
      throw usage_error(path + ": " + std::to_string(punctuated.size()) + " rows, but " + a.csv +
                        " has " + std::to_string(rows.size()));
  }
  std::vector<data::lifted_example> out_rows;
  out_rows.reserve(test.size());
  for (const auto& r : test) {
    data::lifted_example e;
    e.pattern_type = r.pattern_type;
    e.utterance = r.utterance;
    e.ltl = r.ltl;
    e.csv_row = r.csv_row;
    if (r.csv_row >= 0 && static_cast<std::size_t>(r.csv_row) < rows.size()) {
      std::map<std::string, std::string, std::less<>> subst;
      std::istringstream perm(r.prop_perm);
      std::string letter;
      std::size_t i = 0;
      const auto letters = data::paper_letters();
      while (perm >> letter && i < letters.size()) subst.emplace(std::string(letters[i++]), letter);
      for (const auto& p : rows[static_cast<std::size_t>(r.csv_row)].props) {
        auto it = subst.find(p);
        e.props.push_back(it == subst.end() ? p : it->second);
      }
      if (a.punctuated)
        e.utterance = data::permuted_utterance(punctuated[static_cast<std::size_t>(r.csv_row)], r);
    }
    out_rows.push_back(std::move(e));
  }
  write_examples(out_rows, a, "split " + a.split + " test");
  std::cerr << "lang2ltl data split: " << a.split << " test set: " << out_rows.size()
            << " rows\n";
  return exit_ok;
}

data::synth_options synth_options_of(const data_args& a) {
  data::synth_options o;
  o.composition_rate = a.compositions;
  o.choice_parts = a.choice_parts;
  o.counted_steps = a.counted_steps;
  o.stays = a.stays;
  o.revisits = a.revisits;
  o.afterthoughts = a.afterthoughts;
  o.max_props = a.max_props;
  o.max_count = a.max_count;
  o.punctuation = a.punct;
  o.fillers = !a.no_fillers;
  o.letters_in_order = a.in_order;
  if (!a.letters.empty()) {
    o.letters.clear();
    for (char c : a.letters) {
      if (c == ',' || c == ' ') continue;
      o.letters.emplace_back(1, c);
    }
  }
  for (const auto& t : split_commas(a.exclude_types)) o.exclude_types.insert(t);
  for (const auto& t : split_commas(a.only_types)) o.only_types.insert(t);
  for (const auto& pair : split_commas(a.exclude_pairs)) {
    const auto colon = pair.find(':');
    if (colon == std::string::npos) throw usage_error("--exclude wants PATTERN:N, got " + pair);
    o.exclude_pattern_n.insert({pair.substr(0, colon), std::stoi(pair.substr(colon + 1))});
  }
  if (!a.exclude_split.empty()) {
    const auto rows = load_csv(a.csv);
    const auto test = load_split(a.splits_dir, a.exclude_split);
    data::exclude_held_out(o, data::held_out_by(rows, test));
  }
  return o;
}

int run_synth(const data_args& a) {
  if (a.compositions < 0 || a.compositions > 1) {
    throw usage_error("data synth: --compositions must lie in [0, 1]");
  }
  if (a.choice_parts < 0 || a.choice_parts > 1) {
    throw usage_error("data synth: --choice-parts must lie in [0, 1]");
  }
  if (a.counted_steps < 0 || a.counted_steps > 1) {
    throw usage_error("data synth: --counted-steps must lie in [0, 1]");
  }
  if (a.stays < 0 || a.stays > 1) {
    throw usage_error("data synth: --stays must lie in [0, 1]");
  }
  if (a.revisits < 0 || a.revisits > 1) {
    throw usage_error("data synth: --revisits must lie in [0, 1]");
  }
  if (a.afterthoughts < 0 || a.afterthoughts > 1) {
    throw usage_error("data synth: --afterthoughts must lie in [0, 1]");
  }
  data::synthesizer gen(synth_options_of(a));
  const auto rows = gen.generate(a.n, a.seed);
  write_examples(rows, a, "synth seed=" + std::to_string(a.seed));
  std::cerr << "lang2ltl data synth: " << rows.size() << " commands (seed " << a.seed << ")\n";
  return exit_ok;
}

int run_stats(const data_args& a) {
  const auto rows = load_csv(a.csv);
  const auto all = data::expand_permutations(rows);
  std::map<std::pair<std::string, int>, std::pair<int, int>> counts;
  for (const auto& e : rows) ++counts[{e.pattern_type, data::num_props(e)}].first;
  for (const auto& e : all) ++counts[{e.pattern_type, data::num_props(e)}].second;
  auto& os = std::cout;
  os << "# Lifted dataset: " << rows.size() << " rows, " << all.size()
     << " after permutation expansion\n\npattern_type\tn\tcsv_rows\texpanded_rows\n";
  for (const auto& [k, v] : counts) {
    os << k.first << '\t' << k.second << '\t' << v.first << '\t' << v.second << '\n';
  }
  data::synth_options o = synth_options_of(a);
  data::synthesizer gen(o);
  os << "\n# Synthetic grammar: surface forms per (pattern, n), letters fixed.\n"
     << "# derivations = exact count from the grammar (upper bound on distinct strings);\n"
     << "# distinct = distinct strings in " << a.samples << " samples (lower bound).\n\n"
     << "pattern_type\tn\tderivations\tdistinct_sampled\n";
  for (const auto& [p, n] : gen.allowed_pairs()) {
    const auto sc = gen.count_surface_forms(p, n, a.samples, a.seed);
    os << ltl::pattern_name(p) << '\t' << n << '\t' << std::setprecision(3) << std::scientific
       << sc.derivations << std::defaultfloat << '\t' << sc.distinct_sampled << '\n';
  }
  return exit_ok;
}

// Grounded commands over city landmark databases, for the whole-system evaluation: the lifted
// sentences of one part of the CSV (rows the RER never trained on, or a split's test rows)
// filled with referring expressions of one half of the databases. Each line also names its map.
int run_ground(const data_args& a) {
  const std::string dir = a.landmarks_dir.empty()
                              ? project_home() + "/../shared/data/osm_landmarks"
                              : a.landmarks_dir;
  auto dbs = nlp::rer::load_databases(dir);
  if (dbs.empty()) throw usage_error("--landmarks: no *.json landmark database in " + dir);
  std::vector<std::string> names;
  for (const auto& d : dbs) names.push_back(d.name);
  const auto halves = nlp::rer::split_databases(names);
  std::vector<nlp::rer::database> chosen;
  for (auto& d : dbs) {
    const auto& half = a.cities == "train" ? halves.train : halves.held_out;
    if (a.cities == "all" || std::find(half.begin(), half.end(), d.name) != half.end())
      chosen.push_back(std::move(d));
  }
  // The punctuated CSV has the same rows as the plain one, with the commas people typed.
  const std::string csv = std::filesystem::path(a.csv).parent_path().string() +
                          "/symbolic_batch12_noperm_pun.csv";
  auto lifted = nlp::rer::load_lifted_split(csv);
  std::vector<data::lifted_example> sentences;
  if (a.sentences == "eval" || a.sentences == "all") sentences = lifted.eval;
  if (a.sentences == "train" || a.sentences == "all")
    sentences.insert(sentences.end(), lifted.train.begin(), lifted.train.end());
  if (sentences.empty()) {  // a split name: the CSV rows its test set names
    const auto test = load_split(a.splits_dir, a.sentences);
    std::set<int> rows;
    for (const auto& r : test) rows.insert(r.csv_row);
    for (auto* part : {&lifted.train, &lifted.eval})
      for (const auto& e : *part)
        if (rows.count(e.csv_row)) sentences.push_back(e);
    std::sort(sentences.begin(), sentences.end(),
              [](const auto& x, const auto& y) { return x.csv_row < y.csv_row; });
  }
  const auto cmds = nlp::rer::generate_corpus(chosen, sentences,
                                              {.passes = a.passes, .seed = a.seed});
  std::map<std::string, std::string> map_path;
  for (const auto& d : chosen)
    map_path["grounded " + d.name] =
        std::filesystem::weakly_canonical(std::filesystem::path(dir) / (d.name + ".json")).string();
  output out(a.out);
  for (const auto& c : cmds) {
    auto j = nlohmann::json::parse(data::to_json_line(c.rec));
    j["map"] = map_path.at(c.rec.source);
    out.os() << j.dump() << '\n';
  }
  out.finish(a.out);
  std::cerr << "lang2ltl data ground: " << cmds.size() << " commands, " << sentences.size()
            << " sentences x " << chosen.size() << " databases x " << a.passes << " passes\n";
  return exit_ok;
}

constexpr const char* k_help =
    "Dataset tools. The lifted dataset is the Lang2LTL paper's CSV (1,156 human commands over "
    "placeholder letters a b c d h); `expand` makes every permutation of the letters (49,655 "
    "rows). The 15 holdout splits are the shared gzip TSV test sets; `split` writes a split's "
    "test set or training set (the CSV rows no test row names, expanded). `synth` writes "
    "commands from this project's English grammar for the 15 patterns and their compositions. "
    "Output is JSON Lines (one record per command: text, ltl, pattern_type, patterns, props, "
    "source, csv_row) unless --tsv.";

}  // namespace

command add_data(CLI::App& root) {
  command c;
  auto a = std::make_shared<data_args>();
  a->csv = default_csv();
  a->splits_dir = default_splits_dir();
  c.app = root.add_subcommand("data", "Lifted dataset, holdout splits and synthetic commands");
  c.app->description(k_help);
  c.app->require_subcommand(1);

  auto add_common = [&](CLI::App* s) {
    s->add_option("--csv", a->csv, "the lifted CSV (default: " + default_csv() + ")");
    s->add_option("--out,-o", a->out, "output file (default: standard output)");
    s->add_flag("--tsv", a->tsv,
                "TSV (pattern_type, props, utterance, ltl, csv_row) instead of JSON Lines");
    s->footer(std::string(exit_codes_help));
  };

  auto* expand = c.app->add_subcommand(
      "expand", "Every letter permutation of the CSV rows (49,655 rows); count on stderr");
  add_common(expand);

  auto* split = c.app->add_subcommand(
      "split", "A holdout split's test set (default) or training set");
  add_common(split);
  split->add_option("name", a->split,
                    "utt_0.2_{0,1,2,42,111}, ltl_formula_9_42_fold{0..4} or "
                    "ltl_type_3_42_fold{0..4}")
      ->required();
  split->add_option("--splits-dir", a->splits_dir,
                    "folder of NAME.test.tsv.gz (default: " + default_splits_dir() + ")");
  auto* train = split->add_flag("--train", a->train, "write the training set");
  auto* test = split->add_flag("--test", a->test, "write the test set (the default)");
  train->excludes(test);
  split->add_flag("--strict", a->strict,
                  "training set: also drop CSV rows that repeat a tested utterance and formula "
                  "(the paper kept such copies in utterance holdouts)");
  split->add_flag("--punctuated", a->punctuated,
                  "test set: each command as people typed it, with its punctuation (the "
                  "utterance of symbolic_batch12_noperm_pun.csv, beside --csv, letters permuted "
                  "as the test row's); the shared test sets carry none")
      ->excludes(train);
  split->add_flag("--held-out", a->held_out,
                  "print what the split keeps out of training: 'type T' and 'pair T N' lines");

  auto* synth = c.app->add_subcommand("synth", "Synthetic lifted commands from our grammar");
  add_common(synth);
  synth->add_option("--n", a->n, "number of commands (default 1000)");
  synth->add_option("--seed", a->seed, "random seed (default 1); same seed, same output");
  synth->add_option("--exclude-split", a->exclude_split,
                    "never produce what this split holds out of training ((pattern, n) pairs "
                    "and pattern types)");
  synth->add_option("--splits-dir", a->splits_dir, "folder of the split files");
  synth->add_option("--exclude-types", a->exclude_types, "comma-separated pattern types to omit");
  synth->add_option("--exclude", a->exclude_pairs,
                    "comma-separated PATTERN:N pairs to omit (e.g. visit:3,wait:2)");
  synth->add_option("--only-types", a->only_types, "comma-separated pattern types to keep");
  synth->add_option("--compositions", a->compositions,
                    "share of commands composed of 2-3 patterns, 0..1 (default 0)");
  synth->add_option("--choice-parts", a->choice_parts,
                    "chance that a visit of several places inside a composition is said as a "
                    "choice (\"go to a or b and never go to c\"); also draws sequences with a "
                    "choice for a step, 0..1 (default 0)");
  synth->add_option("--counted-steps", a->counted_steps,
                    "chance that a sequence of two places is said with a counted last step "
                    "(\"go to a , then b twice\"), alone or in a composition, 0..1 (default 0)");
  synth->add_option("--stays", a->stays,
                    "chance that a visit of one place is said with the robot staying there "
                    "(\"go to a and stay there\": F G a), 0..1 (default 0)");
  synth->add_option("--revisits", a->revisits,
                    "chance that a sequence of two or three places alone comes back to one of "
                    "them (\"go to a , then b , then come back to a\"), 0..1 (default 0)");
  synth->add_option("--afterthoughts", a->afterthoughts,
                    "chance that an order or a count is said after the places (\"go to a and b "
                    ", but visit b first\", \"go to a , but only once\"), 0..1 (default 0)");
  synth->add_option("--max-props", a->max_props, "most propositions of list patterns (default 5)");
  synth->add_option("--max-count", a->max_count,
                    "largest visit count of restricted avoidances (default 12)");
  synth->add_option("--letters", a->letters,
                    "placeholder letters to use, e.g. abcdh (default: a b c d h j k l n o p q r s "
                    "y z)");
  synth->add_flag("--in-order", a->in_order, "take letters in the given order, not at random");
  synth->add_flag("--punct", a->punct, "keep commas and periods (default: the dataset's style)");
  synth->add_flag("--no-fillers", a->no_fillers, "no politeness, openers or sign-offs");

  auto* stats = c.app->add_subcommand(
      "stats", "Rows per (pattern, n) in the CSV and its expansion; grammar surface forms");
  stats->add_option("--csv", a->csv, "the lifted CSV");
  stats->add_option("--samples", a->samples,
                    "samples per (pattern, n) for the distinct-string estimate (default 2000)");
  stats->add_option("--seed", a->seed, "random seed of the estimate (default 1)");
  stats->add_option("--max-count", a->max_count, "largest visit count listed (default 12)");
  stats->add_option("--max-props", a->max_props, "most propositions listed (default 5)");
  stats->add_flag("--no-fillers", a->no_fillers,
                  "count the pattern grammar alone (no politeness, openers or sign-offs)");
  stats->footer(std::string(exit_codes_help));

  auto* ground = c.app->add_subcommand(
      "ground",
      "Grounded commands for the whole-system evaluation: lifted sentences filled with "
      "referring expressions of city landmark databases (JSONL records with gold spans, "
      "groundings and formula, plus the \"map\" each command is meant for)");
  ground->add_option("--csv", a->csv, "the lifted CSV (its folder holds the punctuated copy)");
  ground->add_option("--out,-o", a->out, "output file (default: standard output)");
  ground->add_option("--landmarks", a->landmarks_dir,
                     "folder of landmark databases (default: ../shared/data/osm_landmarks)");
  ground->add_option("--cities", a->cities,
                     "held-out (default: the half the RER tagger never trained on), train or all")
      ->check(CLI::IsMember({"held-out", "train", "all"}));
  ground->add_option("--sentences", a->sentences,
                     "eval (default: CSV rows the tagger never trained on), train, all, or a "
                     "split name (the CSV rows of its test set, e.g. utt_0.2_0)");
  ground->add_option("--splits-dir", a->splits_dir, "folder of the split files");
  ground->add_option("--passes", a->passes, "groundings of each sentence per database (default 2)")
      ->check(CLI::Range(1, 100));
  ground->add_option("--seed", a->seed, "random seed (default 1)");
  ground->footer(std::string(exit_codes_help));

  c.run = [a, expand, split, synth, stats, ground]() -> int {
    if (ground->parsed()) return run_ground(*a);
    if (expand->parsed()) return run_expand(*a);
    if (split->parsed()) return run_split(*a);
    if (synth->parsed()) return run_synth(*a);
    if (stats->parsed()) return run_stats(*a);
    throw usage_error("data: expected a subcommand (expand, split, synth, stats, ground)");
  };
  return c;
}

}  // namespace lang2ltl::apps
