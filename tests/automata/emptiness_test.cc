// SPDX-License-Identifier: MIT
// Emptiness, witnesses, products and membership on hand-built automata.
#include <gtest/gtest.h>

#include "lang2ltl/automata/emptiness.hh"
#include "lang2ltl/automata/translate.hh"
#include "lang2ltl/ltl/parse.hh"

namespace lang2ltl::automata {
namespace {

using ltl::formula;

// The run follows real edges, and its cycle sees every mark.
void expect_valid_run(const tgba& a, const lasso_run& r) {
  ASSERT_EQ(r.prefix.size(), r.prefix_states.size());
  ASSERT_EQ(r.cycle.size(), r.cycle_states.size());
  ASSERT_FALSE(r.cycle.empty());
  std::vector<std::uint32_t> states = r.prefix_states;
  states.insert(states.end(), r.cycle_states.begin(), r.cycle_states.end());
  std::vector<letter> letters = r.prefix;
  letters.insert(letters.end(), r.cycle.begin(), r.cycle.end());
  EXPECT_EQ(states.front(), a.initial());
  mark_set seen = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const std::uint32_t next = i + 1 < states.size() ? states[i + 1] : r.cycle_states.front();
    bool found = false;
    for (const edge& e : a.out(states[i])) {
      if (e.dst == next && e.label.matches(letters[i])) {
        found = true;
        if (i >= r.prefix.size()) seen |= e.marks;  // best case over parallel edges
      }
    }
    EXPECT_TRUE(found) << "step " << i;
  }
  EXPECT_EQ(seen & a.all_marks(), a.all_marks());
}

TEST(Emptiness, HandBuilt) {
  const formula p = formula::ap("p");
  tgba a({p}, 2);
  for (int i = 0; i < 4; ++i) a.add_state();
  a.add_edge(0, 1, cube{1, 0});
  a.add_edge(1, 2, cube{}, 1);
  a.add_edge(2, 1, cube{0, 1}, 0);
  a.add_edge(2, 3, cube{}, 2);
  a.add_edge(3, 3, cube{}, 0);
  // Cycle 1-2-1 has only mark 0; 3 loops without marks: empty.
  EXPECT_TRUE(is_empty(a));
  EXPECT_FALSE(find_accepting_run(a).has_value());
  a.add_edge(3, 2, cube{1, 0}, 2);  // now 1-2-3-2-1 sees both marks
  EXPECT_FALSE(is_empty(a));
  auto r = find_accepting_run(a);
  ASSERT_TRUE(r.has_value());
  expect_valid_run(a, *r);
}

TEST(Emptiness, NoAcceptanceSetsNeedsACycle) {
  tgba a({}, 0);
  a.add_state();
  a.add_state();
  a.add_edge(0, 1, cube{});
  EXPECT_TRUE(is_empty(a));
  a.add_edge(1, 1, cube{});
  EXPECT_FALSE(is_empty(a));
  expect_valid_run(a, *find_accepting_run(a));
}

TEST(Emptiness, DeepChainNeedsNoRecursion) {
  tgba a({formula::ap("p")}, 1);
  const std::uint32_t n = 100000;
  for (std::uint32_t i = 0; i < n; ++i) a.add_state();
  for (std::uint32_t i = 0; i + 1 < n; ++i) a.add_edge(i, i + 1, cube{});
  a.add_edge(n - 1, n / 2, cube{}, 1);
  auto r = find_accepting_run(a);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->prefix.size(), n / 2);
  EXPECT_EQ(r->cycle.size(), n - n / 2);
  a.add_edge(n - 1, n - 1, cube{}, 0);
}

TEST(Emptiness, WitnessesOfTranslations) {
  for (const char* s : {"GFa & GFb & GF!a", "F(a & X(b U c)) & G(c -> X!c)", "a U (b M X c)",
                        "G(a -> F b) & G(b -> F !b) & F a"}) {
    const formula f = ltl::parse_formula(s).value;
    const tgba a = translate(f);
    auto r = find_accepting_run(a);
    ASSERT_TRUE(r.has_value()) << s;
    expect_valid_run(a, *r);
    EXPECT_TRUE(accepts(a, r->prefix, r->cycle)) << s;
  }
}

TEST(Emptiness, ProductAndIntersection) {
  const formula f = ltl::parse_formula("GF a").value, g = ltl::parse_formula("FG !a").value;
  const formula h = ltl::parse_formula("F b").value;
  const tgba a = translate(f), b = translate(g), c = translate(h);
  EXPECT_FALSE(intersects(a, b));
  EXPECT_TRUE(is_empty(product(a, b)));
  EXPECT_TRUE(intersects(a, c));
  const tgba p = product(a, c);
  EXPECT_EQ(p.aps().size(), 2u);
  EXPECT_FALSE(is_empty(p));
  auto r = intersection_run(a, c);
  ASSERT_TRUE(r.has_value());
  // The witness letters are over product_aps(a, c) and are accepted by the product.
  EXPECT_EQ(product_aps(a, c).size(), 2u);
  EXPECT_TRUE(accepts(p, r->prefix, r->cycle));
  expect_valid_run(p, *find_accepting_run(p));
}

TEST(Emptiness, AcceptsRejectsEmptyCycle) {
  const tgba a = translate(formula::tt());
  const std::vector<letter> none;
  EXPECT_THROW(accepts(a, none, none), std::invalid_argument);
}

}  // namespace
}  // namespace lang2ltl::automata
