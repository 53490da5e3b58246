// SPDX-License-Identifier: MIT
#include "lang2ltl/eval/report.hh"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

namespace lang2ltl::eval {

namespace {

std::string pct(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

std::string pct1(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", x);
  return buf;
}

std::string share(std::size_t n, std::size_t of) {
  return of ? pct(100.0 * n / of) : std::string("0.00");
}

std::size_t total_errors(const std::map<error_category, std::size_t>& m) {
  std::size_t n = 0;
  for (const auto& [k, v] : m) n += v;
  return n;
}

std::size_t get(const std::map<error_category, std::size_t>& m, error_category c) {
  auto it = m.find(c);
  return it == m.end() ? 0 : it->second;
}

// Markdown table cells must not contain '|'.
std::string cell(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else
      out += c;
  }
  return out;
}

nlohmann::json tally_json(const tally& t) {
  return {{"rows", t.rows},
          {"correct", t.correct},
          {"accuracy", t.accuracy()},
          {"paper_correct", t.paper_correct},
          {"paper_accuracy", t.paper_accuracy()}};
}

template <class Map>
nlohmann::json breakdown_json(const Map& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, t] : m) {
    if constexpr (std::is_same_v<typename Map::key_type, int>)
      j[std::to_string(k)] = tally_json(t);
    else
      j[k] = tally_json(t);
  }
  return j;
}

nlohmann::json examples_json(const std::map<error_category, std::vector<error_example>>& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, ex] : m) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& e : ex) {
      a.push_back(
          {{"pattern_type", e.pattern_type}, {"prediction", e.prediction}, {"gold", e.gold}});
    }
    j[std::string(to_string(k))] = std::move(a);
  }
  return j;
}

nlohmann::json errors_json(const std::map<error_category, std::size_t>& m) {
  nlohmann::json j = nlohmann::json::object();
  for (auto c : all_error_categories()) j[std::string(to_string(c))] = get(m, c);
  return j;
}

// Quotes a label for gnuplot's inline data ("..." with \" escaped).
std::string gp_label(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string bar_chart_body(std::string_view title, std::string_view xlabel,
                           const std::vector<std::pair<std::string, std::vector<double>>>& rows,
                           const std::vector<std::string>& series, std::string_view ylabel,
                           bool rotate) {
  std::ostringstream os;
  os << "set termoption noenhanced\n";
  os << "$data << EOD\n";
  for (const auto& [label, values] : rows) {
    os << gp_label(label);
    for (double v : values) os << ' ' << pct(v);
    os << '\n';
  }
  os << "EOD\n";
  os << "set title " << gp_label(title) << "\n";
  os << "set style data histograms\n";
  os << "set style histogram clustered gap 1\n";
  os << "set style fill solid 0.85 border -1\n";
  os << "set boxwidth 0.9\n";
  os << "set yrange [0:110]\n";
  os << "set ytics 0,10,100\n";
  os << "set grid ytics\n";
  os << "set ylabel " << gp_label(ylabel) << "\n";
  os << "set xlabel " << gp_label(xlabel) << "\n";
  if (rotate)
    os << "set xtics rotate by 30 right scale 0 nomirror\n";
  else
    os << "set xtics scale 0 nomirror\n";
  os << "set key top right\n";
  os << "set bmargin " << (rotate ? 9 : 4) << "\n";
  static const char* colors[] = {"#3366cc", "#ff9933", "#66aa55", "#cc4444", "#8866bb"};
  os << "plot ";
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (i)
      os << ", \\\n     ";
    os << "$data using " << (i + 2);
    if (i == 0)
      os << ":xtic(1)";
    os << " title " << gp_label(series[i]) << " lc rgb '" << colors[i % 5] << "'";
    // Values above the bars.
    const double k = static_cast<double>(series.size());
    const double offset = (static_cast<double>(i) - (k - 1) / 2) / (k + 1);
    char off[32];
    std::snprintf(off, sizeof off, "%+.3f", offset);
    os << ", $data using ($0" << off << "):(column(" << (i + 2) << ")+1.5):(sprintf('%.0f', column("
       << (i + 2) << "))) with labels notitle font ',7'";
  }
  os << "\n";
  return os.str();
}

}  // namespace

double published_paper_accuracy(data::holdout h) noexcept {
  switch (h) {
    case data::holdout::utterance:
      return 92.0;
    case data::holdout::formula:
      return 75.2;
    case data::holdout::type:
      return 8.3;
  }
  return 0;
}

