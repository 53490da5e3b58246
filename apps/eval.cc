// SPDX-License-Identifier: MIT
// `lang2ltl eval`: the evaluation harness. `eval lifted` scores lifted translations under the
// paper's holdout protocols and writes the Markdown/JSON report and the charts; `eval grounded`
// scores a grounded system's outputs on a JSONL set. All logic is in the eval stage.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "commands.hh"
#include "lang2ltl/data/jsonl.hh"
#include "lang2ltl/data/lifted_dataset.hh"
#include "lang2ltl/data/splits.hh"
#include "lang2ltl/eval/grounded.hh"
#include "lang2ltl/eval/lifted.hh"
#include "lang2ltl/eval/report.hh"
#include "lang2ltl/nlp/lifted_translator.hh"

namespace lang2ltl::apps {

namespace {

namespace fs = std::filesystem;

struct lifted_args {
  std::string source = "paper";
  std::vector<std::string> splits;
  bool all = false;
  unsigned threads = 0;
  std::string out;
  std::string data;
  bool progress = false;
  bool no_progress = false;
  bool json = false;
  bool check = false;
  bool no_charts = false;
  nlp::decode_options decode;
  std::size_t max_disagreements = 200;
};

struct grounded_args {
  std::string file;
  std::string predictions;
  std::string out;
  unsigned threads = 0;
  bool json = false;
};

std::string default_data_dir() {
  return project_home() + "/../shared/data";
}

// The shipped lifted translator trained on each split's training set
// (models/lifted_SPLIT.l2lw), run batched on `threads` threads (added by the nlp/model owner).
eval::prediction_source lifted_model_source(unsigned threads, const nlp::decode_options& decode) {
  eval::prediction_source s;
  s.name = "lang2ltl lifted translator (models/lifted_SPLIT.l2lw)";
  s.predict = [threads, decode](
                  std::string_view split, std::span<const data::split_row> rows) {
    const auto path = project_home() + "/models/lifted_" + std::string(split) + ".l2lw";
    if (!fs::exists(path))
      throw usage_error("eval lifted --source model: no shipped model for split " +
                        std::string(split) + " (" + path + "); train it with `lang2ltl train "
                        "lifted --split " + std::string(split) + "`");
    auto tr = nlp::load_lifted_translator(path);
    std::vector<std::string> cmds;
    cmds.reserve(rows.size());
    for (const auto& r : rows) cmds.push_back(r.utterance);
    std::vector<std::string> out;
    out.reserve(rows.size());
    for (auto& t : tr.translate_batch(cmds, threads, decode)) out.push_back(std::move(t.ltl));
    return out;
  };
  return s;
}

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// The source commit, when the project home is a git checkout (best effort, for provenance).
std::string source_commit() {
  const std::string cmd = "git -C '" + project_home() + "' rev-parse --short=12 HEAD 2>/dev/null";
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[128];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  if (!f)
    throw usage_error(path.string() + ": cannot write file");
  f << text;
  if (!f)
    throw usage_error(path.string() + ": write error");
}

// A one-line progress bar on stderr, redrawn in place.
class progress_bar {
 public:
  explicit progress_bar(bool enabled) : enabled_(enabled) {}

  void update(const std::string& label, std::size_t done, std::size_t total) {
    if (!enabled_)
      return;
    const int width = 30;
    const int filled = total ? static_cast<int>(width * done / total) : width;
    std::fprintf(stderr, "\r%-40.40s [%.*s%*s] %zu/%zu", label.c_str(), filled,
                 "##############################", width - filled, "", done, total);
    std::fflush(stderr);
    dirty_ = true;
  }

  void finish() {
    if (enabled_ && dirty_)
      std::fprintf(stderr, "\n");
    dirty_ = false;
  }

