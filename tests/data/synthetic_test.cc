// SPDX-License-Identifier: MIT
// The synthetic generator: coverage, reproducibility, exclusions, and exact gold formulas.
#include "lang2ltl/data/synthetic.hh"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "lang2ltl/data/jsonl.hh"
#include "lang2ltl/data/splits.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/patterns.hh"

namespace lang2ltl::data {
namespace {

using ltl::pattern;

bool counted(pattern p) { return ltl::arity(p).kind == ltl::arity_kind::counted; }

/// The pattern instance a single-pattern example claims to be, rebuilt from its props.
std::string expected_lbt(const lifted_example& e) {
  const auto p = ltl::pattern_from_name(e.pattern_type);
  EXPECT_TRUE(p) << e.pattern_type;
  if (!p) return {};
  if (counted(*p)) {
    return ltl::instantiate(*p, std::vector<std::string>{e.props.at(0)},
                            static_cast<int>(e.props.size()))
        .lbt;
  }
  return ltl::instantiate(*p, e.props).lbt;
}

std::set<std::string> words_of(const std::string& s) {
  std::set<std::string> out;
  std::istringstream in(s);
  std::string w;
  while (in >> w) out.insert(w);
  return out;
}

TEST(synthetic, covers_every_pattern_every_n_and_large_counts) {
  synth_options o;
  o.max_count = 20;
  const synthesizer gen(o);
  const auto rows = gen.generate(20000, 7);
  std::map<std::string, std::set<int>> seen;
  for (const auto& e : rows) seen[e.pattern_type].insert(num_props(e));
  EXPECT_EQ(seen.size(), 15u);
  for (pattern p : ltl::all_patterns()) {
    if (!ltl::in_paper_dataset(p)) continue;
    const std::string name(ltl::pattern_name(p));
    const auto& ns = seen[name];
    if (counted(p)) {
      for (int n = 1; n <= 20; ++n) EXPECT_TRUE(ns.contains(n)) << name << " count " << n;
    } else if (ltl::arity(p).kind == ltl::arity_kind::pair) {
      EXPECT_EQ(ns, std::set<int>{2}) << name;
    } else {
      for (int n = static_cast<int>(ltl::arity(p).min_props); n <= 5; ++n) {
        EXPECT_TRUE(ns.contains(n)) << name << " n " << n;
      }
    }
  }
}

TEST(synthetic, every_gold_formula_parses_and_is_its_pattern) {
  synth_options o;
  o.max_count = 12;
  o.composition_rate = 0.3;
  const synthesizer gen(o);
  std::mt19937_64 rng(11);
  int composed = 0, choices = 0;
  for (int i = 0; i < 5000; ++i) {
    const auto e = gen.sample(rng);
    const auto f = ltl::parse_lbt(e.ltl);
    ASSERT_TRUE(f.ok()) << e.ltl << ": " << f.message();
    ASSERT_FALSE(e.utterance.empty());
    // Every placeholder is named in the text, as a whole word.
    const auto words = words_of(e.utterance);
    for (const auto& p : e.props) EXPECT_TRUE(words.contains(p)) << p << " in " << e.utterance;
    if (e.pattern_type.find('+') == std::string::npos) {
      EXPECT_EQ(e.ltl, expected_lbt(e)) << e.utterance;
    } else {
      ++composed;
      const auto parts = pattern_labels(e.pattern_type);
      EXPECT_GE(parts.size(), 2u);
      EXPECT_LE(parts.size(), 3u);
      EXPECT_TRUE(e.ltl.starts_with("& ") || e.ltl.starts_with("| ")) << e.ltl;
      // Every part is one of the 15 patterns, and its pattern appears once, except in a
      // choice between places ("go to a or b": F a | F b), whose parts are one-place visits.
      for (const auto& t : parts) EXPECT_TRUE(ltl::pattern_from_name(t)) << t;
      const bool choice = std::all_of(parts.begin(), parts.end(),
                                      [](const std::string& t) { return t == "visit"; });
      if (choice) {
        ++choices;
        std::string want;
        for (auto p = e.props.rbegin(); p != e.props.rend(); ++p)
          want = want.empty() ? "F " + *p : "| F " + *p + " " + want;
        EXPECT_EQ(e.ltl, want) << e.utterance;
        EXPECT_EQ(e.props.size(), parts.size());
        EXPECT_TRUE(words.contains("or") || e.utterance.find("one of ") != std::string::npos)
            << e.utterance;
      } else if (!std::all_of(parts.begin(), parts.end(), [](const std::string& t) {
                   return t == "past_avoidance";  // (a visit avoiding several places)
                 })) {
        EXPECT_EQ(std::set<std::string>(parts.begin(), parts.end()).size(), parts.size());
      }
    }
  }
  EXPECT_GT(composed, 1000);
  EXPECT_GT(choices, 20);
}

TEST(synthetic, an_avoidance_while_visiting_lasts_until_the_visit) {
  // "go to a while avoiding b" and "go to a without going to b" are !b U a, the catalogue's
  // past avoidance (b, a), as the human data reads them; an avoidance beside an endless task
  // stays G !b.
  synth_options o;
  o.composition_rate = 1.0;
  o.max_parts = 2;
  const synthesizer gen(o);
  std::mt19937_64 rng(21);
  int until_read = 0, until_read_list = 0;
  for (int i = 0; i < 20000; ++i) {
    const auto e = gen.sample(rng);  // every draw is a composition
    const auto parts = pattern_labels(e.pattern_type);
    if (e.pattern_type == "past_avoidance") {
      ++until_read;
      EXPECT_TRUE(e.utterance.find(" while ") != std::string::npos ||
                  e.utterance.find(" without ") != std::string::npos)
          << e.utterance;
      EXPECT_EQ(e.ltl, expected_lbt(e)) << e.utterance;
    } else if (parts.size() >= 2 && std::all_of(parts.begin(), parts.end(), [](const auto& t) {
                 return t == "past_avoidance";
               })) {
      // "go to a while avoiding b and c": & U ! b a U ! c a, the goal last among the props
      ++until_read_list;
      ASSERT_EQ(e.props.size(), parts.size() + 1) << e.utterance;
      const std::string& goal = e.props.back();
      std::string want;
      for (std::size_t j = parts.size(); j-- > 0;) {
        const auto one = "U ! " + e.props[j] + " " + goal;
        want = want.empty() ? one : "& " + one + " " + want;
      }
      EXPECT_EQ(e.ltl, want) << e.utterance;
    } else if (parts.size() == 2 && parts[0] == "visit" && parts[1] == "global_avoidance") {
      EXPECT_EQ(e.utterance.find(" while avoiding "), std::string::npos) << e.utterance;
      EXPECT_EQ(e.utterance.find(" without ever going to "), std::string::npos) << e.utterance;
    }
  }
  EXPECT_GT(until_read, 50);
  EXPECT_GT(until_read_list, 20);
  // Where past avoidance may not be produced, neither may its composed form.
  o.exclude_types = {"past_avoidance"};
  const synthesizer held(o);
  for (int i = 0; i < 5000; ++i) {
    const auto parts = pattern_labels(held.sample(rng).pattern_type);
    ASSERT_TRUE(std::find(parts.begin(), parts.end(), "past_avoidance") == parts.end());
  }
}

/// The two operands of an LBT "& X Y" (or "| X Y"), split by arity.
std::pair<std::string, std::string> lbt_operands(const std::string& lbt) {
  std::istringstream in(lbt);
  std::string top, t;
  in >> top;
  std::vector<std::string> toks;
  while (in >> t) toks.push_back(t);
  int need = 1;
  std::size_t i = 0;
  for (; i < toks.size() && need > 0; ++i) {
    const std::string_view binary = "&|UiVWMe^";  // LBT operators; V is release
    const std::string_view unary = "!FGX";
    need -= 1;
    if (toks[i].size() == 1 && binary.find(toks[i][0]) != std::string_view::npos) need += 2;
    else if (toks[i].size() == 1 && unary.find(toks[i][0]) != std::string_view::npos) need += 1;
  }
  auto join = [&](std::size_t from, std::size_t to) {
    std::string out;
    for (std::size_t k = from; k < to; ++k) out += (out.empty() ? "" : " ") + toks[k];
    return out;
  };
  return {join(0, i), join(i, toks.size())};
}

std::set<std::string> atoms_of(const std::string& lbt) {
  std::set<std::string> out;
  const auto f = ltl::parse_lbt(lbt);
  EXPECT_TRUE(f.ok()) << lbt;
  if (f.ok())
    for (const auto& a : f.value.atomic_propositions()) out.insert(a.ap_name());
  return out;
}

TEST(synthetic, a_later_part_may_count_the_first_place_or_reuse_every_place) {
  // "visit a at least twice , but at most four times": the count of the second part leaves out
  // its place and is about the first part's one place; "go to a then b , and once you have
  // visited a , never go to b after that": the second part names only earlier places.
  synth_options o;
  o.composition_rate = 1.0;
  o.max_parts = 2;
  const synthesizer gen(o);
  std::mt19937_64 rng(5);
  int elided = 0, reused = 0;
  for (int i = 0; i < 20000; ++i) {
    const auto e = gen.sample(rng);
    const auto parts = pattern_labels(e.pattern_type);
    if (parts.size() != 2) continue;
    const auto second = ltl::pattern_from_name(parts[1]);
    ASSERT_TRUE(second) << parts[1];
    const auto [x, y] = lbt_operands(e.ltl);
    const auto ax = atoms_of(x), ay = atoms_of(y);
    std::istringstream words(e.utterance);
    int mentions = 0;
    for (std::string w; words >> w;) {
      mentions += e.props.size() == 1 && w == e.props[0];
      EXPECT_TRUE(w.size() != 1 || !std::isupper(static_cast<unsigned char>(w[0])))
          << "a connector's part marker left in " << e.utterance;
    }
    if (counted(*second) && e.props.size() == 1 && mentions == 1) {
      ++elided;
      EXPECT_EQ(ax, ay) << e.utterance;
      const auto first = ltl::pattern_from_name(parts[0]);
      ASSERT_TRUE(first);
      EXPECT_TRUE(*first == pattern::visit || counted(*first)) << e.utterance;
      // each operand is its pattern over that place, for some count
      const std::vector<std::string> place{e.props[0]};
      bool found_x = false, found_y = false;
      for (int n = 1; n <= o.max_count; ++n) {
        found_x |= ltl::instantiate(*first, place, counted(*first) ? n : 0).lbt == x;
        found_y |= ltl::instantiate(*second, place, n).lbt == y;
      }
      EXPECT_TRUE(found_x && found_y) << e.utterance << " -> " << e.ltl;
    } else if (!counted(*second) && ay.size() >= 2 &&
               std::includes(ax.begin(), ax.end(), ay.begin(), ay.end())) {
      ++reused;
      EXPECT_EQ(e.props.size(), ax.size()) << e.utterance;
    }
  }
  EXPECT_GT(elided, 50);
  EXPECT_GT(reused, 50);
}

TEST(synthetic, the_share_of_later_parts_naming_only_earlier_places_is_an_option) {
  // synth_options::reused_places: none at 0, and more at 0.5 than at the default 0.1
  const auto reused_at = [](double chance) {
    synth_options o;
    o.composition_rate = 1.0;
    o.max_parts = 2;
    o.reused_places = chance;
    const synthesizer gen(o);
    std::mt19937_64 rng(11);
    int reused = 0;
    for (int i = 0; i < 6000; ++i) {
      const auto e = gen.sample(rng);
      const auto parts = pattern_labels(e.pattern_type);
      if (parts.size() != 2) continue;
      const auto [x, y] = lbt_operands(e.ltl);
      const auto ax = atoms_of(x), ay = atoms_of(y);
      reused += ay.size() >= 2 && std::includes(ax.begin(), ax.end(), ay.begin(), ay.end());
    }
    return reused;
  };
  const int none = reused_at(0.0), some = reused_at(0.1), many = reused_at(0.5);
  EXPECT_EQ(none, 0);
  EXPECT_GT(some, 10);
  EXPECT_GT(many, 3 * some);
  synth_options bad;
  bad.reused_places = 1.5;
  EXPECT_THROW(synthesizer{bad}, std::invalid_argument);
}

TEST(synthetic, choices_can_be_parts_of_larger_commands) {
  // synth_options::choice_parts: a visit of several places inside a conjunction said as a
  // choice ("go to a or b and never go to c": & | F a F b G ! c), and sequences with a choice
  // for a step ("go to either a or b then go to c": F & | a b F c); none at 0.
  const auto words = [](const std::string& s) {
    std::vector<std::string> w;
    std::istringstream in(s);
    for (std::string x; in >> x;) w.push_back(x);
    return w;
  };
  // "x or y" (two places) or "x y or z" (three) in the words, as the choice formula says
  const auto says_choice = [&](const std::vector<std::string>& w,
                               const std::vector<std::string>& places) {
    const std::size_t before = places.size() - 1;  // the places said before "or"
    for (std::size_t i = before; i + 1 < w.size(); ++i) {
      // "x or y", or "one of x and y"
      const bool one_of = w[i] == "and" && i >= before + 2 && w[i - before - 1] == "of" &&
                          w[i - before - 2] == "one";
      if ((w[i] != "or" && !one_of) || w[i + 1] != places.back()) continue;
      if (std::equal(places.begin(), places.end() - 1, w.begin() + static_cast<long>(i - before)))
        return true;
    }
    return false;
  };
  const auto draw = [](double chance, int parts) {
    synth_options o;
    o.composition_rate = 1.0;
    o.max_parts = parts;
    o.choice_parts = chance;
    return synthesizer(o).generate(6000, 5);
  };
  int choice_parts = 0;
  for (const auto& e : draw(1.0, 2)) {
    if (!e.ltl.starts_with("& ")) continue;
    const auto [x, y] = lbt_operands(e.ltl);
    for (const auto& part : {x, y}) {
      if (!part.starts_with("| F ")) continue;
      ++choice_parts;
      const auto places = atoms_of(part);
      std::vector<std::string> in_order;  // the letters as the formula names them
      for (const auto& t : words(part))
        if (t.size() == 1 && std::islower(static_cast<unsigned char>(t[0]))) in_order.push_back(t);
      std::string want = "F " + in_order.back();
      for (std::size_t j = in_order.size() - 1; j-- > 0;) want = "| F " + in_order[j] + " " + want;
      EXPECT_EQ(part, want) << e.utterance;
      EXPECT_EQ(places.size(), in_order.size()) << e.ltl;
      EXPECT_TRUE(says_choice(words(e.utterance), in_order)) << e.utterance << " : " << e.ltl;
    }
  }
  EXPECT_GT(choice_parts, 200);
  int sequences = 0;
  for (const auto& e : draw(1.0, 3)) {
    // (a conjunction of a sequenced visit and a visit has the same label, and an & on top)
    if (e.pattern_type != "sequenced_visit+visit" || !e.ltl.starts_with("F ")) continue;
    ++sequences;
    ASSERT_EQ(e.props.size(), 3u) << e.utterance;
    const auto& p = e.props;
    const std::string first = "F & | " + p[0] + " " + p[1] + " F " + p[2];
    const std::string last = "F & " + p[0] + " F | " + p[1] + " " + p[2];
    EXPECT_TRUE(e.ltl == first || e.ltl == last) << e.ltl;
    const auto w = words(e.utterance);
    EXPECT_TRUE(e.ltl == first ? says_choice(w, {p[0], p[1]}) : says_choice(w, {p[1], p[2]}))
        << e.utterance << " : " << e.ltl;
  }
  EXPECT_GT(sequences, 50);
  // a sequence with a choice step as a part of a conjunction ("go to a or b , then c , and
  // never go to d")
  int sequence_parts = 0;
  for (const auto& e : draw(1.0, 2)) {
    if (!e.ltl.starts_with("& ")) continue;
    const auto [x, y] = lbt_operands(e.ltl);
    for (const auto& part : {x, y}) {
      const auto w = words(part);  // F & | a b F c or F & a F | b c
      if (w.size() != 7 || w[0] != "F" || w[1] != "&") continue;
      const bool first = w[2] == "|" && w[5] == "F";
      const bool last = w[3] == "F" && w[4] == "|";
      if (!first && !last) continue;
      ++sequence_parts;
      EXPECT_TRUE(first ? says_choice(words(e.utterance), {w[3], w[4]})
                        : says_choice(words(e.utterance), {w[5], w[6]}))
          << e.utterance << " : " << e.ltl;
    }
  }
  EXPECT_GT(sequence_parts, 50);
  for (const auto& e : draw(0.0, 3)) {
    EXPECT_FALSE(e.pattern_type == "sequenced_visit+visit" && e.ltl.starts_with("F ")) << e.ltl;
    if (e.ltl.starts_with("& ")) {
      const auto [x, y] = lbt_operands(e.ltl);
      EXPECT_FALSE(x.starts_with("| F ")) << e.utterance << " : " << e.ltl;
    }
  }
  synth_options bad;
  bad.choice_parts = -0.5;
  EXPECT_THROW(synthesizer{bad}, std::invalid_argument);
}

TEST(synthetic, a_sequence_may_end_with_a_counted_step) {
  // synth_options::counted_steps: "go to a , then b twice" is F & a and, from there, exactly
  // two visits of b (a bare count is exact); "then b at least three times" the lower count;
  // alone or as a part of a conjunction ("... , and always avoid c"); none at 0.
  const auto draw = [](double chance) {
    synth_options o;
    o.composition_rate = 1.0;
    o.counted_steps = chance;
    return synthesizer(o).generate(6000, 11);
  };
  // the counted formula of `place` that `f` is, if any
  const auto count_of = [](const std::string& f, const std::string& place) {
    for (pattern p : {pattern::exact_restricted_avoidance, pattern::lower_restricted_avoidance})
      for (int n = 2; n <= 12; ++n)
        if (ltl::instantiate(p, std::vector<std::string>{place}, n).lbt == f) return n;
    return 0;
  };
  // the conjunct F & a (count of b) of `e`, if any: its places
  const auto counted_sequence = [&](const lifted_example& e) {
    std::vector<std::string> parts, todo = {e.ltl};
    while (!todo.empty()) {
      std::string f = todo.back();
      todo.pop_back();
      if (f.starts_with("& ")) {
        const auto [x, y] = lbt_operands(f);
        todo.push_back(x);
        todo.push_back(y);
      } else {
        parts.push_back(f);
      }
    }
    for (const auto& f : parts)
      for (const auto& a : e.props)
        for (const auto& b : e.props)
          if (a != b && f.starts_with("F & " + a + " ") &&
              count_of(f.substr(("F & " + a + " ").size()), b) >= 2)
            return std::pair{a, b};
    return std::pair{std::string(), std::string()};
  };
  int alone = 0, inside = 0;
  for (const auto& e : draw(1.0)) {
    const auto [a, b] = counted_sequence(e);
    if (a.empty()) continue;
    (e.ltl.starts_with("F ") ? alone : inside) += 1;
    const bool exact = e.pattern_type.find("sequenced_visit+exact_restricted") != std::string::npos;
    const bool lower = e.pattern_type.find("sequenced_visit+lower_restricted") != std::string::npos;
    EXPECT_TRUE(exact || lower) << e.pattern_type;
    // a said before (the last mention of) b
    const auto w = " " + e.utterance + " ";
    EXPECT_LT(w.find(" " + a + " "), w.rfind(" " + b + " ")) << e.utterance;
    EXPECT_TRUE(ltl::parse_lbt(e.ltl).ok()) << e.ltl;
  }
  EXPECT_GT(alone, 100);
  EXPECT_GT(inside, 100);
  for (const auto& e : draw(0.0)) EXPECT_TRUE(counted_sequence(e).first.empty()) << e.ltl;
  // held-out counts stay out
  synth_options held;
  held.composition_rate = 1.0;
  held.counted_steps = 1.0;
  held.exclude_types = {"exact_restricted_avoidance"};
  for (const auto& e : synthesizer(held).generate(3000, 2))
    EXPECT_EQ(e.ltl.find(" M "), std::string::npos) << e.utterance;
  synth_options bad;
  bad.counted_steps = 2;
  EXPECT_THROW(synthesizer{bad}, std::invalid_argument);
}

TEST(synthetic, a_visit_may_end_in_a_stay) {
  // synth_options::stays: "go to a and stay there" is F G a, alone, as a part of a
  // conjunction, or the last step of a sequence (F & a F G b); none at 0, none when the visit
  // is held out.
  const auto draw = [](double chance, std::set<std::string> excluded = {}) {
    synth_options o;
    o.composition_rate = 0.5;
    o.counted_steps = 0.5;
    o.stays = chance;
    o.exclude_types = std::move(excluded);
    return synthesizer(o).generate(6000, 4);
  };
  int alone = 0, parts = 0, steps = 0;
  for (const auto& e : draw(0.5)) {
    const auto labels = pattern_labels(e.pattern_type);
    const bool stays = std::find(labels.begin(), labels.end(), "stay") != labels.end();
    if (!stays) {
      EXPECT_EQ(e.ltl.find("F G "), std::string::npos) << e.utterance << " : " << e.ltl;
      continue;
    }
    if (e.pattern_type == "stay") {
      ++alone;
      ASSERT_EQ(e.props.size(), 1u);
      EXPECT_EQ(e.ltl, "F G " + e.props[0]) << e.utterance;
      EXPECT_NE(words_of(e.utterance).count(e.props[0]), 0u) << e.utterance;
    } else if (e.ltl.find(" F G ") != std::string::npos &&
               e.ltl.find("F & ") != std::string::npos) {
      ++steps;
    } else {
      ++parts;
    }
    EXPECT_TRUE(ltl::parse_lbt(e.ltl).ok()) << e.ltl;
  }
  EXPECT_GT(alone, 8);
  EXPECT_GT(parts, 50);
  EXPECT_GT(steps, 20);
  for (const auto& e : draw(0.0)) EXPECT_EQ(e.ltl.find("F G "), std::string::npos) << e.ltl;
  for (const auto& e : draw(0.5, {"visit"})) EXPECT_NE(e.pattern_type, "stay");
  synth_options bad;
  bad.stays = -1;
  EXPECT_THROW(synthesizer{bad}, std::invalid_argument);
}

TEST(synthetic, a_sequence_may_come_back_to_a_place) {
  // synth_options::revisits: a sequence of two or three places that then returns to one of
  // them before the last ("go to a , then b , then come back to a") is the sequence of its
  // steps, F & a F & b F a; never at 0, never when the longer sequence is held out.
  const auto draw = [](double chance, std::set<std::pair<std::string, int>> excluded = {}) {
    synth_options o;
    o.revisits = chance;
    o.exclude_pattern_n = std::move(excluded);
    return synthesizer(o).generate(6000, 5);
  };
  const auto repeats = [](const lifted_example& e) {
    const std::set<std::string> distinct(e.props.begin(), e.props.end());
    return e.pattern_type == "sequenced_visit" && distinct.size() < e.props.size();
  };
  int back = 0;
  for (const auto& e : draw(0.5)) {
    if (!repeats(e)) continue;
    ++back;
    const std::size_t n = e.props.size();
    ASSERT_TRUE(n == 3 || n == 4) << e.utterance;
    EXPECT_EQ(std::set<std::string>(e.props.begin(), e.props.end()).size(), n - 1) << e.utterance;
    EXPECT_NE(e.props[n - 1], e.props[n - 2]) << e.utterance;
    EXPECT_EQ(e.ltl, expected_lbt(e)) << e.utterance;
    // the place comes back in the words: its letter is said at least twice
    std::istringstream in(e.utterance);
    int said = 0;
    for (std::string w; in >> w;) said += w == e.props[n - 1];
    EXPECT_GE(said, 2) << e.utterance;
  }
  EXPECT_GT(back, 30);
  for (const auto& e : draw(0.0)) EXPECT_FALSE(repeats(e)) << e.utterance;
  for (const auto& e : draw(0.5, {{"sequenced_visit", 3}, {"sequenced_visit", 4}}))
    EXPECT_FALSE(repeats(e)) << e.utterance;
  synth_options bad;
  bad.revisits = 2;
  EXPECT_THROW(synthesizer{bad}, std::invalid_argument);
}

TEST(synthetic, an_order_or_a_count_may_be_said_after_the_places) {
  // synth_options::afterthoughts: "go to a and b , but visit b first" is the sequence that
  // starts at b, "visit a , but only once" the exact count, "visit a , but at most twice" the
  // visit and the bound; the afterthought comes after a comma and names an order's place.
  const auto draw = [](double chance) {
    synth_options o;
    o.afterthoughts = chance;
    o.punctuation = true;
    o.fillers = false;
    o.max_props = 2;
    o.letters = {"b", "c", "d", "h"};  // not "a", a word of the forms ("a minimum of")
    o.only_types = {"visit", "sequenced_visit", "exact_restricted_avoidance",
                    "lower_restricted_avoidance", "upper_restricted_avoidance"};
    return synthesizer(o).generate(3000, 9);
  };
  // the words after the first comma
  const auto tail = [](const lifted_example& e) {
    const auto comma = e.utterance.find(", ");
    return comma == std::string::npos ? std::string() : e.utterance.substr(comma + 2);
  };
  const auto has_word = [](const std::string& text, const std::string& word) {
    std::istringstream in(text);
    for (std::string w; in >> w;)
      if (w == word) return true;
    return false;
  };
  int orders = 0, counts = 0, limited = 0, alternatives = 0;
  for (const auto& e : draw(1.0)) {
    if (e.pattern_type == "sequenced_visit+visit" || e.pattern_type == "visit+sequenced_visit") {
      // "go to a and then b , or go to c": the sequence or the visit
      ++alternatives;
      ASSERT_EQ(e.props.size(), 3u) << e.utterance;
      const bool visit_last = e.pattern_type == "sequenced_visit+visit";
      const auto& [s0, s1, other] = visit_last
                                        ? std::tuple{e.props[0], e.props[1], e.props[2]}
                                        : std::tuple{e.props[1], e.props[2], e.props[0]};
      const std::string seq = "F & " + s0 + " F " + s1, one = "F " + other;
      EXPECT_EQ(e.ltl, visit_last ? "| " + seq + " " + one : "| " + one + " " + seq)
          << e.utterance;
      EXPECT_TRUE(has_word(e.utterance, "or")) << e.utterance;
      continue;
    }
    if (e.pattern_type == "visit+upper_restricted_avoidance") {
      // "visit a , but at most twice": the visit and the bound
      ++limited;
      EXPECT_TRUE(e.ltl.starts_with("& F " + e.props[0] + " ! F ")) << e.ltl;
      EXPECT_FALSE(tail(e).empty()) << e.utterance;
      continue;
    }
    EXPECT_EQ(e.ltl, expected_lbt(e)) << e.utterance;
    if (e.props.size() == 2 && e.pattern_type == "sequenced_visit") {
      ++orders;
      // both places before the comma, one of them named again after it
      EXPECT_TRUE(has_word(tail(e), e.props[0]) || has_word(tail(e), e.props[1]))
          << e.utterance;
      EXPECT_FALSE(tail(e).empty()) << e.utterance;
    } else if (e.pattern_type.ends_with("_restricted_avoidance")) {
      ++counts;
      EXPECT_FALSE(tail(e).empty()) << e.utterance;
      EXPECT_FALSE(has_word(tail(e), e.props[0])) << e.utterance;  // the count, not the place
    }
  }
  EXPECT_GT(orders, 300);
  EXPECT_GT(counts, 300);
  EXPECT_GT(limited, 50);
  EXPECT_GT(alternatives, 50);
  // at 0 the counts keep their place and their number in one clause
  int postposed = 0;
  for (const auto& e : draw(0.0))
    postposed += e.pattern_type == "lower_restricted_avoidance" &&
                 e.utterance.find(", ") != std::string::npos;
  EXPECT_EQ(postposed, 0);
  synth_options bad;
  bad.afterthoughts = 1.5;
  EXPECT_THROW(synthesizer{bad}, std::invalid_argument);
}

TEST(synthetic, opening_clauses_can_come_last_with_the_same_formula) {
  // synth_options::postposed_clauses: at 1 every form that opens with a clause ("as soon as you
  // reach a , go to b") has it last instead
  const auto draw = [](double chance) {
    synth_options o;
    o.only_types = {"prompt_reaction", "delayed_reaction", "future_avoidance"};
    o.postposed_clauses = chance;
    return synthesizer(o).generate(400, 5);
  };
  const auto plain = draw(0.0), moved = draw(1.0);
  const auto opens_with_a_clause = [](const std::string& u) {
    for (const char* s : {"whenever ", "every time ", "each time ", "as soon as ", "once ",
                          "after ", "if "})
      if (u.rfind(s, 0) == 0) return true;
    return false;
  };
  int opening_before = 0, opening_after = 0, later = 0;
  for (const auto& e : plain) opening_before += opens_with_a_clause(e.utterance);
  for (const auto& e : moved) {
    opening_after += opens_with_a_clause(e.utterance);
    // the formula is the pattern's over the same places, whatever the order of mention
    EXPECT_EQ(e.ltl, expected_lbt(e)) << e.utterance;
    for (const char* s : {" whenever ", " as soon as ", " once you ", " each time "})
      later += e.utterance.find(s) != std::string::npos;
  }
  EXPECT_GT(opening_before, 50);
  EXPECT_LT(opening_after, opening_before / 4);  // fillers may still open with "if you can"
  EXPECT_GT(later, 50);
  synth_options bad;
  bad.postposed_clauses = -0.1;
  EXPECT_THROW(synthesizer{bad}, std::invalid_argument);
}

TEST(synthetic, matches_the_dataset_formulas_letter_for_letter) {
  // With the CSV's letters in order, every (pattern, n) of the CSV gets the CSV's formula.
  std::ifstream in(std::string(L2L_SHARED_DIR) +
                   "/data/lang2ltl_lifted/symbolic_batch12_noperm.csv");
  std::stringstream ss;
  ss << in.rdbuf();
  const auto csv = parse_lifted_csv(ss.str());
  ASSERT_TRUE(csv.ok());
  std::map<std::pair<std::string, int>, std::string> want;
  for (const auto& e : csv.value) want[{e.pattern_type, num_props(e)}] = e.ltl;
  ASSERT_EQ(want.size(), 48u);
  synth_options o;
  o.letters = {"a", "b", "c", "d", "h"};
  o.letters_in_order = true;
  const synthesizer gen(o);
  std::mt19937_64 rng(3);
  for (const auto& [key, ltl] : want) {
    const auto p = ltl::pattern_from_name(key.first);
    ASSERT_TRUE(p);
    const auto e = gen.sample_pattern(*p, key.second, rng);
    EXPECT_EQ(e.ltl, ltl) << key.first << " " << key.second << ": " << e.utterance;
  }
}

TEST(synthetic, is_reproducible_per_seed) {
  synth_options o;
  o.composition_rate = 0.2;
  const synthesizer gen(o);
  const auto a = gen.generate(500, 42);
  const auto b = synthesizer(o).generate(500, 42);
  const auto c = gen.generate(500, 43);
  ASSERT_EQ(a.size(), b.size());
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].utterance, b[i].utterance);
    EXPECT_EQ(a[i].ltl, b[i].ltl);
    differ += a[i].utterance != c[i].utterance;
  }
  EXPECT_GT(differ, 400);
}