void print_markdown(std::ostream& os, const lifted_report& r) {
  os << "# Lifted translation evaluation\n\n";
  os << "- Predictions: " << r.source << "\n";
  os << "- Verdicts: a prediction is correct when it parses (infix first, then LBT, as "
        "spot::formula) and has the same LTL language as the gold formula\n";
  os << "- Splits: " << r.splits.size() << "; rows: ";
  std::size_t rows = 0;
  for (const auto& s : r.splits) rows += s.total.rows;
  os << rows << "\n";
  os << "- Accuracy is %; \"paper model\" is the `t5_tcd_correct` column on the same rows; "
        "mean ± sd is over the protocol's seeds/folds (population sd); row-weighted pools "
        "the rows.\n\n";

  os << "## Protocols\n\n";
  os << "| protocol | splits | rows | ours (row-weighted) | ours mean ± sd | paper model "
        "(row-weighted) | paper model mean ± sd | published |\n";
  os << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& p : r.protocols) {
    os << "| " << data::to_string(p.protocol) << " | " << p.splits.size() << " | " << p.total.rows
       << " | " << pct(p.total.accuracy()) << " | " << pct(p.mean) << " ± " << pct(p.stddev)
       << " | " << pct(p.total.paper_accuracy()) << " | " << pct(p.paper_mean) << " ± "
       << pct(p.paper_stddev) << " | " << pct1(published_paper_accuracy(p.protocol)) << " |\n";
  }
  os << "\n";

  if (r.paper_replay) {
    os << "## Scorer check against `t5_tcd_correct`\n\n";
    std::size_t checked = 0, dis = 0;
    for (const auto& s : r.splits) {
      checked += s.checked_rows;
      dis += s.num_disagreements;
    }
    os << "Our verdict on the paper model's output agrees with the `t5_tcd_correct` column on "
       << (checked - dis) << " of " << checked << " rows (" << dis << " disagreements).\n\n";
  }

  os << "## Splits\n\n";
  os << "| split | protocol | rows | ours | paper model | disagreements with t5_tcd_correct |\n";
  os << "|---|---|---:|---:|---:|---:|\n";
  for (const auto& s : r.splits) {
    os << "| " << s.name << " | " << data::to_string(s.protocol) << " | " << s.total.rows << " | "
       << pct(s.total.accuracy()) << " | " << pct(s.total.paper_accuracy()) << " | "
       << (s.checked_rows ? std::to_string(s.num_disagreements) : std::string("–")) << " |\n";
  }
  os << "\n";

  for (const auto& p : r.protocols) {
    os << "## " << data::to_string(p.protocol) << " holdout: by pattern\n\n";
    os << "| pattern | rows | ours | paper model |\n|---|---:|---:|---:|\n";
    for (const auto& [k, t] : p.by_pattern) {
      os << "| " << cell(k) << " | " << t.rows << " | " << pct(t.accuracy()) << " | "
         << pct(t.paper_accuracy()) << " |\n";
    }
    os << "\n### by number of propositions\n\n";
    os << "| propositions | rows | ours | paper model |\n|---:|---:|---:|---:|\n";
    for (const auto& [k, t] : p.by_nprops) {
      os << "| " << k << " | " << t.rows << " | " << pct(t.accuracy()) << " | "
         << pct(t.paper_accuracy()) << " |\n";
    }
    const auto n_err = total_errors(p.errors);
    os << "\n### error categories (our wrong rows: " << n_err << ")\n\n";
    os << "| category | rows | share of errors (%) |\n|---|---:|---:|\n";
    for (auto c : all_error_categories()) {
      os << "| " << display_name(c) << " | " << get(p.errors, c) << " | "
         << share(get(p.errors, c), n_err) << " |\n";
    }
    os << "\n";
    bool any_example = false;
    for (const auto& [k, ex] : p.examples) any_example = any_example || !ex.empty();
    if (any_example) {
      os << "Examples:\n\n| category | pattern | prediction | gold |\n|---|---|---|---|\n";
      for (auto c : all_error_categories()) {
        auto it = p.examples.find(c);
        if (it == p.examples.end())
          continue;
        for (const auto& e : it->second) {
          os << "| " << display_name(c) << " | " << cell(e.pattern_type) << " | `"
             << cell(e.prediction) << "` | `" << cell(e.gold) << "` |\n";
        }
      }
      os << "\n";
    }
  }

  bool any = false;
  for (const auto& s : r.splits) any = any || !s.disagreements.empty();
  if (any) {
    os << "## Disagreements with `t5_tcd_correct`\n\n";
    os << "| split | line | prediction | gold | ours | column |\n|---|---:|---|---|---|---|\n";
    for (const auto& s : r.splits) {
      for (const auto& d : s.disagreements) {
        os << "| " << s.name << " | " << d.line << " | `" << cell(d.prediction) << "` | `"
           << cell(d.gold) << "` | " << (d.parsed ? (d.ours ? "true" : "false") : "syntax error")
           << " | " << (d.column ? "true" : "false") << " |\n";
      }
    }
    os << "\n";
  }

  os << "## Provenance\n\n";
  os << "- command: `" << r.prov.command << "`\n";
  if (!r.prov.commit.empty())
    os << "- commit: " << r.prov.commit << "\n";
  os << "- data: " << r.prov.data_dir << "\n";
  if (!r.prov.started.empty())
    os << "- started: " << r.prov.started << "\n";
  os << "- threads: " << r.prov.threads << "; scoring time: " << pct(r.prov.seconds) << " s\n";
}

