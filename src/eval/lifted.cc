// SPDX-License-Identifier: MIT
#include "lang2ltl/eval/lifted.hh"

#include <cmath>
#include <stdexcept>

namespace lang2ltl::eval {

prediction_source paper_replay_source() {
  prediction_source s;
  s.name = "paper model (T5-base + type-constrained decoding), replayed";
  s.is_paper_replay = true;
  s.predict = [](std::string_view, std::span<const data::split_row> rows) {
    std::vector<std::string> out;
    out.reserve(rows.size());
    for (const auto& r : rows) out.push_back(r.t5_tcd_output);
    return out;
  };
  return s;
}

prediction_source translator_source(std::string name,
                                    std::function<translator(std::string_view split)> make) {
  prediction_source s;
  s.name = std::move(name);
  s.predict = [make = std::move(make)](std::string_view split,
                                       std::span<const data::split_row> rows) {
    auto t = make(split);
    std::vector<std::string> out;
    out.reserve(rows.size());
    for (const auto& r : rows) out.push_back(t(r.utterance));
    return out;
  };
  return s;
}

split_result evaluate_split(std::string name, std::span<const data::split_row> rows,
                            std::span<const std::string> predictions, bool check_column, scorer& s,
                            error_classifier& classifier, const split_options& options) {
  if (rows.size() != predictions.size()) {
    throw std::invalid_argument("evaluate_split: " + std::to_string(predictions.size())
                                + " predictions for " + std::to_string(rows.size()) + " rows");
  }
  split_result res;
  res.name = std::move(name);
  res.protocol = data::holdout_of(res.name);
  std::vector<scoring_pair> pairs;
  pairs.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) pairs.push_back({predictions[i], rows[i].ltl});
  auto verdicts = s.score(pairs, options.progress);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const auto& v = verdicts[i];
    res.total.add(v.correct, r.t5_tcd_correct);
    res.by_pattern[r.pattern_type].add(v.correct, r.t5_tcd_correct);
    res.by_nprops[r.nprops].add(v.correct, r.t5_tcd_correct);
    if (!v.correct) {
      const auto cat = classifier.classify(v, r.pattern_type);
      ++res.errors[cat];
      auto& ex = res.examples[cat];
      if (ex.size() < options.max_examples) {
        bool seen = false;
        for (const auto& e : ex) seen = seen || (e.prediction == predictions[i] && e.gold == r.ltl);
        if (!seen)
          ex.push_back({r.pattern_type, predictions[i], r.ltl});
      }
    }
    if (check_column) {
      ++res.checked_rows;
      if (v.correct != r.t5_tcd_correct) {
        ++res.num_disagreements;
        if (res.disagreements.size() < options.max_disagreements) {
          res.disagreements.push_back(
              {i + 2, predictions[i], r.ltl, v.correct, r.t5_tcd_correct, v.parsed});
        }
      }
    }
  }
  return res;
}

std::pair<double, double> mean_stddev(std::span<const double> xs) noexcept {
  if (xs.empty())
    return {0.0, 0.0};
  double sum = 0;
  for (double x : xs) sum += x;
  const double mean = sum / xs.size();
  double sq = 0;
  for (double x : xs) sq += (x - mean) * (x - mean);
  return {mean, std::sqrt(sq / xs.size())};
}

std::vector<protocol_summary> summarize(std::span<const split_result> splits) {
  std::vector<protocol_summary> out;
  for (auto h : {data::holdout::utterance, data::holdout::formula, data::holdout::type}) {
    protocol_summary p;
    p.protocol = h;
    std::vector<double> ours, paper;
    for (const auto& s : splits) {
      if (s.protocol != h)
        continue;
      p.splits.push_back(s.name);
      p.total += s.total;
      ours.push_back(s.total.accuracy());
      paper.push_back(s.total.paper_accuracy());
      for (const auto& [k, t] : s.by_pattern) p.by_pattern[k] += t;
      for (const auto& [k, t] : s.by_nprops) p.by_nprops[k] += t;
      for (const auto& [k, n] : s.errors) p.errors[k] += n;
      for (const auto& [k, ex] : s.examples) {
        auto& to = p.examples[k];
        for (const auto& e : ex) {
          if (to.size() < 5)
            to.push_back(e);
        }
      }
      p.checked_rows += s.checked_rows;
      p.num_disagreements += s.num_disagreements;
    }
    if (p.splits.empty())
      continue;
    std::tie(p.mean, p.stddev) = mean_stddev(ours);
    std::tie(p.paper_mean, p.paper_stddev) = mean_stddev(paper);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace lang2ltl::eval
