// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/pattern_classifier.hh"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <stdexcept>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/nlp/program.hh"
#include "lang2ltl/nlp/word_table.hh"

namespace lang2ltl::nlp {

namespace {

bool is_slot(std::string_view t) { return t.size() > 1 && t[0] == '@'; }

// The unigrams, bigrams and trigrams of the words between <s> and </s>, each once.
std::vector<std::string> ngrams(std::span<const std::string> tokens) {
  std::vector<std::string> w{"<s>"};
  for (auto& x : arity_free_words(tokens)) w.push_back(std::move(x));
  w.emplace_back("</s>");
  std::vector<std::string> f;
  for (std::size_t i = 0; i < w.size(); ++i) {
    std::string g = w[i];  // built by appends: GCC 12's -Wrestrict misfires on a + ' ' + b
    f.push_back(g);
    for (std::size_t k = i + 1; k < w.size() && k < i + 3; ++k) {
      g += ' ';
      g += w[k];
      f.push_back(g);
    }
  }
  std::sort(f.begin(), f.end());
  f.erase(std::unique(f.begin(), f.end()), f.end());
  return f;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) {
    if (!s.empty()) s += '\n';
    s += x;
  }
  return s;
}

// Softmax of the class scores of feature ids `ids` (unknown features are left out).
std::vector<float> softmax_scores(const std::vector<float>& weights, std::size_t n_classes,
                                  std::span<const std::int32_t> ids) {
  std::vector<double> s(n_classes, 0.0);
  for (auto id : ids)
    for (std::size_t c = 0; c < n_classes; ++c)
      s[c] += weights[static_cast<std::size_t>(id) * n_classes + c];
  const double top = *std::max_element(s.begin(), s.end());
  double z = 0;
  for (auto& v : s) z += (v = std::exp(v - top));
  std::vector<float> p(n_classes);
  for (std::size_t c = 0; c < n_classes; ++c) p[c] = static_cast<float>(s[c] / z);
  return p;
}

std::string class_of(std::span<const std::string> program) {
  const auto sp = single_pattern(program);
  return sp ? sp->first : std::string(other_pattern);
}

}  // namespace

std::optional<std::pair<std::string, int>> single_pattern(std::span<const std::string> program) {
  if (program.empty()) return std::nullopt;
  const auto names = pattern_names();
  if (std::find(names.begin(), names.end(), program[0]) == names.end()) return std::nullopt;
  std::size_t i = 1;
  if (i < program.size() && program[i] == reversed_token) ++i;
  std::vector<std::string_view> slots;
  while (i < program.size() && is_slot(program[i])) slots.emplace_back(program[i++]);
  std::sort(slots.begin(), slots.end());
  const int places = static_cast<int>(std::unique(slots.begin(), slots.end()) - slots.begin());
  if (places == 0) return std::nullopt;
  if (i < program.size() && program[i] == ";") {
    ++i;
  } else if (i < program.size() && places == 1 && (program[i][0] == '#' || program[i][0] == '=')) {
    ++i;  // a restricted avoidance's count
  }
  if (i != program.size()) return std::nullopt;
  // the ordered visits of one place are all the visit F p
  if (places == 1 && (program[0] == "sequenced_visit" || program[0] == "ordered_visit" ||
                      program[0] == "strictly_ordered_visit"))
    return std::make_pair(std::string("visit"), 1);
  return std::make_pair(program[0], places);
}

std::vector<std::string> arity_free_words(std::span<const std::string> tokens) {
  std::vector<std::string> w;
  for (const auto& t : tokens) {
    if (is_slot(t))
      w.emplace_back("@");
    else if (t.size() > 1 && t[0] == '#')
      w.emplace_back("#");
    else
      w.push_back(t);
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < w.size();) {
    if (w[i] != "@") {
      out.push_back(w[i++]);
      continue;
    }
    const auto joins = [](const std::string& x) { return x == "and" || x == "or" || x == ","; };
    std::size_t last = i;  // the last slot of the run that starts at i
    int slots = 0;
    for (std::size_t j = i; j < w.size() && (w[j] == "@" || joins(w[j])); ++j)
      if (w[j] == "@") ++slots, last = j;
    out.emplace_back(slots >= 2 ? "@list" : "@");
    i = last + 1;
  }
  return out;
}

bool is_pattern_classifier(const model::weights& w) {
  const auto it = w.meta.find("model");
  return it != w.meta.end() && it->second == "pattern_classifier";
}

pattern_classifier::pattern_classifier(const model::weights& w) {
  if (!is_pattern_classifier(w))
    throw error(error::kind::model, "weights: not a pattern classifier");
  classes_ = metadata_lines(w.meta_at("classes"));
  features_ = metadata_lines(w.meta_at("features"));
  if (classes_.empty() || features_.empty())
    throw error(error::kind::model, "weights: a pattern classifier without classes or features");
  const std::int64_t shape[] = {static_cast<std::int64_t>(features_.size()),
                                static_cast<std::int64_t>(classes_.size())};
  weights_ = w.at("weights", shape).data;
  for (std::size_t i = 0; i < features_.size(); ++i)
    feature_ids_.emplace(features_[i], static_cast<std::int32_t>(i));
  for (const auto& l : metadata_lines(w.meta_at("support"))) {
    const auto sp = l.rfind(' ');
    if (sp == std::string::npos)
      throw error(error::kind::model, "weights: a pattern classifier's support line '" + l + "'");
    support_.emplace(l.substr(0, sp), std::atoi(l.c_str() + sp + 1));
  }
}