TEST(synthetic, never_produces_excluded_pairs_or_types) {
  synth_options o;
  o.composition_rate = 0.3;
  o.exclude_pattern_n = {{"visit", 3}, {"ordered_visit", 2}, {"upper_restricted_avoidance", 4},
                         {"visit", 1}};
  o.exclude_types = {"wait", "patrolling"};
  const synthesizer gen(o);
  EXPECT_FALSE(gen.allowed(pattern::visit, 3));
  EXPECT_FALSE(gen.allowed(pattern::lower_restricted_avoidance, 1));  // same formula as visit 1
  EXPECT_TRUE(gen.allowed(pattern::visit, 2));
  std::mt19937_64 rng(5);
  std::set<std::string> types;
  for (int i = 0; i < 20000; ++i) {
    const auto e = gen.sample(rng);
    ASSERT_NE(e.ltl, "F a");
    for (const auto& t : pattern_labels(e.pattern_type)) types.insert(t);
    if (e.pattern_type.find('+') != std::string::npos) continue;
    const int n = num_props(e);
    ASSERT_FALSE(o.exclude_types.contains(e.pattern_type)) << e.utterance;
    ASSERT_FALSE(o.exclude_pattern_n.contains({e.pattern_type, n})) << e.utterance;
    ASSERT_FALSE(e.pattern_type == "lower_restricted_avoidance" && n == 1);
  }
  EXPECT_FALSE(types.contains("wait"));
  EXPECT_FALSE(types.contains("patrolling"));
  EXPECT_EQ(types.size(), 13u);
  // Everything excluded is an error.
  synth_options none;
  none.only_types = {"wait"};
  none.exclude_types = {"wait"};
  EXPECT_THROW(synthesizer{none}, std::invalid_argument);
}

