// SPDX-License-Identifier: MIT
// Pattern recognition: every catalogue instance is recognized with random proposition names
// in random argument orders, alone and in conjunctions / disjunctions of two; every reported
// reading rebuilds the formula; documented tie-breaks and ambiguities.
#include "lang2ltl/ltl/recognize.hh"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/simplify.hh"

namespace lang2ltl::ltl {
namespace {

formula lbt(std::string_view text) {
  auto r = parse_lbt(text);
  EXPECT_TRUE(r.ok()) << text << ": " << r.message();
  return r.value;
}

formula infix(std::string_view text) {
  auto r = parse_infix(text);
  EXPECT_TRUE(r.ok()) << text << ": " << r.message();
  return r.value;
}

std::vector<formula> aps(std::initializer_list<const char*> names) {
  std::vector<formula> out;
  for (const char* n : names) out.push_back(formula::ap(n));
  return out;
}

pattern_instance inst(pattern p, std::vector<formula> props, int n = 0) {
  const int k = static_cast<int>(props.size());
  return {p, std::move(props), n == 0 ? k : n};
}

formula build(const pattern_instance& i) {
  return instantiate_formula(i.p, i.props, arity(i.p).kind == arity_kind::counted ? i.n : 0);
}

// The argument order recognition reports: sorted for symmetric patterns (G(a <-> b) is
// G(b <-> a)), rotated to the
// smallest name for the cyclic ones.
pattern_instance canonical(pattern_instance i) {
  auto by_name = [](formula a, formula b) { return a.ap_name() < b.ap_name(); };
  if (i.p == pattern::visit || i.p == pattern::patrolling || i.p == pattern::global_avoidance
      || i.p == pattern::bound_reaction) {
    std::sort(i.props.begin(), i.props.end(), by_name);
  }
  if (i.p == pattern::fair_visit || i.p == pattern::fair_patrolling) {
    std::rotate(i.props.begin(), std::min_element(i.props.begin(), i.props.end(), by_name),
                i.props.end());
  }
  return i;
}

std::vector<std::vector<pattern_instance>> readings(const recognition& r) {
  std::vector<std::vector<pattern_instance>> out{r.parts};
  out.insert(out.end(), r.alternatives.begin(), r.alternatives.end());
  return out;
}

bool same_multiset(std::vector<pattern_instance> a, std::vector<pattern_instance> b) {
  if (a.size() != b.size())
    return false;
  for (const auto& x : a) {
    auto it = std::find(b.begin(), b.end(), x);
    if (it == b.end())
      return false;
    b.erase(it);
  }
  return true;
}

bool has_reading(const recognition& r, const std::vector<pattern_instance>& want) {
  for (const auto& rd : readings(r)) {
    if (same_multiset(rd, want))
      return true;
  }
  return false;
}

// Every reading must rebuild the formula (after NNF), joined with the shape's operator.
void expect_readings_rebuild(const recognition& r, formula f) {
  const formula target = to_nnf(f);
  for (const auto& rd : readings(r)) {
    std::vector<formula> fs;
    for (const auto& i : rd) fs.push_back(to_nnf(build(i)));
    formula joined =
        r.shape == recognition::shape_kind::disjunction ? formula::Or(fs) : formula::And(fs);
    EXPECT_EQ(joined, target);
  }
}

// Random, distinct, grounded-looking proposition names.
class namer {
 public:
  explicit namer(unsigned seed) : rng_(seed) {}

  std::vector<formula> fresh(std::size_t k) {
    static const char* stems[] = {"desk", "kitchen", "door", "room", "bank", "park", "p", "x"};
    std::vector<formula> out;
    while (out.size() < k) {
      std::string name =
          std::string(stems[rng_() % 8]) + "_" + std::to_string(counter_++ * 7 % 1000);
      out.push_back(formula::ap(name));
    }
    std::shuffle(out.begin(), out.end(), rng_);
    return out;
  }

  std::mt19937& rng() { return rng_; }