std::vector<float> pattern_classifier::probabilities(std::span<const std::string> tokens) const {
  std::vector<std::int32_t> ids;
  for (const auto& f : ngrams(tokens))
    if (auto it = feature_ids_.find(f); it != feature_ids_.end()) ids.push_back(it->second);
  return softmax_scores(weights_, classes_.size(), ids);
}

int pattern_classifier::class_index(std::string_view name) const {
  const auto it = std::lower_bound(classes_.begin(), classes_.end(), name);
  return it != classes_.end() && *it == name ? static_cast<int>(it - classes_.begin()) : -1;
}

bool pattern_classifier::trained_on(std::string_view pattern, int places) const {
  return support_.count({std::string(pattern), places}) > 0;
}

bool pattern_classifier::backs_off(std::span<const std::vector<std::string>> programs) const {
  return std::any_of(programs.begin(), programs.end(), [&](const auto& p) {
    const auto sp = single_pattern(p);
    if (!sp || class_index(sp->first) < 0 || trained_on(sp->first, sp->second)) return false;
    // a pattern of fixed arity (two arguments, one place and a count) was trained on one
    // number of places: a reading that repeats a place is no new arity
    const auto arities = std::count_if(support_.begin(), support_.end(),
                                       [&](const auto& s) { return s.first == sp->first; });
    return arities >= 2;
  });
}

float pattern_classifier::log_probability(std::span<const float> probs,
                                          std::span<const std::string> program) const {
  int c = class_index(class_of(program));
  if (c < 0) c = class_index(other_pattern);
  const float p = c < 0 ? 0.0f : probs[static_cast<std::size_t>(c)];
  return std::log(std::max(p, 1e-9f));
}

model::weights pattern_classifier::to_weights() const {
  model::weights w;
  w.meta["model"] = "pattern_classifier";
  w.meta["classes"] = joined(classes_);
  w.meta["features"] = joined(features_);
  std::vector<std::string> sup;
  for (const auto& [p, n] : support_) {
    std::string line = p;
    line += ' ';
    line += std::to_string(n);
    sup.push_back(std::move(line));
  }
  w.meta["support"] = joined(sup);
  model::tensor t;
  t.shape = {static_cast<std::int64_t>(features_.size()), static_cast<std::int64_t>(classes_.size())};
  t.data = weights_;
  t.stored_as = model::tensor_storage::float16;
  w.tensors["weights"] = std::move(t);
  return w;
}

pattern_classifier train_pattern_classifier(std::span<const pattern_example> examples,
                                            const pattern_classifier_options& options) {
  if (examples.empty()) throw std::invalid_argument("pattern classifier: no training examples");
  pattern_classifier m;
  std::vector<std::string> labels;
  for (const auto& e : examples) {
    labels.push_back(class_of(e.program));
    if (const auto sp = single_pattern(e.program)) m.support_.insert(*sp);
  }
  m.classes_ = labels;
  std::sort(m.classes_.begin(), m.classes_.end());
  m.classes_.erase(std::unique(m.classes_.begin(), m.classes_.end()), m.classes_.end());
  const std::size_t n_classes = m.classes_.size();
  // features in order of first appearance, so ids do not depend on the hash map
  std::vector<std::pair<std::vector<std::int32_t>, int>> data;
  for (std::size_t i = 0; i < examples.size(); ++i) {
    std::vector<std::int32_t> ids;
    for (auto& f : ngrams(examples[i].tokens)) {
      auto [it, added] = m.feature_ids_.emplace(f, static_cast<std::int32_t>(m.features_.size()));
      if (added) m.features_.push_back(std::move(f));
      ids.push_back(it->second);
    }
    data.emplace_back(std::move(ids), m.class_index(labels[i]));
  }
  m.weights_.assign(m.features_.size() * n_classes, 0.0f);
  std::mt19937 rng(options.seed);
  double rate = options.learning_rate;
  for (int epoch = 0; epoch < options.epochs; ++epoch) {
    std::shuffle(data.begin(), data.end(), rng);
    for (const auto& [ids, y] : data) {
      const auto p = softmax_scores(m.weights_, n_classes, ids);
      for (std::size_t c = 0; c < n_classes; ++c) {
        const double g = p[c] - (static_cast<int>(c) == y ? 1.0 : 0.0);
        if (g == 0.0) continue;
        for (auto id : ids)
          m.weights_[static_cast<std::size_t>(id) * n_classes + c] -= static_cast<float>(rate * g);
      }
    }
    rate *= options.decay;
  }
  return m;
}

}  // namespace lang2ltl::nlp
