// SPDX-License-Identifier: MIT
#include "lang2ltl/ltl/substitute.hh"

#include <vector>

namespace lang2ltl::ltl {

namespace {

formula substitute_memo(formula f, const std::unordered_map<std::string, formula>& by_name,
                        std::unordered_map<std::uint32_t, formula>& memo) {
  if (f.is_ap()) {
    auto it = by_name.find(f.ap_name());
    return it == by_name.end() ? f : it->second;
  }
  if (f.num_children() == 0) return f;
  if (auto it = memo.find(f.id()); it != memo.end()) return it->second;
  std::vector<formula> kids;
  kids.reserve(f.num_children());
  for (auto c : f.children()) kids.push_back(substitute_memo(c, by_name, memo));
  formula out = formula::make(f.kind(), std::move(kids));
  memo.emplace(f.id(), out);
  return out;
}

}  // namespace

formula substitute(formula f, const std::unordered_map<std::string, formula>& by_name) {
  std::unordered_map<std::uint32_t, formula> memo;
  return substitute_memo(f, by_name, memo);
}

}  // namespace lang2ltl::ltl