std::string to_json(const lifted_report& r) {
  nlohmann::json j;
  j["format"] = "lang2ltl-eval-lifted";
  j["format_version"] = 1;
  j["source"] = r.source;
  j["paper_replay"] = r.paper_replay;
  j["verdicts"] = "semantic_equivalence";
  j["provenance"] = {{"command", r.prov.command},   {"commit", r.prov.commit},
                     {"data_dir", r.prov.data_dir}, {"started", r.prov.started},
                     {"threads", r.prov.threads},   {"seconds", r.prov.seconds}};
  nlohmann::json protocols = nlohmann::json::array();
  for (const auto& p : r.protocols) {
    protocols.push_back({{"protocol", data::to_string(p.protocol)},
                         {"splits", p.splits},
                         {"total", tally_json(p.total)},
                         {"mean", p.mean},
                         {"stddev", p.stddev},
                         {"paper_mean", p.paper_mean},
                         {"paper_stddev", p.paper_stddev},
                         {"published_paper_accuracy", published_paper_accuracy(p.protocol)},
                         {"by_pattern", breakdown_json(p.by_pattern)},
                         {"by_nprops", breakdown_json(p.by_nprops)},
                         {"errors", errors_json(p.errors)},
                         {"error_examples", examples_json(p.examples)},
                         {"checked_rows", p.checked_rows},
                         {"disagreements", p.num_disagreements}});
  }
  j["protocols"] = std::move(protocols);
  nlohmann::json splits = nlohmann::json::array();
  for (const auto& s : r.splits) {
    nlohmann::json dis = nlohmann::json::array();
    for (const auto& d : s.disagreements) {
      dis.push_back({{"line", d.line},
                     {"prediction", d.prediction},
                     {"gold", d.gold},
                     {"ours", d.ours},
                     {"column", d.column},
                     {"parsed", d.parsed}});
    }
    splits.push_back({{"name", s.name},
                      {"protocol", data::to_string(s.protocol)},
                      {"total", tally_json(s.total)},
                      {"by_pattern", breakdown_json(s.by_pattern)},
                      {"by_nprops", breakdown_json(s.by_nprops)},
                      {"errors", errors_json(s.errors)},
                      {"checked_rows", s.checked_rows},
                      {"num_disagreements", s.num_disagreements},
                      {"disagreements", std::move(dis)}});
  }
  j["splits"] = std::move(splits);
  return j.dump(2) + "\n";
}

std::vector<chart> lifted_charts(const lifted_report& r) {
  std::vector<chart> out;
  const std::vector<std::string> series{"ours", "paper model (t5_tcd_correct)"};
  for (const auto& p : r.protocols) {
    const std::string proto(data::to_string(p.protocol));
    std::vector<std::pair<std::string, std::vector<double>>> rows;
    for (const auto& [k, t] : p.by_pattern) {
      rows.push_back({k, {t.accuracy(), t.paper_accuracy()}});
    }
    chart c;
    c.name = "accuracy_by_pattern_" + proto;
    c.title = "Accuracy by pattern, " + proto + " holdout (" + std::to_string(p.total.rows)
              + " rows, " + std::to_string(p.splits.size()) + " splits)";
    c.body = bar_chart_body(c.title, "", rows, series, "accuracy (%)", true);
    out.push_back(std::move(c));

    rows.clear();
    for (const auto& [k, t] : p.by_nprops) {
      rows.push_back({std::to_string(k), {t.accuracy(), t.paper_accuracy()}});
    }
    chart n;
    n.name = "accuracy_by_nprops_" + proto;
    n.title = "Accuracy by number of propositions, " + proto + " holdout";
    n.body = bar_chart_body(n.title, "propositions (visit count for restricted avoidance)", rows,
                            series, "accuracy (%)", false);
    out.push_back(std::move(n));
  }
  if (!r.protocols.empty()) {
    std::vector<std::pair<std::string, std::vector<double>>> rows;
    std::vector<std::string> names;
    for (const auto& p : r.protocols) {
      names.push_back(std::string(data::to_string(p.protocol)) + " ("
                      + std::to_string(total_errors(p.errors)) + " errors)");
    }
    for (auto c : all_error_categories()) {
      std::vector<double> v;
      bool any = false;
      for (const auto& p : r.protocols) {
        const auto n = total_errors(p.errors);
        v.push_back(n ? 100.0 * get(p.errors, c) / n : 0.0);
        any = any || get(p.errors, c) > 0;
      }
      if (any || (c != error_category::other && c != error_category::undecided))
        rows.push_back({std::string(display_name(c)), v});
    }
    chart e;
    e.name = "error_categories";
    e.title = "Error categories: share of wrong rows per protocol";
    e.body = bar_chart_body(e.title, "", rows, names, "share of errors (%)", true);
    out.push_back(std::move(e));
  }
  return out;
}

std::string gnuplot_script(const chart& c, std::string_view png_path) {
  std::string s = "set terminal pngcairo size 1200,650 font 'Sans,10'\n";
  s += "set output " + gp_label(png_path) + "\n";
  s += c.body;
  s += "unset output\n";
  return s;
}

}  // namespace lang2ltl::eval
