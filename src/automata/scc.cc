// SPDX-License-Identifier: MIT
#include "lang2ltl/automata/scc.hh"

namespace lang2ltl::automata {

scc_info compute_sccs(const tgba& a) {
  scc_info info;
  const std::uint32_t n = a.num_states();
  info.scc_of.assign(n, scc_info::unreachable);
  if (n == 0) return info;
  constexpr std::uint32_t unvisited = 0;
  std::vector<std::uint32_t> index(n, unvisited), low(n, 0);
  std::vector<bool> on_stack(n, false);
  std::vector<std::uint32_t> stack;
  struct frame {
    std::uint32_t q;
    std::uint32_t next_edge;
  };
  std::vector<frame> dfs;
  std::uint32_t counter = 0;
  auto push = [&](std::uint32_t q) {
    index[q] = low[q] = ++counter;
    stack.push_back(q);
    on_stack[q] = true;
    dfs.push_back({q, 0});
  };
  push(a.initial());
  while (!dfs.empty()) {
    frame& f = dfs.back();
    const auto out = a.out(f.q);
    if (f.next_edge < out.size()) {
      const std::uint32_t s = out[f.next_edge++].dst;
      if (index[s] == unvisited) {
        push(s);
      } else if (on_stack[s] && index[s] < low[f.q]) {
        low[f.q] = index[s];
      }
      continue;
    }
    const std::uint32_t q = f.q;
    dfs.pop_back();
    if (!dfs.empty() && low[q] < low[dfs.back().q]) low[dfs.back().q] = low[q];
    if (low[q] != index[q]) continue;
    const std::uint32_t c = info.num_sccs();
    info.marks.push_back(0);
    info.has_cycle.push_back(false);
    for (;;) {
      const std::uint32_t s = stack.back();
      stack.pop_back();
      on_stack[s] = false;
      info.scc_of[s] = c;
      if (s == q) break;
    }
  }
  const std::uint32_t k = info.num_sccs();
  info.accepting.assign(k, false);
  info.useful.assign(k, false);
  for (std::uint32_t q = 0; q < n; ++q) {
    const std::uint32_t c = info.scc_of[q];
    if (c == scc_info::unreachable) continue;
    for (const edge& e : a.out(q)) {
      if (info.scc_of[e.dst] == c) {
        info.has_cycle[c] = true;
        info.marks[c] |= e.marks;
      }
    }
  }
  const mark_set all = a.all_marks();
  for (std::uint32_t c = 0; c < k; ++c) {
    info.accepting[c] = info.has_cycle[c] && (info.marks[c] & all) == all;
  }
  // Reverse topological numbering: successors of SCC c have smaller numbers.
  std::vector<std::vector<std::uint32_t>> members(k);
  for (std::uint32_t q = 0; q < n; ++q) {
    if (info.scc_of[q] != scc_info::unreachable) members[info.scc_of[q]].push_back(q);
  }
  for (std::uint32_t c = 0; c < k; ++c) {
    bool u = info.accepting[c];
    for (std::uint32_t q : members[c]) {
      if (u) break;
      for (const edge& e : a.out(q)) {
        if (info.useful[info.scc_of[e.dst]]) {
          u = true;
          break;
        }
      }
    }
    info.useful[c] = u;
  }
  return info;
}

}  // namespace lang2ltl::automata
