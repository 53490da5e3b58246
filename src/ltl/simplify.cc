// SPDX-License-Identifier: MIT
// Negation normal form and the flag-guarded rewriting rules. Both are memoized recursive
// rewrites (per call), guarded by a depth precondition.
#include "lang2ltl/ltl/simplify.hh"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

namespace lang2ltl::ltl {
namespace {

constexpr std::size_t max_rewrite_depth = 4096;

void check_depth(formula f, const char* who) {
  if (f.depth() > max_rewrite_depth) {
    throw std::invalid_argument(std::string(who) + ": formula deeper than "
                                + std::to_string(max_rewrite_depth));
  }
}

class nnf_builder {
 public:
  formula run(formula f, bool neg) {
    const std::uint64_t key = (std::uint64_t{f.id()} << 1) | (neg ? 1 : 0);
    if (auto it = memo_.find(key); it != memo_.end())
      return it->second;
    formula r = compute(f, neg);
    memo_.emplace(key, r);
    return r;
  }

 private:
  formula compute(formula f, bool neg) {
    const auto ch = f.children();
    auto each = [&](bool n) {
      std::vector<formula> out;
      out.reserve(ch.size());
      for (const auto& c : ch) out.push_back(run(c, n));
      return out;
    };
    switch (f.kind()) {
      case op::ff:
      case op::tt:
        return neg ? formula::Not(f) : f;
      case op::ap:
        return neg ? formula::Not(f) : f;
      case op::Not:
        return run(ch[0], !neg);
      case op::X:
        return formula::X(run(ch[0], neg));
      case op::F:
        return neg ? formula::G(run(ch[0], true)) : formula::F(run(ch[0], false));
      case op::G:
        return neg ? formula::F(run(ch[0], true)) : formula::G(run(ch[0], false));
      case op::And:
        return neg ? formula::Or(each(true)) : formula::And(each(false));
      case op::Or:
        return neg ? formula::And(each(true)) : formula::Or(each(false));
      case op::U:
        return neg ? formula::R(run(ch[0], true), run(ch[1], true))
                   : formula::U(run(ch[0], false), run(ch[1], false));
      case op::R:
        return neg ? formula::U(run(ch[0], true), run(ch[1], true))
                   : formula::R(run(ch[0], false), run(ch[1], false));
      case op::W:
        return neg ? formula::M(run(ch[0], true), run(ch[1], true))
                   : formula::W(run(ch[0], false), run(ch[1], false));
      case op::M:
        return neg ? formula::W(run(ch[0], true), run(ch[1], true))
                   : formula::M(run(ch[0], false), run(ch[1], false));
      case op::Implies:  // a -> b = !a | b; !(a -> b) = a & !b
        return neg ? formula::And(run(ch[0], false), run(ch[1], true))
                   : formula::Or(run(ch[0], true), run(ch[1], false));
      case op::Xor:
      case op::Equiv: {
        // a <-> b = (a & b) | (!a & !b); a xor b = (a & !b) | (!a & b).
        const bool equiv = (f.kind() == op::Equiv) != neg;
        const formula a = run(ch[0], false), na = run(ch[0], true);
        const formula b = run(ch[1], false), nb = run(ch[1], true);
        return equiv ? formula::Or(formula::And(a, b), formula::And(na, nb))
                     : formula::Or(formula::And(a, nb), formula::And(na, b));
      }
    }
    return f;
  }

  std::unordered_map<std::uint64_t, formula> memo_;
};

class simplifier {
 public:
  explicit simplifier(const simplify_options& o) : o_(o) {}

  formula run(formula f) {
    if (auto it = memo_.find(f); it != memo_.end())
      return it->second;
    std::vector<formula> kids;
    kids.reserve(f.num_children());
    bool changed = false;
    for (const auto& c : f.children()) {
      kids.push_back(run(c));
      changed = changed || kids.back() != c;
    }
    formula g = changed ? formula::make(f.kind(), std::move(kids)) : f;
    // Apply local rules until none fires; each result is simplified again (memoized).
    formula h = rewrite(g);
    if (h != g)
      h = run(h);
    memo_.emplace(f, h);
    if (g != f)
      memo_.emplace(g, h);
    return h;
  }

