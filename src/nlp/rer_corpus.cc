// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/rer_corpus.hh"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/data/synthetic.hh"
#include "lang2ltl/maps/parse.hh"

namespace lang2ltl::nlp::rer {

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) report_io_error("cannot read '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::uint64_t mix(std::uint64_t a, std::string_view s) {
  std::uint64_t h = a ^ 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

}  // namespace

database_split split_databases(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  database_split s;
  for (std::size_t i = 0; i < names.size(); ++i) (i % 2 == 0 ? s.train : s.held_out).push_back(names[i]);
  return s;
}

std::vector<database> load_databases(const std::string& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  if (ec) report_io_error("cannot list '" + dir + "': " + ec.message());
  std::sort(files.begin(), files.end());
  std::vector<database> out;
  for (const auto& f : files) {
    auto parsed = maps::parse_semantic_map(read_file(f));
    if (!parsed) report_input_error(f + ": " + parsed.message());
    out.push_back({std::filesystem::path(f).stem().string(), std::move(parsed.value)});
  }
  return out;
}

std::vector<data::grounded_command> generate_corpus(std::span<const database> databases,
                                                    std::span<const data::lifted_example> lifted,
                                                    const corpus_options& options) {
  std::vector<data::grounded_command> out;
  for (const auto& db : databases) {
    if (db.map.num_landmarks() == 0) continue;
    data::grounded_options g = options.grounding;
    g.seed = mix(options.seed, db.name);
    data::grounded_generator gen(db.map.landmarks(), g);
    for (int pass = 0; pass < options.passes; ++pass)
      for (const auto& l : lifted)
        if (options.skip_adjacent && has_adjacent_placeholders(l)) continue;
        else if (auto c = gen.ground(l, "grounded " + db.name)) out.push_back(std::move(*c));
  }
  return out;
}

bool has_adjacent_placeholders(const data::lifted_example& e) {
  bool prev = false;
  std::size_t i = 0;
  const std::string& u = e.utterance;
  while (i < u.size()) {
    while (i < u.size() && u[i] == ' ') ++i;
    std::size_t j = u.find(' ', i);
    if (j == std::string::npos) j = u.size();
    if (j == i) break;
    std::string_view w(u.data() + i, j - i);
    bool ph = std::find(e.props.begin(), e.props.end(), w) != e.props.end();
    if (ph && prev) return true;
    // a placeholder followed by punctuation ("a,") is separated from what follows
    prev = ph;
    i = j;
  }
  return false;
}

example to_example(const data::grounded_command& g) {
  example e;
  e.text = g.rec.text;
  for (std::size_t k = 0; k < g.rec.spans.size(); ++k)
    if (k >= g.pronoun.size() || !g.pronoun[k]) e.spans.emplace_back(g.rec.spans[k].begin, g.rec.spans[k].end);
  return e;
}

lifted_split load_lifted_split(const std::string& csv_path, int holdout_mod) {
  auto rows = data::parse_lifted_csv(read_file(csv_path));
  if (!rows) report_input_error(csv_path + ": " + rows.message());
  lifted_split s;
  for (auto& r : rows.value) (is_eval_row(r.csv_row, holdout_mod) ? s.eval : s.train).push_back(std::move(r));
  return s;
}

std::vector<data::grounded_command> held_out_commands(std::span<const database> databases,
                                                      const std::string& lifted_csv, int passes,
                                                      std::uint64_t seed) {
  std::vector<std::string> names;
  for (const auto& d : databases) names.push_back(d.name);
  const auto halves = split_databases(names);
  std::vector<database> held;
  for (const auto& d : databases)
    if (std::find(halves.held_out.begin(), halves.held_out.end(), d.name) != halves.held_out.end())
      held.push_back(d);
  return generate_corpus(held, load_lifted_split(lifted_csv).eval,
                         {.passes = passes, .seed = seed});
}

rer_accuracy score_tagger(
    const tagger& t, std::span<const data::grounded_command> commands,
    std::span<const database> databases, const reg::resources& resources,
    const std::function<void(const data::grounded_command&, const std::vector<span>&)>& on_miss) {
  std::map<std::string, reg::grounder, std::less<>> grounders;
  for (const auto& d : databases) grounders.emplace("grounded " + d.name, reg::grounder(d.map, resources));
  std::size_t alone = 0, checked = 0;
  for (const auto& c : commands) {
    const auto gold = to_example(c);
    auto found = t.find(c.rec.text);
    alone += same_spans(found, gold.spans);
    reg::cross_check(c.rec.text, found, grounders.at(c.rec.source));
    const bool good = same_spans(found, gold.spans);
    checked += good;
    if (!good && on_miss) on_miss(c, found);
  }
  rer_accuracy a;
  a.commands = commands.size();
  const double n = static_cast<double>(std::max<std::size_t>(1, commands.size()));
  a.alone = static_cast<double>(alone) / n;
  a.with_map_check = static_cast<double>(checked) / n;
  return a;
}

tagger train_city_tagger(const std::string& landmarks_dir, const std::string& indoor_dir,
                         const std::string& lifted_csv, const embeddings& vectors,
                         const lexicon& lex, const city_tagger_recipe& recipe,
                         city_tagger_report* report) {
  auto dbs = load_databases(landmarks_dir);
  std::vector<std::string> names;
  for (const auto& d : dbs) names.push_back(d.name);
  const auto halves = split_databases(names);
  std::vector<database> train_dbs;
  for (auto& d : dbs)
    if (std::find(halves.train.begin(), halves.train.end(), d.name) != halves.train.end())
      train_dbs.push_back(std::move(d));
  if (!indoor_dir.empty())
    for (auto& d : load_databases(indoor_dir)) train_dbs.push_back(std::move(d));
  const auto lifted = load_lifted_split(lifted_csv);
  auto cmds = generate_corpus(train_dbs, lifted.train, {.passes = recipe.passes, .seed = recipe.seed});
  data::synthesizer synth({.composition_rate = recipe.composition_rate, .punctuation = true});
  const auto synthetic = synth.generate(recipe.synthetic, recipe.seed + 6);
  auto more = generate_corpus(train_dbs, synthetic, {.passes = 1, .seed = recipe.seed + 1});
  cmds.insert(cmds.end(), more.begin(), more.end());
  std::vector<example> examples;
  examples.reserve(cmds.size());
  for (const auto& c : cmds) examples.push_back(to_example(c));
  train_options options = recipe.training;
  options.classes = make_word_classes(vectors, lex);
  train_report tr;
  tagger t = train(examples, options, &tr);
  if (report) {
    report->databases.clear();
    for (const auto& d : train_dbs) report->databases.push_back(d.name);
    report->commands = cmds.size();
    report->training = tr;
  }
  return t;
}

word_class_table make_word_classes(const embeddings& vectors, const lexicon& lex,
                                   std::size_t max_words, int clusters) {
  word_class_table out;
  auto ids = cluster_words(vectors, max_words, clusters);
  for (std::size_t r = 0; r < ids.size(); ++r) {
    std::string w(vectors.word(static_cast<int>(r)));
    word_class c;
    c.cluster = static_cast<std::uint16_t>(ids[r] + 1);
    c.pos = static_cast<std::uint8_t>(lex.pos(w) | 16);
    out.emplace(std::move(w), c);
  }
  return out;
}

}  // namespace lang2ltl::nlp::rer
