// SPDX-License-Identifier: MIT
#include "lang2ltl/eval/categories.hh"

#include <algorithm>
#include <array>
#include <string>

#include "lang2ltl/ltl/patterns.hh"

namespace lang2ltl::eval {

namespace {

constexpr std::array<error_category, 8> k_categories{error_category::syntax_error,
                                                     error_category::undecided,
                                                     error_category::misclassified_type,
                                                     error_category::incorrect_propositions,
                                                     error_category::incorrect_permutation,
                                                     error_category::unknown_template,
                                                     error_category::composition_error,
                                                     error_category::other};

// What "the same propositions" compares: the sorted proposition names and the count n.
struct prop_key {
  std::vector<std::string> names;
  int n = 0;
  bool operator==(const prop_key&) const = default;
};

prop_key key_of(const ltl::pattern_instance& inst) {
  prop_key k;
  for (auto p : inst.props) k.names.push_back(p.ap_name());
  std::sort(k.names.begin(), k.names.end());
  k.n = inst.n;
  return k;
}

// Every single-instance reading of a recognition (the preferred one first).
std::vector<ltl::pattern_instance> single_readings(const ltl::recognition& r) {
  std::vector<ltl::pattern_instance> out;
  if (r.shape != ltl::recognition::shape_kind::single)
    return out;
  if (r.parts.size() == 1)
    out.push_back(r.parts[0]);
  for (const auto& alt : r.alternatives) {
    if (alt.size() == 1)
      out.push_back(alt[0]);
  }
  return out;
}

}  // namespace

std::span<const error_category> all_error_categories() noexcept {
  return k_categories;
}

std::string_view to_string(error_category c) noexcept {
  switch (c) {
    case error_category::none:
      return "none";
    case error_category::syntax_error:
      return "syntax_error";
    case error_category::undecided:
      return "undecided";
    case error_category::misclassified_type:
      return "misclassified_type";
    case error_category::incorrect_propositions:
      return "incorrect_propositions";
    case error_category::incorrect_permutation:
      return "incorrect_permutation";
    case error_category::unknown_template:
      return "unknown_template";
    case error_category::composition_error:
      return "composition_error";
    case error_category::other:
      return "other";
  }
  return "other";
}

std::string_view display_name(error_category c) noexcept {
  switch (c) {
    case error_category::none:
      return "correct";
    case error_category::syntax_error:
      return "syntax error";
    case error_category::undecided:
      return "equivalence undecided (checker limit)";
    case error_category::misclassified_type:
      return "misclassified formula type";
    case error_category::incorrect_propositions:
      return "incorrect propositions";
    case error_category::incorrect_permutation:
      return "incorrect permutation";
    case error_category::unknown_template:
      return "unknown template";
    case error_category::composition_error:
      return "composition error";
    case error_category::other:
      return "other";
  }
  return "other";
}

const ltl::recognition& error_classifier::recognized(ltl::formula f) {
  auto it = memo_.find(f);
  if (it == memo_.end())
    it = memo_.emplace(f, ltl::recognize(f, options_)).first;
  return it->second;
}

error_category error_classifier::classify(const verdict& v, std::string_view gold_pattern) {
  if (v.correct)
    return error_category::none;
  if (!v.parsed || !v.predicted)
    return error_category::syntax_error;
  if (v.undecided)
    return error_category::undecided;
  if (gold_pattern.find('+') != std::string_view::npos)
    return error_category::composition_error;
  const auto& pred = recognized(*v.predicted);
  if (pred.shape == ltl::recognition::shape_kind::unknown)
    return error_category::unknown_template;
  if (pred.shape != ltl::recognition::shape_kind::single) {
    return error_category::misclassified_type;  // a composition where one pattern was asked
  }
  std::vector<ltl::pattern_instance> same_type;
  for (const auto& inst : single_readings(pred)) {
    if (ltl::pattern_name(inst.p) == gold_pattern)
      same_type.push_back(inst);
  }
  if (same_type.empty())
    return error_category::misclassified_type;

  // The gold instance: the gold formula's reading as the row's pattern type.
  std::vector<prop_key> gold_keys;
  for (const auto& inst : single_readings(recognized(v.gold))) {
    if (ltl::pattern_name(inst.p) == gold_pattern)
      gold_keys.push_back(key_of(inst));
  }
  if (gold_keys.empty()) {
    // The gold formula is no instance of its own label: compare proposition sets only.
    prop_key g;
    for (auto p : v.gold.atomic_propositions()) g.names.push_back(p.ap_name());
    for (const auto& inst : same_type) {
      auto k = key_of(inst);
      k.n = 0;
      if (k == g)
        return error_category::incorrect_permutation;
    }
    return error_category::incorrect_propositions;
  }
  for (const auto& inst : same_type) {
    const auto k = key_of(inst);
    for (const auto& g : gold_keys) {
      if (k == g)
        return error_category::incorrect_permutation;
    }
  }
  return error_category::incorrect_propositions;
}

}  // namespace lang2ltl::eval
