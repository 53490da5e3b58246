// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// LTL formulas (ltl stage): immutable, hash-consed values. Two formulas are structurally equal
/// exactly when their ids are equal. Builders apply Spot's trivial identities (constant folding,
/// `!!f = f`, `FFf = Ff`, flattened, sorted and de-duplicated n-ary `&`/`|`, ...), so every
/// formula is kept in one canonical shape. Entry point: the `formula::` builders.
///
/// Nodes live in a process-wide, mutex-guarded intern table and are never freed (the only
/// global of the library, documented in docs/design.md): handles are plain pointers, cheap to
/// copy and safe to share between threads.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lang2ltl::ltl {

/// Operators. Notation-like names, as Spot's `op`.
enum class op : std::uint8_t {
  ff,       ///< false
  tt,       ///< true
  ap,       ///< atomic proposition
  Not,      ///< !f
  X,        ///< next
  F,        ///< eventually
  G,        ///< globally
  Xor,      ///< f ^ g
  Implies,  ///< f -> g
  Equiv,    ///< f <-> g
  U,        ///< strong until
  R,        ///< weak release (LBT `V`/`R`)
  W,        ///< weak until
  M,        ///< strong release
  And,      ///< n-ary conjunction, operands sorted and distinct
  Or,       ///< n-ary disjunction, operands sorted and distinct
};

/// Human name of an operator ("and", "U", ...), for messages.
std::string_view op_name(op o) noexcept;

struct node;  // defined in formula.cc

/// A handle to an interned formula node.
class formula {
 public:
  /// The default handle is `false`.
  formula() noexcept;

  // ---- builders (apply the trivial identities) ------------------------------------------
  static formula tt();
  static formula ff();
  static formula constant(bool value);
  /// An atomic proposition. Any non-empty name is allowed; printers quote when needed.
  static formula ap(std::string_view name);
  static formula Not(formula f);
  static formula X(formula f);
  static formula F(formula f);
  static formula G(formula f);
  static formula U(formula f, formula g);
  static formula R(formula f, formula g);
  static formula W(formula f, formula g);
  static formula M(formula f, formula g);
  static formula Xor(formula f, formula g);
  static formula Implies(formula f, formula g);
  static formula Equiv(formula f, formula g);
  static formula And(std::vector<formula> fs);
  static formula Or(std::vector<formula> fs);
  static formula And(formula f, formula g) { return And(std::vector<formula>{f, g}); }
  static formula Or(formula f, formula g) { return Or(std::vector<formula>{f, g}); }
  /// Builds a node of kind `o` from `children` (arity must match `o`); for generic rewriting.
  static formula make(op o, std::vector<formula> children);

  // ---- structure -------------------------------------------------------------------------
  op kind() const noexcept;
  /// Unique, dense id; equal ids <=> structurally equal formulas.
  std::uint32_t id() const noexcept;
  /// Number of children (0 for constants and propositions).
  std::size_t num_children() const noexcept;
  formula operator[](std::size_t i) const noexcept;
  std::span<const formula> children() const noexcept;
  /// The proposition's name; empty for other kinds.
  const std::string& ap_name() const noexcept;

  bool is(op o) const noexcept { return kind() == o; }
  bool is_tt() const noexcept { return kind() == op::tt; }
  bool is_ff() const noexcept { return kind() == op::ff; }
  bool is_constant() const noexcept { return kind() == op::tt || kind() == op::ff; }
  bool is_ap() const noexcept { return kind() == op::ap; }

  // ---- cached properties -----------------------------------------------------------------
  /// Number of nodes of the formula as a tree (shared subformulas counted each time),
  /// with n-ary operators counted as n-1 binary ones, like Spot's `length`.
  std::size_t length() const noexcept;
  /// Height of the syntax tree (a proposition has depth 1).
  std::size_t depth() const noexcept;
  /// The atomic propositions occurring in the formula, sorted by name, distinct.
  std::span<const formula> atomic_propositions() const noexcept;
  /// No temporal operator at all.
  bool is_boolean() const noexcept;
  /// Contains no X: then the formula is stutter-invariant (sufficient, not necessary).
  bool is_syntactic_stutter_invariant() const noexcept;
  /// Syntactic safety (Spot's `is_syntactic_safety`): every violation has a bad prefix.
  bool is_syntactic_safety() const noexcept;
  /// Syntactic guarantee / co-safety (Spot's `is_syntactic_guarantee`).
  bool is_syntactic_guarantee() const noexcept;
  /// Negation normal form: `!` only on propositions, and no `^ -> <->`.
  bool is_nnf() const noexcept;
  /// Syntactic pure eventuality (Etessami–Holzmann): u·v ⊨ f whenever v ⊨ f (sufficient).
  bool is_eventual() const noexcept;
  /// Syntactic pure universality: v ⊨ f whenever u·v ⊨ f (sufficient).
  bool is_universal() const noexcept;

  friend bool operator==(formula a, formula b) noexcept { return a.n_ == b.n_; }
  friend bool operator!=(formula a, formula b) noexcept { return a.n_ != b.n_; }
  /// Order by id: fast, but depends on the order formulas were created.
  friend bool operator<(formula a, formula b) noexcept { return a.id() < b.id(); }

  const node* raw() const noexcept { return n_; }

 private:
  explicit formula(const node* n) noexcept : n_(n) {}
  friend struct detail_access;
  const node* n_;
};

/// The canonical total order of operands in n-ary `&`/`|`: structural and independent of the
/// order formulas were created in, so printing is deterministic across runs. Propositions come
/// first (by name), then by operator, then children lexicographically.
int structural_compare(formula a, formula b) noexcept;

/// Number of formulas interned so far (for tests and memory reports).
std::size_t num_interned_formulas();

}  // namespace lang2ltl::ltl

template <>
struct std::hash<lang2ltl::ltl::formula> {
  std::size_t operator()(lang2ltl::ltl::formula f) const noexcept { return f.id(); }
};