TEST(synthetic, respects_a_splits_holdout) {
  std::ifstream in(std::string(L2L_SHARED_DIR) +
                   "/data/lang2ltl_lifted/symbolic_batch12_noperm.csv");
  std::stringstream ss;
  ss << in.rdbuf();
  const auto csv = parse_lifted_csv(ss.str()).value;
  std::ifstream gz(std::string(L2L_SHARED_DIR) +
                       "/data/lang2ltl_lifted/splits/ltl_formula_9_42_fold0.test.tsv.gz",
                   std::ios::binary);
  std::stringstream gs;
  gs << gz.rdbuf();
  const auto test = parse_split_tsv(gunzip(gs.str())).value;
  const auto h = held_out_by(csv, test);
  ASSERT_FALSE(h.pattern_n.empty());
  synth_options o;
  o.composition_rate = 0.3;
  exclude_held_out(o, h);
  const synthesizer gen(o);
  std::set<std::string> held_formulas;
  for (const auto& r : test) held_formulas.insert(csv[static_cast<std::size_t>(r.csv_row)].ltl);
  std::mt19937_64 rng(9);
  for (int i = 0; i < 20000; ++i) {
    const auto e = gen.sample(rng);
    if (e.pattern_type.find('+') == std::string::npos) {
      ASSERT_FALSE(h.excludes(e.pattern_type, num_props(e))) << e.pattern_type;
    } else {
      for (const auto& t : pattern_labels(e.pattern_type)) ASSERT_FALSE(h.pattern_types.contains(t));
    }
  }
  // Letters-in-order instances of every allowed pair avoid every held-out formula.
  synth_options ordered = o;
  ordered.letters_in_order = true;
  const synthesizer gen2(ordered);
  for (const auto& [p, n] : gen2.allowed_pairs()) {
    if (n > 5) continue;
    EXPECT_FALSE(held_formulas.contains(gen2.sample_pattern(p, n, rng).ltl))
        << ltl::pattern_name(p) << " " << n;
  }
}