 private:
  std::mt19937 rng_;
  int counter_ = 0;
};

// A catalogue entry as an instance over fresh names.
pattern_instance random_instance(const catalogue_entry& e, namer& names) {
  const bool counted = arity(e.p).kind == arity_kind::counted;
  return inst(e.p, names.fresh(e.props.size()), counted ? e.n : 0);
}

TEST(Recognize, EveryCatalogueInstanceWithRandomNamesAndOrders) {
  namer names(42);
  pattern_recognizer rec;
  recognize_options paper_only;
  paper_only.include_menghi = false;
  pattern_recognizer paper(paper_only);
  for (const auto& e : catalogue(5, true)) {
    for (int trial = 0; trial < 3; ++trial) {
      const auto want = random_instance(e, names);
      const formula f = build(want);
      const auto r = trial == 0 ? recognize(f) : rec.recognize(f);
      EXPECT_EQ(r.shape, recognition::shape_kind::single) << to_string(want);
      EXPECT_TRUE(r.unmatched.empty());
      EXPECT_FALSE(r.truncated);
      EXPECT_TRUE(has_reading(r, {canonical(want)}))
          << to_string(want) << " read as " << (r.parts.empty() ? "-" : to_string(r.parts[0]));
      expect_readings_rebuild(r, f);
      // Only the documented coincidences have a second reading.
      const bool ambiguous = (f.is(op::F) && f[0].is_ap())
                             || (e.n == 2
                                 && (e.p == pattern::ordered_patrolling
                                     || e.p == pattern::strictly_ordered_patrolling));
      EXPECT_EQ(r.alternatives.size(), ambiguous ? 1u : 0u) << to_string(want);
      // Without the Menghi patterns they are never reported.
      const auto rp = paper.recognize(f);
      for (const auto& rd : readings(rp)) {
        for (const auto& i : rd) EXPECT_TRUE(in_paper_dataset(i.p));
      }
      EXPECT_EQ(rp.shape == recognition::shape_kind::single, in_paper_dataset(e.p));
    }
  }
}

TEST(Recognize, LargeArgumentListsAndVisitCounts) {
  namer names(7);
  for (pattern p : {pattern::visit, pattern::sequenced_visit, pattern::ordered_visit,
                    pattern::strictly_ordered_visit, pattern::patrolling, pattern::global_avoidance,
                    pattern::fair_visit, pattern::sequenced_patrolling, pattern::ordered_patrolling,
                    pattern::strictly_ordered_patrolling, pattern::fair_patrolling}) {
    for (std::size_t k : {6u, 7u}) {
      const auto want = inst(p, names.fresh(k));
      const auto r = recognize(build(want));
      ASSERT_EQ(r.shape, recognition::shape_kind::single) << to_string(want);
      EXPECT_EQ(r.parts, std::vector{canonical(want)}) << to_string(r.parts[0]);
    }
  }
  for (pattern p : {pattern::lower_restricted_avoidance, pattern::upper_restricted_avoidance,
                    pattern::exact_restricted_avoidance}) {
    for (int n : {7, 12, 20}) {
      const auto want = inst(p, names.fresh(1), n);
      const auto r = recognize(build(want));
      ASSERT_EQ(r.shape, recognition::shape_kind::single);
      EXPECT_EQ(r.parts, std::vector{want}) << to_string(r.parts[0]);
    }
  }
}

// Instances whose conjuncts all join the same group (F p / G F p / G !p) merge into one
// instance when conjoined: visit(a) & visit(b) is visit(a, b).
int merge_family(const catalogue_entry& e) {
  if (e.p == pattern::visit)
    return 0;
  if (e.p == pattern::lower_restricted_avoidance && e.n == 1)
    return 0;
  if (e.p == pattern::patrolling)
    return 1;
  if (e.p == pattern::global_avoidance)
    return 2;
  return -1;
}

TEST(Recognize, ConjunctionsAndDisjunctionsOfTwoInstances) {
  namer names(2023);
  const auto entries = catalogue(4, true);
  std::uniform_int_distribution<std::size_t> pick(0, entries.size() - 1);
  int conjunctions = 0, merged = 0;
  pattern_recognizer rec;
  for (int trial = 0; trial < 200; ++trial) {
    const auto& e1 = entries[pick(names.rng())];
    const auto& e2 = entries[pick(names.rng())];
    const auto i1 = random_instance(e1, names), i2 = random_instance(e2, names);
    const formula f1 = build(i1), f2 = build(i2);
    const std::string what = to_string(i1) + " with " + to_string(i2);

    const formula both = formula::And(f1, f2);
    const auto rc = rec.recognize(both);
    expect_readings_rebuild(rc, both);
    if (merge_family(e1) >= 0 && merge_family(e1) == merge_family(e2)) {
      EXPECT_EQ(rc.shape, recognition::shape_kind::single) << what;
      ++merged;
    } else {
      EXPECT_EQ(rc.shape, recognition::shape_kind::conjunction) << what;
      EXPECT_TRUE(has_reading(rc, {canonical(i1), canonical(i2)})) << what;
      EXPECT_EQ(rc.parts.size(), 2u) << what;
      ++conjunctions;
    }

    const formula either = formula::Or(f1, f2);
    const auto rd = rec.recognize(either);
    EXPECT_EQ(rd.shape, recognition::shape_kind::disjunction) << what;
    EXPECT_TRUE(has_reading(rd, {canonical(i1), canonical(i2)})) << what;
    expect_readings_rebuild(rd, either);
  }
  EXPECT_GT(conjunctions, 130);
  EXPECT_GT(merged, 0);
}

TEST(Recognize, VisitOneIsAlsoLowerRestrictedAvoidanceOne) {
  const auto r = recognize(lbt("F a"));
  EXPECT_EQ(r.shape, recognition::shape_kind::single);
  EXPECT_EQ(r.parts, (std::vector{inst(pattern::visit, aps({"a"}))}));
  ASSERT_EQ(r.alternatives.size(), 1u);
  EXPECT_EQ(r.alternatives[0],
            (std::vector{inst(pattern::lower_restricted_avoidance, aps({"a"}), 1)}));
  const auto singles = recognize_single(lbt("F a"));
  EXPECT_EQ(singles.size(), 2u);
}

TEST(Recognize, FlattenedConjunctionIsPartitioned) {
  // visit(a, b) & global_avoidance(c): one And of {F a, F b, G !c}.
  const auto r = recognize(lbt("& & F a F b G ! c"));
  EXPECT_EQ(r.shape, recognition::shape_kind::conjunction);
  EXPECT_TRUE(same_multiset(r.parts, {inst(pattern::visit, aps({"a", "b"})),
                                      inst(pattern::global_avoidance, aps({"c"}))}));
  EXPECT_TRUE(r.alternatives.empty());

  const formula big = infix("F b & F a & G !d & G !c & (!f U e) & (!g U f) & F g & G(h -> F j)");
  const auto rb = recognize(big);
  EXPECT_EQ(rb.shape, recognition::shape_kind::conjunction);
  EXPECT_TRUE(same_multiset(rb.parts, {inst(pattern::visit, aps({"a", "b"})),
                                       inst(pattern::global_avoidance, aps({"c", "d"})),
                                       inst(pattern::ordered_visit, aps({"e", "f", "g"})),
                                       inst(pattern::delayed_reaction, aps({"h", "j"}))}))
      << rb.parts.size();
}

TEST(Recognize, TiesAreListedAndTheLargerInstanceWins) {
  // ordered_visit(a, b) & visit(c) = {U(!b, a), F b, F c}: also visit(b, c) &
  // past_avoidance(b, a). Both have two parts; the ordered visit is preferred.
  const auto r = recognize(lbt("& & U ! b a F b F c"));
  EXPECT_EQ(r.shape, recognition::shape_kind::conjunction);
  EXPECT_TRUE(same_multiset(
      r.parts, {inst(pattern::ordered_visit, aps({"a", "b"})), inst(pattern::visit, aps({"c"}))}));
  EXPECT_TRUE(has_reading(
      r, {inst(pattern::visit, aps({"b", "c"})), inst(pattern::past_avoidance, aps({"b", "a"}))}));

  // A strictly ordered visit contains an ordered visit: the whole is one instance.
  const auto rs = recognize(lbt("& & U ! b a F b U ! a U a U ! a b"));
  EXPECT_EQ(rs.shape, recognition::shape_kind::single);
  EXPECT_EQ(rs.parts, (std::vector{inst(pattern::strictly_ordered_visit, aps({"a", "b"}))}));

  // ordered_visit(a,b) & ordered_visit(b,c) vs ordered_visit(a,b,c) & visit(b): the reading
  // with the larger instance comes first, the other is an alternative.
  const auto ro = recognize(lbt("& & U ! b a F b & U ! c b F c"));
  EXPECT_EQ(ro.shape, recognition::shape_kind::conjunction);
  EXPECT_TRUE(same_multiset(ro.parts, {inst(pattern::ordered_visit, aps({"a", "b", "c"})),
                                       inst(pattern::visit, aps({"b"}))}));
  EXPECT_TRUE(has_reading(ro, {inst(pattern::ordered_visit, aps({"a", "b"})),
                               inst(pattern::ordered_visit, aps({"b", "c"}))}));
}

TEST(Recognize, NormalizationReadsEquivalentSpellings) {
  const auto want = std::vector{inst(pattern::delayed_reaction, aps({"a", "b"}))};
  EXPECT_EQ(recognize(lbt("G i a F b")).parts, want);
  EXPECT_EQ(recognize(lbt("G | ! a F b")).parts, want);
  EXPECT_EQ(recognize(infix("G(a -> F b)")).parts, want);
  EXPECT_EQ(recognize(infix("G !(a & G !b)")).parts, want);
  // !(F b | F c) is G !b & G !c after normalization.
  const auto r = recognize(infix("F a & !(F b | F c)"));
  EXPECT_TRUE(same_multiset(r.parts, {inst(pattern::visit, aps({"a"})),
                                      inst(pattern::global_avoidance, aps({"b", "c"}))}));
  recognize_options raw;
  raw.nnf = false;
  EXPECT_EQ(recognize(lbt("G i a F b"), raw).parts, want);
  EXPECT_EQ(recognize(lbt("G | ! a F b"), raw).shape, recognition::shape_kind::unknown);
}

TEST(Recognize, UnknownFormulasAndPartialMatches) {
  for (const char* text : {"U a U b c", "t", "f", "X a", "G a", "F & a b", "& a b", "| a b"}) {
    const auto r = recognize(lbt(text));
    EXPECT_EQ(r.shape, recognition::shape_kind::unknown) << text;
    EXPECT_TRUE(r.parts.empty()) << text;
  }
  const auto r = recognize(lbt("& F a U a U b c"));
  EXPECT_EQ(r.shape, recognition::shape_kind::unknown);
  EXPECT_EQ(r.parts, (std::vector{inst(pattern::visit, aps({"a"}))}));
  EXPECT_EQ(r.unmatched, (std::vector{lbt("U a U b c")}));
  // The strict conjunct alone is no pattern.
  const auto rs = recognize(lbt("& F b U ! a U a U ! a b"));
  EXPECT_EQ(rs.shape, recognition::shape_kind::unknown);
  EXPECT_EQ(rs.unmatched.size(), 1u);
  // A disjunct that is a conjunction of two instances is not decomposed.
  const auto rd = recognize(lbt("| & F a G ! b U c d"));
  EXPECT_EQ(rd.shape, recognition::shape_kind::unknown);
  EXPECT_EQ(rd.parts, (std::vector{inst(pattern::wait, aps({"c", "d"}))}));
  EXPECT_EQ(rd.unmatched.size(), 1u);
  EXPECT_TRUE(recognize_single(lbt("& F a G ! b")).empty());
}

TEST(Recognize, NamesAndShapes) {
  EXPECT_EQ(to_string(inst(pattern::ordered_visit, aps({"a", "desk_b"}))),
            "ordered_visit(a, desk_b)");
  EXPECT_EQ(to_string(inst(pattern::lower_restricted_avoidance, aps({"a"}), 3)),
            "lower_restricted_avoidance(a, n=3)");
  EXPECT_EQ(shape_name(recognition::shape_kind::conjunction), "conjunction");
  EXPECT_EQ(shape_name(recognition::shape_kind::single), "single");
  EXPECT_EQ(recognize_single(lbt("& F b F a")),
            (std::vector{inst(pattern::visit, aps({"a", "b"}))}));
}

}  // namespace
}  // namespace lang2ltl::ltl

