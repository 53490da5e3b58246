// SPDX-License-Identifier: MIT
#include "lang2ltl/automata/tgba.hh"

#include <algorithm>
#include <stdexcept>

namespace lang2ltl::automata {

tgba::tgba(std::vector<ltl::formula> aps, unsigned num_acceptance_sets)
    : aps_(std::move(aps)) {
  if (aps_.size() > 64) throw std::invalid_argument("an automaton has at most 64 propositions");
  set_num_acceptance_sets(num_acceptance_sets);
}

void tgba::set_num_acceptance_sets(unsigned n) {
  if (n > 32) throw std::invalid_argument("an automaton has at most 32 acceptance sets");
  num_sets_ = n;
}

std::uint32_t tgba::add_state() {
  out_.emplace_back();
  names_.emplace_back();
  return num_states() - 1;
}

void tgba::add_edge(std::uint32_t src, std::uint32_t dst, cube label, mark_set marks) {
  if (src >= num_states() || dst >= num_states()) {
    throw std::invalid_argument("edge between unknown states");
  }
  out_[src].push_back(edge{src, dst, label, marks});
}

std::size_t tgba::num_edges() const noexcept {
  std::size_t n = 0;
  for (const auto& es : out_) n += es.size();
  return n;
}

const std::string& tgba::state_name(std::uint32_t q) const noexcept { return names_[q]; }

void tgba::set_state_name(std::uint32_t q, std::string name) { names_.at(q) = std::move(name); }

letter tgba::letter_of(std::span<const ltl::formula> true_aps) const noexcept {
  letter l = 0;
  for (std::size_t i = 0; i < aps_.size(); ++i) {
    if (std::find(true_aps.begin(), true_aps.end(), aps_[i]) != true_aps.end()) {
      l |= letter{1} << i;
    }
  }
  return l;
}

}  // namespace lang2ltl::automata