 private:
  // One local rewriting step at the root of `f` (children already simplified), or `f`.
  formula rewrite(formula f) {
    const auto ch = f.children();
    switch (f.kind()) {
      case op::X:
        if (o_.eventual_universal && is_eventual(ch[0]) && is_universal(ch[0]))
          return ch[0];
        break;
      case op::F: {
        const formula a = ch[0];
        if (o_.eventual_universal && is_eventual(a))
          return a;
        if (o_.pull_x && a.is(op::X))
          return formula::X(formula::F(a[0]));
        if (o_.absorb_temporal) {
          if (a.is(op::G) && a[0].is(op::F))
            return a;  // FGFf = GFf
          if (a.is(op::U))
            return formula::F(a[1]);  // F(f U g) = Fg
          if (a.is(op::M))
            return formula::F(formula::And(a[0], a[1]));  // F(f M g) = F(f&g)
        }
        if (o_.split_infinitely_often && a.is(op::G))
          if (auto s = split_recurrence(a[0], op::Or); s != a[0])
            return s;
        break;
      }
      case op::G: {
        const formula a = ch[0];
        if (o_.eventual_universal && is_universal(a))
          return a;
        if (o_.split_infinitely_often && a.is(op::F))
          if (auto s = split_recurrence(a[0], op::And); s != a[0])
            return s;
        if (o_.pull_x && a.is(op::X))
          return formula::X(formula::G(a[0]));
        if (o_.absorb_temporal) {
          if (a.is(op::F) && a[0].is(op::G))
            return a;  // GFGf = FGf
          if (a.is(op::R))
            return formula::G(a[1]);  // G(f R g) = Gg
          if (a.is(op::W))
            return formula::G(formula::Or(a[0], a[1]));  // G(f W g) = G(f|g)
        }
        break;
      }
      case op::U:
        if (o_.eventual_universal && is_eventual(ch[1]))
          return ch[1];
        if (o_.eventual_universal && ends_at_first_failure(ch[0], ch[1], op::And))
          return formula::F(ch[1]);  // f U (!f & e) = F(!f & e)
        break;
      case op::R:
        if (o_.eventual_universal && is_universal(ch[1]))
          return ch[1];
        if (o_.eventual_universal && ends_at_first_failure(ch[0], ch[1], op::Or))
          return formula::G(ch[1]);  // f R (!f | u) = G(!f | u)
        break;
      case op::And:
      case op::Or:
        return rewrite_nary(f);
      default:
        break;
    }
    return f;
  }

  // G F b (join And) or F G b (join Or) with b's eventual (universal) operands taken out:
  // GF(f & e1 & e2) = GF f & GF e1 & GF e2, FG(f | u) = FG f | FG u. Returns `b` when b has no
  // such operand (or is one alone).
  static formula split_recurrence(formula b, op join) {
    if (!b.is(join)) return b;
    const bool gf = join == op::And;
    std::vector<formula> rest, parts;
    for (formula c : b.children()) {
      if (gf ? is_eventual(c) : is_universal(c)) {
        parts.push_back(c);
      } else {
        rest.push_back(c);
      }
    }
    if (parts.empty()) return b;
    auto wrap = [gf](formula x) {
      return gf ? formula::G(formula::F(x)) : formula::F(formula::G(x));
    };
    std::vector<formula> out;
    if (!rest.empty()) out.push_back(wrap(formula::make(join, std::move(rest))));
    for (formula p : parts) out.push_back(wrap(p));
    return formula::make(join, std::move(out));
  }

  // `f U g` where g is `!f` conjoined with pure eventualities (`join` And), or `f R g` where
  // g is `!f` joined with purely universal formulas (`join` Or). Then f U g = F g: the first
  // position where f fails must be where g holds (f holds before it), and an eventuality that
  // holds at a later position where !f does holds there too; dually f R g = G g.
  static bool ends_at_first_failure(formula f, formula g, op join) {
    const formula not_f = formula::Not(f);
    if (g == not_f) return true;
    if (!g.is(join)) return false;
    bool found = false;
    for (formula c : g.children()) {
      if (c == not_f) {
        found = true;
      } else if (join == op::And ? !is_eventual(c) : !is_universal(c)) {
        return false;
      }
    }
    return found;
  }

