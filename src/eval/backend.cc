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

bool equivalence_oracle::are_equivalent(ltl::formula f, ltl::formula g) {
  return f == g || impl_->checker.are_equivalent(f, g);
}

}  // namespace lang2ltl::eval::detail