 private:
  bool enabled_;
  bool dirty_ = false;
};

std::string quote_arg(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

// Writes each chart's gnuplot script into `dir` and runs gnuplot on it (this spawns gnuplot).
// Returns the number of PNG files written; warns on stderr for each failure.
int render_charts(const std::vector<eval::chart>& charts, const fs::path& dir) {
  fs::create_directories(dir);
  int ok = 0;
  for (const auto& c : charts) {
    const fs::path gp = dir / (c.name + ".gp");
    const fs::path png = dir / (c.name + ".png");
    write_text(gp, eval::gnuplot_script(c, png.string()));
    const std::string cmd = "gnuplot " + quote_arg(gp.string()) + " 2>&1";
    std::string output;
    int rc = -1;
    if (FILE* p = ::popen(cmd.c_str(), "r")) {
      char buf[256];
      while (std::fgets(buf, sizeof buf, p)) output += buf;
      rc = ::pclose(p);
    }
    if (rc == 0 && fs::exists(png)) {
      ++ok;
    } else {
      std::cerr << "lang2ltl: warning: gnuplot failed on " << gp.string()
                << (output.empty() ? std::string() : ": " + output.substr(0, 300)) << "\n";
    }
  }
  return ok;
}

int run_lifted(const lifted_args& a, const std::string& command_line) {
  if (a.source != "paper" && a.source != "model") {
    throw usage_error("eval lifted: --source must be 'paper' or 'model', not '" + a.source + "'");
  }
  if (a.all && !a.splits.empty())
    throw usage_error("eval lifted: give --split or --all, not both");
  const std::vector<std::string> known = data::split_names();
  std::vector<std::string> names = a.splits.empty() ? known : a.splits;
  for (const auto& n : names) {
    if (std::find(known.begin(), known.end(), n) == known.end()) {
      throw usage_error("eval lifted: unknown split '" + n + "' (see --help for the 15 names)");
    }
  }
  const fs::path data_dir = a.data.empty() ? default_data_dir() : a.data;
  const fs::path lifted_dir = data_dir / "lang2ltl_lifted";

  eval::error_classifier classifier;
  const unsigned threads =
      a.threads ? a.threads : std::max(1u, std::thread::hardware_concurrency());
  eval::scorer scorer({.threads = threads});
  const eval::prediction_source source =
      a.source == "model" ? lifted_model_source(threads, a.decode)
                          : eval::paper_replay_source();
  progress_bar bar(a.no_progress ? false : (a.progress || ::isatty(2)));

  eval::lifted_report report;
  report.source = source.name;
  report.paper_replay = source.is_paper_replay;
  report.prov.command = command_line;
  report.prov.commit = source_commit();
  report.prov.data_dir = data_dir.string();
  report.prov.started = utc_now();
  report.prov.threads = threads;

  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto& name = names[k];
    const auto path = lifted_dir / "splits" / (name + ".test.tsv.gz");
    auto rows = data::parse_split_tsv(data::gunzip(read_file_or_stdin(path.string())));
    if (!rows.ok())
      throw usage_error(path.string() + ": " + rows.message());
    auto predictions = source.predict(name, rows.value);
    const std::string label =
        "[" + std::to_string(k + 1) + "/" + std::to_string(names.size()) + "] " + name;
    eval::split_options opts;
    opts.max_disagreements = a.max_disagreements;
    opts.progress = [&](std::size_t done, std::size_t total) { bar.update(label, done, total); };
    bar.update(label, 0, 1);
    report.splits.push_back(eval::evaluate_split(name, rows.value, predictions,
                                                 source.is_paper_replay, scorer, classifier, opts));
  }
  bar.finish();
  report.prov.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report.protocols = eval::summarize(report.splits);

  if (!a.out.empty()) {
    const fs::path out = a.out;
    fs::create_directories(out);
    {
      std::ostringstream md;
      eval::print_markdown(md, report);
      write_text(out / "report.md", md.str());
    }
    write_text(out / "report.json", eval::to_json(report));
    if (!a.no_charts)
      render_charts(eval::lifted_charts(report), out / "charts");
  }
  if (a.json) {
    std::cout << eval::to_json(report);
  } else if (a.out.empty()) {
    eval::print_markdown(std::cout, report);
  } else {
    // A short summary when the report went to files.
    for (const auto& p : report.protocols) {
      std::printf(
          "%-9s %2zu splits %6zu rows  ours %6.2f %% (mean %.2f ± %.2f)  paper model "
          "%6.2f %%  published %.1f %%\n",
          std::string(data::to_string(p.protocol)).c_str(), p.splits.size(), p.total.rows,
          p.total.accuracy(), p.mean, p.stddev, p.total.paper_accuracy(),
          eval::published_paper_accuracy(p.protocol));
    }
    std::printf("report: %s\n", (fs::path(a.out) / "report.md").string().c_str());
  }
  std::size_t dis = 0;
  for (const auto& s : report.splits) dis += s.num_disagreements;
  if (report.paper_replay && dis > 0) {
    std::cerr << "lang2ltl: " << dis
              << " rows where our verdict differs from t5_tcd_correct (listed in the report)\n";
  }
  if (a.check) {
    bool ok = dis == 0;
    if (a.splits.empty()) {
      for (const auto& p : report.protocols) {
        const double diff = p.total.accuracy() - eval::published_paper_accuracy(p.protocol);
        if (diff > 0.1 || diff < -0.1)
          ok = false;
      }
    }
    return ok ? exit_ok : exit_negative;
  }
  return exit_ok;
}

int run_grounded(const grounded_args& a, const std::string& command_line) {
  auto gold = data::parse_jsonl(read_file_or_stdin(a.file));
  if (!gold.ok())
    throw usage_error(a.file + ": " + gold.message());
  if (a.predictions.empty()) {
    throw usage_error(
        "eval grounded: give --predictions FILE.jsonl (the output of `lang2ltl translate "
        "--batch --json`); running the pipeline itself is not available yet");
  }
  auto preds = eval::parse_system_outputs(read_file_or_stdin(a.predictions));
  if (!preds.ok())
    throw usage_error(a.predictions + ": " + preds.message());
  const unsigned threads =
      a.threads ? a.threads : std::max(1u, std::thread::hardware_concurrency());
  eval::scorer scorer({.threads = threads});
  auto result = eval::evaluate_grounded(gold.value, preds.value, scorer);
  result.command = command_line;
  if (!a.out.empty()) {
    fs::create_directories(a.out);
    std::ostringstream md;
    eval::print_markdown(md, result);
    write_text(fs::path(a.out) / "grounded.md", md.str());
    write_text(fs::path(a.out) / "grounded.json", eval::to_json(result));
  }
  if (a.json)
    std::cout << eval::to_json(result);
  else
    eval::print_markdown(std::cout, result);
  return exit_ok;
}

}  // namespace

command add_eval(CLI::App& root) {
  command c;
  c.app =
      root.add_subcommand("eval", "Evaluation harness: lifted holdout protocols, grounded sets");
  c.app->require_subcommand(1);
  auto la = std::make_shared<lifted_args>();
  auto ga = std::make_shared<grounded_args>();

  auto* lifted = c.app->add_subcommand(
      "lifted",
      "Score lifted translations on the paper's holdout test sets (utterance: 5 seeds, formula: "
      "5 folds, type: 5 folds). Accuracy is semantic equivalence to the gold formula. Writes a "
      "Markdown report, a JSON file of all figures and PNG charts (gnuplot) with --out.");
  lifted
      ->add_option("--source", la->source,
                   "paper: replay the paper model's logged outputs (t5_tcd_output) and check "
                   "our verdicts against t5_tcd_correct; model: the shipped lifted translator")
      ->check(CLI::IsMember({"paper", "model"}));
  lifted->add_option("--split", la->splits,
                     "a split to score (repeatable): utt_0.2_{0,1,2,42,111}, "
                     "ltl_formula_9_42_fold{0..4}, ltl_type_3_42_fold{0..4}");
  lifted->add_flag("--all", la->all, "score all 15 splits (the default)");
  lifted->add_option("--threads", la->threads, "equivalence-checking threads (default: all cores)");
  lifted->add_option("--out", la->out, "write report.md, report.json and charts/*.png here");
  lifted->add_option("--data", la->data, "the shared data folder (default: HOME/../shared/data)");
  lifted->add_flag("--progress", la->progress, "draw the progress bar even if stderr is no TTY");
  lifted->add_flag("--no-progress", la->no_progress, "never draw the progress bar");
  lifted->add_flag("--json", la->json, "print the JSON report on stdout");
  lifted->add_flag("--check", la->check,
                   "exit 1 unless every verdict agrees with t5_tcd_correct and (with all splits) "
                   "each protocol is within 0.1 point of the published accuracy");
  lifted->add_flag("--no-charts", la->no_charts, "do not run gnuplot");
  add_reading_options(lifted, la->decode, /*with_beam=*/false);  // --source model
  lifted->add_option("--max-disagreements", la->max_disagreements,
                     "how many disagreeing rows to list per split (default 200)");

  auto* grounded = c.app->add_subcommand(
      "grounded",
      "Score a grounded system on a JSONL set: RER accuracy (the set of spans is exact), REG "
      "accuracy (each gold span's landmark key), whole-system accuracy (the grounded formula is "
      "equivalent to the gold one).");
  grounded->add_option("FILE", ga->file, "gold commands, the project's JSONL format")->required();
  grounded->add_option("--predictions", ga->predictions,
                       "system outputs, one JSON object per line in order (translate --json)");
  grounded->add_option("--out", ga->out, "write grounded.md and grounded.json here");
  grounded->add_option("--threads", ga->threads, "equivalence-checking threads");
  grounded->add_flag("--json", ga->json, "print the JSON report on stdout");

  c.run = [la, ga, lifted, grounded]() -> int {
    std::string cl = "lang2ltl eval";
    if (lifted->parsed()) {
      cl += " lifted --source " + la->source;
      for (const auto& s : la->splits) cl += " --split " + s;
      if (la->splits.empty())
        cl += " --all";
      if (la->threads)
        cl += " --threads " + std::to_string(la->threads);
      if (!la->data.empty())
        cl += " --data " + la->data;
      if (!la->out.empty())
        cl += " --out " + la->out;
      return run_lifted(*la, cl);
    }
    cl += " grounded " + ga->file;
    if (!ga->predictions.empty())
      cl += " --predictions " + ga->predictions;
    return run_grounded(*ga, cl);
  };
  return c;
}

}  // namespace lang2ltl::apps