  formula rewrite_nary(formula f) {
    const bool is_and = f.is(op::And);
    const auto ch = f.children();
    std::vector<formula> ops(ch.begin(), ch.end());
    if (o_.complement_literals) {
      for (const auto& x : ops) {
        if (std::find(ops.begin(), ops.end(), formula::Not(x)) != ops.end()) {
          return formula::constant(!is_and);
        }
      }
    }
    if (o_.absorption) {
      // a & (a | b) = a: drop an operand of the dual kind that contains another operand.
      const op dual = is_and ? op::Or : op::And;
      for (std::size_t i = 0; i < ops.size(); ++i) {
        if (!ops[i].is(dual))
          continue;
        const auto inner = ops[i].children();
        for (std::size_t j = 0; j < ops.size(); ++j) {
          if (j != i && std::find(inner.begin(), inner.end(), ops[j]) != inner.end()) {
            ops.erase(ops.begin() + static_cast<std::ptrdiff_t>(i));
            return formula::make(f.kind(), std::move(ops));
          }
        }
      }
    }
    if (o_.merge_unary) {
      // Ga & Gb = G(a & b), Xa & Xb = X(a & b); Fa | Fb = F(a | b), Xa | Xb = X(a | b).
      const op mergeable[2] = {is_and ? op::G : op::F, op::X};
      for (op u : mergeable) {
        std::vector<formula> inner, rest;
        for (const auto& x : ops) (x.is(u) ? inner.push_back(x[0]) : rest.push_back(x));
        if (inner.size() >= 2) {
          formula merged = formula::make(f.kind(), std::move(inner));
          rest.push_back(formula::make(u, {merged}));
          return formula::make(f.kind(), std::move(rest));
        }
      }
    }
    if (o_.merge_binary) {
      // Or:  (f U g) | (f U h) = f U (g|h);  (f W g) | (f W h) = f W (g|h)   (same left)
      //      (f R g) | (h R g) = (f|h) R g;  (f M g) | (h M g) = (f|h) M g   (same right)
      // And: (f R g) & (f R h) = f R (g&h);  (f M g) & (f M h) = f M (g&h)   (same left)
      //      (f U g) & (h U g) = (f&h) U g;  (f W g) & (h W g) = (f&h) W g   (same right)
      const op same_left[2] = {is_and ? op::R : op::U, is_and ? op::M : op::W};
      const op same_right[2] = {is_and ? op::U : op::R, is_and ? op::W : op::M};
      for (int side = 0; side < 2; ++side) {
        for (op b : side == 0 ? same_left : same_right) {
          for (std::size_t i = 0; i < ops.size(); ++i) {
            if (!ops[i].is(b))
              continue;
            const formula key = ops[i][side == 0 ? 0 : 1];
            std::vector<formula> group, rest;
            for (const auto& x : ops) {
              if (x.is(b) && x[side == 0 ? 0 : 1] == key) {
                group.push_back(x[side == 0 ? 1 : 0]);
              } else {
                rest.push_back(x);
              }
            }
            if (group.size() < 2)
              continue;
            const formula merged = formula::make(f.kind(), std::move(group));
            rest.push_back(side == 0 ? formula::make(b, {key, merged})
                                     : formula::make(b, {merged, key}));
            return formula::make(f.kind(), std::move(rest));
          }
        }
      }
    }
    return f;
  }

  const simplify_options& o_;
  std::unordered_map<formula, formula> memo_;
};

}  // namespace

formula to_nnf(formula f) {
  check_depth(f, "to_nnf");
  if (f.is_nnf())
    return f;
  nnf_builder b;
  return b.run(f, false);
}

bool is_eventual(formula f) {
  return f.is_eventual();
}

bool is_universal(formula f) {
  return f.is_universal();
}

formula simplify(formula f, const simplify_options& options) {
  check_depth(f, "simplify");
  if (options.nnf)
    f = to_nnf(f);
  simplifier s(options);
  return s.run(f);
}

}  // namespace lang2ltl::ltl