TEST(synthetic, restricts_letters_and_counts_surface_forms) {
  synth_options o;
  o.letters = {"k", "l", "z"};
  o.max_props = 3;
  const synthesizer gen(o);
  std::mt19937_64 rng(1);
  for (int i = 0; i < 2000; ++i) {
    const auto e = gen.sample(rng);
    for (const auto& p : e.props) EXPECT_TRUE(p == "k" || p == "l" || p == "z") << p;
  }
  for (pattern p : ltl::all_patterns()) {
    if (!ltl::in_paper_dataset(p)) continue;
    const int n = counted(p) ? 3 : 2;
    const auto sc = gen.count_surface_forms(p, n, 300);
    EXPECT_GT(sc.derivations, 1000.0) << ltl::pattern_name(p);
    EXPECT_GT(sc.distinct_sampled, 100u) << ltl::pattern_name(p);
    EXPECT_LE(static_cast<double>(sc.distinct_sampled), sc.derivations);
  }
}

TEST(jsonl, round_trips_and_names_bad_lines) {
  record r;
  r.text = "go to the \"red\" door then b";
  r.ltl = "F & door F b";
  r.lifted_text = "go to a then b";
  r.lifted_ltl = "F & a F b";
  r.pattern_type = "sequenced_visit";
  r.props = {"a", "b"};
  r.spans = {{6, 20, "a"}};
  r.groundings = {{"a", "door"}, {"b", "b"}};
  r.source = "test";
  r.csv_row = 4;
  const auto line = to_json_line(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const auto back = parse_json_line(line);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back.value, r);
  const std::string text = line + "\n\n{\"text\": \"x\"}\nnot json\n" + line + "\n" +
                           "{\"text\":\"ab\",\"ltl\":\"F a\",\"spans\":[{\"begin\":1,\"end\":9}]}\n";
  const auto all = parse_jsonl(text);
  EXPECT_EQ(all.value.size(), 2u);
  ASSERT_EQ(all.errors.size(), 3u) << all.message();
  EXPECT_EQ(all.errors[0].where.line, 3u);
  EXPECT_EQ(all.errors[1].where.line, 4u);
  EXPECT_EQ(all.errors[2].where.line, 6u);
  const auto lifted = to_lifted_example(back.value);
  EXPECT_EQ(lifted.utterance, "go to a then b");
  EXPECT_EQ(pattern_labels("visit+global_avoidance"),
            (std::vector<std::string>{"visit", "global_avoidance"}));
}

}  // namespace
}  // namespace lang2ltl::data
