// SPDX-License-Identifier: MIT
#include "backend.hh"

#include "lang2ltl/automata/equivalence.hh"
#include "lang2ltl/ltl/parse.hh"

namespace lang2ltl::eval::detail {

parsed<ltl::formula> read_formula(std::string_view text) {
  return ltl::parse_formula(text);
}

struct equivalence_oracle::impl {
  automata::language_checker checker;
};

equivalence_oracle::equivalence_oracle() : impl_(std::make_unique<impl>()) {}

equivalence_oracle::~equivalence_oracle() = default;

std::optional<bool> equivalence_oracle::are_equivalent(ltl::formula f, ltl::formula g) {
  if (f == g) return true;
  try {
    return impl_->checker.are_equivalent(f, g);
  } catch (const error& e) {
    if (e.which() != error::kind::limit) throw;
    return std::nullopt;
  }
}

}  // namespace lang2ltl::eval::detail
