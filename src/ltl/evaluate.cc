// SPDX-License-Identifier: MIT
// The lasso evaluator: one truth vector per distinct subformula over the positions of
// prefix·cycle, computed bottom-up with an explicit stack. Temporal operators are fixpoints of
// s[i] = step(i, s[succ(i)]); on the loop the value is found by two backward sweeps (the first
// makes s[loop start] exact: a witness, if any, is met within one lap), then one sweep over
// the prefix.
#include "lang2ltl/ltl/evaluate.hh"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace lang2ltl::ltl {
namespace {

using bits = std::vector<char>;

class evaluator {
 public:
  evaluator(std::span<const valuation> prefix, std::span<const valuation> cycle)
      : prefix_(prefix), cycle_(cycle), n_(prefix.size() + cycle.size()), loop_(prefix.size()) {
    if (cycle.empty())
      throw std::invalid_argument("holds: the cycle of a lasso must not be empty");
    for (auto part : {prefix, cycle}) {
      for (const auto& v : part) {
        for (const auto& p : v) {
          if (!p.is_ap()) {
            throw std::invalid_argument("holds: a valuation may contain only propositions");
          }
        }
      }
    }
  }

  const bits& eval(formula root) {
    std::vector<std::pair<formula, bool>> todo{{root, false}};
    while (!todo.empty()) {
      auto [f, expanded] = todo.back();
      todo.pop_back();
      if (memo_.count(f.id()) != 0)
        continue;
      if (!expanded) {
        todo.emplace_back(f, true);
        for (const auto& c : f.children()) {
          if (memo_.count(c.id()) == 0)
            todo.emplace_back(c, false);
        }
        continue;
      }
      memo_.emplace(f.id(), compute(f));
    }
    return memo_.at(root.id());
  }

 private:
  const valuation& letter(std::size_t i) const {
    return i < loop_ ? prefix_[i] : cycle_[i - loop_];
  }

  std::size_t succ(std::size_t i) const { return i + 1 < n_ ? i + 1 : loop_; }

  // Fixpoint of s[i] = step(i, s[succ i]) starting from `init` (false: least, true: greatest).
  template <class Step>
  bits fixpoint(bool init, Step step) const {
    bits s(n_, 0);
    char next = init ? 1 : 0;  // value assumed at the loop start for the first lap
    for (int lap = 0; lap < 2; ++lap) {
      for (std::size_t i = n_; i-- > loop_;) {
        const char after = i + 1 < n_ ? s[i + 1] : next;
        s[i] = step(i, after) ? 1 : 0;
      }
      next = s[loop_];
    }
    for (std::size_t i = loop_; i-- > 0;) s[i] = step(i, s[i + 1]) ? 1 : 0;
    return s;
  }

  bits compute(formula f) const {
    bits s(n_, 0);
    const auto ch = f.children();
    auto kid = [&](std::size_t k) -> const bits& { return memo_.at(ch[k].id()); };
    switch (f.kind()) {
      case op::ff:
        break;
      case op::tt:
        std::fill(s.begin(), s.end(), 1);
        break;
      case op::ap:
        for (std::size_t i = 0; i < n_; ++i) {
          const auto& v = letter(i);
          s[i] = std::find(v.begin(), v.end(), f) != v.end() ? 1 : 0;
        }
        break;
      case op::Not: {
        const bits& a = kid(0);
        for (std::size_t i = 0; i < n_; ++i) s[i] = !a[i];
        break;
      }
      case op::And:
      case op::Or: {
        const bool is_and = f.kind() == op::And;
        std::fill(s.begin(), s.end(), is_and ? 1 : 0);
        for (std::size_t k = 0; k < ch.size(); ++k) {
          const bits& a = kid(k);
          for (std::size_t i = 0; i < n_; ++i) s[i] = is_and ? (s[i] && a[i]) : (s[i] || a[i]);
        }
        break;
      }
      case op::Xor:
      case op::Implies:
      case op::Equiv: {
        const bits& a = kid(0);
        const bits& b = kid(1);
        for (std::size_t i = 0; i < n_; ++i) {
          const bool x = a[i], y = b[i];
          s[i] = f.kind() == op::Xor ? x != y : f.kind() == op::Equiv ? x == y : (!x || y);
        }
        break;
      }
      case op::X: {
        const bits& a = kid(0);
        for (std::size_t i = 0; i < n_; ++i) s[i] = a[succ(i)];
        break;
      }
      case op::F: {
        const bits& a = kid(0);
        s = fixpoint(false, [&](std::size_t i, bool nx) { return a[i] || nx; });
        break;
      }
      case op::G: {
        const bits& a = kid(0);
        s = fixpoint(true, [&](std::size_t i, bool nx) { return a[i] && nx; });
        break;
      }
      case op::U:
      case op::W: {  // g | (f & X(.)): least (U) or greatest (W) fixpoint
        const bits& a = kid(0);
        const bits& b = kid(1);
        s = fixpoint(f.kind() == op::W,
                     [&](std::size_t i, bool nx) { return b[i] || (a[i] && nx); });
        break;
      }
      case op::R:
      case op::M: {  // g & (f | X(.)): greatest (R) or least (M) fixpoint
        const bits& a = kid(0);
        const bits& b = kid(1);
        s = fixpoint(f.kind() == op::R,
                     [&](std::size_t i, bool nx) { return b[i] && (a[i] || nx); });
        break;
      }
    }
    return s;
  }

  std::span<const valuation> prefix_, cycle_;
  std::size_t n_, loop_;
  std::unordered_map<std::uint32_t, bits> memo_;
};

}  // namespace

std::vector<bool> holds_at_positions(formula f, std::span<const valuation> prefix,
                                     std::span<const valuation> cycle) {
  evaluator e(prefix, cycle);
  const bits& s = e.eval(f);
  return std::vector<bool>(s.begin(), s.end());
}

bool holds(formula f, std::span<const valuation> prefix, std::span<const valuation> cycle) {
  evaluator e(prefix, cycle);
  return e.eval(f)[0] != 0;
}

bool holds(formula f, const lasso& word) {
  return holds(f, word.prefix, word.cycle);
}

std::string to_string(const lasso& word) {
  auto letter = [](const valuation& v) {
    std::vector<std::string> names;
    for (const auto& p : v) names.push_back(p.ap_name());
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    std::string out = "{";
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (i > 0)
        out += ',';
      out += names[i];
    }
    return out + "}";
  };
  std::string out;
  for (const auto& v : word.prefix) out += letter(v) + ";";
  out += "cycle{";
  for (std::size_t i = 0; i < word.cycle.size(); ++i) {
    if (i > 0)
      out += ';';
    out += letter(word.cycle[i]);
  }
  return out + "}";
}

}  // namespace lang2ltl::ltl
