// SPDX-License-Identifier: MIT
// Debian's `lbt` (GPVW translator) as a second oracle: for small random formulas,
// A_lbt(f) ⊗ A_ours(!f) and A_ours(f) ⊗ A_lbt(!f) must be empty. W, M and R are rewritten
// into U and V first (lbt lacks them). Skipped when /usr/bin/lbt is missing.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "aut_util.hh"
#include "lang2ltl/automata/emptiness.hh"
#include "lang2ltl/automata/translate.hh"
#include "lang2ltl/ltl/print.hh"
#include "lang2ltl/ltl/random.hh"

namespace lang2ltl::automata {
namespace {

using ltl::formula;
using ltl::op;

// LBT prefix text for lbt: binary & |, V for release, W/M rewritten, p<i> propositions.
std::string to_lbt_for_lbt(formula f) {
  auto bin = [](const char* o, const std::string& a, const std::string& b) {
    return std::string(o) + " " + a + " " + b;
  };
  switch (f.kind()) {
    case op::ff: return "f";
    case op::tt: return "t";
    case op::ap: return f.ap_name();
    case op::Not: return "! " + to_lbt_for_lbt(f[0]);
    case op::X: return "X " + to_lbt_for_lbt(f[0]);
    case op::F: return "F " + to_lbt_for_lbt(f[0]);
    case op::G: return "G " + to_lbt_for_lbt(f[0]);
    case op::Xor: return bin("^", to_lbt_for_lbt(f[0]), to_lbt_for_lbt(f[1]));
    case op::Implies: return bin("i", to_lbt_for_lbt(f[0]), to_lbt_for_lbt(f[1]));
    case op::Equiv: return bin("e", to_lbt_for_lbt(f[0]), to_lbt_for_lbt(f[1]));
    case op::U: return bin("U", to_lbt_for_lbt(f[0]), to_lbt_for_lbt(f[1]));
    case op::R: return bin("V", to_lbt_for_lbt(f[0]), to_lbt_for_lbt(f[1]));
    case op::W: {  // f W g = (f U g) | G f
      const std::string a = to_lbt_for_lbt(f[0]), b = to_lbt_for_lbt(f[1]);
      return bin("|", bin("U", a, b), "G " + a);
    }
    case op::M: {  // f M g = g U (f & g)
      const std::string a = to_lbt_for_lbt(f[0]), b = to_lbt_for_lbt(f[1]);
      return bin("U", b, bin("&", a, b));
    }
    case op::And:
    case op::Or: {
      const char* o = f.is(op::And) ? "&" : "|";
      std::string s = to_lbt_for_lbt(f[f.num_children() - 1]);
      for (std::size_t i = f.num_children() - 1; i-- > 0;) s = bin(o, to_lbt_for_lbt(f[i]), s);
      return s;
    }
  }
  return "?";
}

bool have_lbt() {
  struct stat st;
  return ::stat("/usr/bin/lbt", &st) == 0;
}

tgba lbt_automaton(formula f, const std::vector<formula>& props) {
  const std::string out = test::run_command("/usr/bin/lbt", to_lbt_for_lbt(f) + "\n");
  return test::read_lbtt(out, props);
}

TEST(LbtOracle, ReaderUnderstandsLbtOutput) {
  if (!have_lbt()) GTEST_SKIP() << "/usr/bin/lbt not installed";
  const std::vector<formula> props{formula::ap("p0"), formula::ap("p1")};
  const tgba a = lbt_automaton(ltl::parse_lbt("U p0 p1").value, props);
  EXPECT_GE(a.num_states(), 2u);
  const letter P0 = 1, P1 = 2;
  const std::vector<letter> p0p1{P0, P1}, none{0}, p0{P0};
  EXPECT_TRUE(accepts(a, p0p1, none));
  EXPECT_FALSE(accepts(a, none, p0));
  EXPECT_FALSE(accepts(a, {}, p0));
}

TEST(LbtOracle, ProductsWithLbtAreEmpty) {
  if (!have_lbt()) GTEST_SKIP() << "/usr/bin/lbt not installed";
  ltl::random_formula_options ro;
  ro.seed = 4242;
  ro.min_size = 3;
  ro.max_size = 12;
  ro.propositions = {"p0", "p1", "p2"};
  ltl::random_formula_generator gen(ro);
  const std::vector<formula> props{formula::ap("p0"), formula::ap("p1"), formula::ap("p2")};
  ltl::random_lasso_options lo;
  lo.seed = 17;
  lo.propositions = props;
  ltl::random_lasso_generator words(lo);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < test::scaled(100); ++i) {
    const formula f = gen.next();
    const formula nf = formula::Not(f);
    const tgba lf = lbt_automaton(f, props), lnf = lbt_automaton(nf, props);
    const tgba of = translate(f), onf = translate(nf);
    ASSERT_FALSE(intersects(lf, onf)) << "A_lbt(f) & A_ours(!f) for " << ltl::to_infix(f);
    ASSERT_FALSE(intersects(of, lnf)) << "A_ours(f) & A_lbt(!f) for " << ltl::to_infix(f);
    // The oracle itself agrees with the evaluator (so a broken reader cannot pass silently).
    for (int k = 0; k < 3; ++k) {
      const ltl::lasso w = words.next();
      ASSERT_EQ(accepts(lf, test::to_letters(lf, w.prefix), test::to_letters(lf, w.cycle)),
                ltl::holds(f, w))
          << "lbt on " << ltl::to_infix(f);
    }
    ++checked;
  }
  EXPECT_EQ(checked, test::scaled(100));
}

}  // namespace
}  // namespace lang2ltl::automata
