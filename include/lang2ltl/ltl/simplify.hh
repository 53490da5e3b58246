// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Negation normal form and a small set of cheap, sound rewritings (ltl stage), each behind
/// its own flag so that a differential test can blame the rule that is wrong. No language
/// containment is used. Entry points: `to_nnf`, `simplify`.

#include "lang2ltl/ltl/formula.hh"

namespace lang2ltl::ltl {

/// Negation normal form: `^ -> <->` expanded, `!` pushed down to propositions with the
/// dualities !X=X!, !F=G!, !G=F!, !(U)=R, !(R)=U, !(W)=M, !(M)=W. Keeps F G U R W M X.
/// `a ^ b` becomes `(a & !b) | (!a & b)`, `a <-> b` becomes `(a & b) | (!a & !b)`.
/// \pre f.depth() <= 100000 (throws std::invalid_argument otherwise).
formula to_nnf(formula f);

/// Syntactic pure eventuality (Etessami–Holzmann): u·v ⊨ f whenever v ⊨ f. Sufficient test.
bool is_eventual(formula f);
/// Syntactic pure universality: v ⊨ f whenever u·v ⊨ f. Sufficient test.
bool is_universal(formula f);

/// One flag per rule; all rules are sound (checked against the lasso evaluator in tests).
struct simplify_options {
  /// Convert to NNF before simplifying.
  bool nnf = false;
  /// `x & !x = 0`, `x | !x = 1` among the operands of one n-ary operator.
  bool complement_literals = true;
  /// `a & (a | b) = a`, `a | (a & b) = a`.
  bool absorption = true;
  /// `Fa | Fb = F(a|b)`, `Ga & Gb = G(a&b)`, `Xa & Xb = X(a&b)`, `Xa | Xb = X(a|b)`.
  bool merge_unary = true;
  /// `(f U g) | (f U h) = f U (g|h)`, `(f U g) & (h U g) = (f&h) U g`, and the duals for
  /// R, W and M.
  bool merge_binary = true;
  /// `FXf = XFf`, `GXf = XGf` (X pulled outwards).
  bool pull_x = true;
  /// `FGFf = GFf`, `GFGf = FGf`, `F(f U g) = Fg`, `G(f R g) = Gg`, `F(f M g) = F(f&g)`,
  /// `G(f W g) = G(f|g)`.
  bool absorb_temporal = true;
  /// With e a pure eventuality and u purely universal: `Fe = e`, `f U e = e`, `Gu = u`,
  /// `f R u = u`, `Xf = f` when f is both, `f U (!f & e) = F(!f & e)` and
  /// `f R (!f | u) = G(!f | u)`.
  bool eventual_universal = true;
  /// With e a pure eventuality and u purely universal: `GF(f & e) = GFf & GFe` and
  /// `FG(f | u) = FGf | FGu` (infinitely often f and e: e, holding infinitely often, holds
  /// everywhere). Splits `G F` over long eventuality chains into independent parts.
  bool split_infinitely_often = true;
};

/// Applies the enabled rules bottom-up until none applies. Result is equivalent to `f`.
/// \pre f.depth() <= 100000 (throws std::invalid_argument otherwise).
formula simplify(formula f, const simplify_options& options = {});

}  // namespace lang2ltl::ltl