namespace lang2ltl::ltl {
namespace {

// Every gold formula of the paper's test splits (letters permuted) reads as its pattern_type
// with its n.
TEST(Recognize, EveryGoldFormulaOfTheTestSplits) {
  const std::string dir = L2L_SHARED_DIR "/data/lang2ltl_lifted/splits/";
  std::set<std::tuple<std::string, int, std::string>> gold;
  std::size_t files = 0;
  // The type-holdout folds partition the 15 patterns, so together they hold every distinct
  // gold formula of the 15 splits (2,130 (pattern, n, formula) triples).
  for (const char* split : {"ltl_type_3_42_fold0", "ltl_type_3_42_fold1", "ltl_type_3_42_fold2",
                            "ltl_type_3_42_fold3", "ltl_type_3_42_fold4"}) {
    const std::string cmd = "gzip -dc '" + dir + split + ".test.tsv.gz'";
    FILE* pipe = popen(cmd.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string text;
    char buf[1 << 16];
    std::size_t got;
    while ((got = fread(buf, 1, sizeof buf, pipe)) > 0) text.append(buf, got);
    ASSERT_EQ(pclose(pipe), 0) << cmd;
    ++files;
    std::size_t pos = text.find('\n') + 1;  // header
    while (pos < text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string::npos)
        end = text.size();
      std::vector<std::string> f(1);
      for (std::size_t i = pos; i < end; ++i) {
        if (text[i] == '\t') {
          f.emplace_back();
        } else if (text[i] != '\r') {
          f.back() += text[i];
        }
      }
      pos = end + 1;
      if (f.size() < 5)
        continue;
      gold.emplace(f[0], std::stoi(f[1]), f[4]);
    }
  }
  EXPECT_EQ(files, 5u);
  EXPECT_EQ(gold.size(), 2130u);
  pattern_recognizer rec;
  for (const auto& [type, n, ltl] : gold) {
    const auto p = pattern_from_name(type);
    ASSERT_TRUE(p.has_value()) << type;
    const auto r = rec.recognize(lbt(ltl));
    ASSERT_EQ(r.shape, recognition::shape_kind::single) << ltl;
    bool found = false;
    for (const auto& rd : readings(r)) found = found || (rd[0].p == *p && rd[0].n == n);
    EXPECT_TRUE(found) << type << " " << n << ": " << ltl;
  }
}

}  // namespace
}  // namespace lang2ltl::ltl
