// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Helpers of the automata tests: the L2L_TEST_SCALE factor, the 48 Lang2LTL templates with
/// Spot's state counts, lasso conversion, and a reader for the LBTT automata that Debian's
/// `lbt` prints (the second oracle). Test-only code.

#include <unistd.h>

#include <cstdio>
#include <functional>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lang2ltl/automata/tgba.hh"
#include "lang2ltl/ltl/evaluate.hh"
#include "lang2ltl/ltl/formula.hh"
#include "lang2ltl/ltl/parse.hh"

namespace lang2ltl::automata::test {

/// Iteration count scaled by L2L_TEST_SCALE (default 1.0), at least 1.
inline std::size_t scaled(std::size_t n) {
  double scale = 1.0;
  if (const char* s = std::getenv("L2L_TEST_SCALE")) scale = std::atof(s);
  if (!(scale > 0)) scale = 1.0;
  const auto k = static_cast<std::size_t>(static_cast<double>(n) * scale);
  return k == 0 ? 1 : k;
}

struct pattern_template {
  std::string type;
  unsigned n = 0;  // number of proposition slots
  std::string lbt;
  ltl::formula f;
  unsigned spot_states = 0;  // Spot's ltl2tgba default TGBA state count (issue 3)
};

inline unsigned spot_state_count(const std::string& type, unsigned n) {
  if (type == "visit") return 1u << n;
  if (type == "sequenced_visit" || type == "ordered_visit") return n + 1;
  if (type == "strictly_ordered_visit") return 2 * n;
  if (type == "patrolling" || type == "global_avoidance") return 1;
  if (type == "upper_restricted_avoidance" || type == "exact_restricted_avoidance") {
    return 2 * n + 1;
  }
  if (type == "lower_restricted_avoidance") return 2 * n;
  if (type == "bound_delay") return 3;
  if (type == "past_avoidance" || type == "future_avoidance" || type == "delayed_reaction"
      || type == "prompt_reaction" || type == "wait") {
    return 2;
  }
  throw std::runtime_error("unknown pattern type " + type);
}

/// The distinct (pattern, formula) templates of the lifted dataset, in file order.
inline std::vector<pattern_template> load_templates() {
  const std::string path =
      std::string(L2L_SHARED_DIR) + "/data/lang2ltl_lifted/symbolic_batch12_noperm.csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<pattern_template> out;
  std::map<std::string, bool> seen;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::size_t c1 = line.find(',');
    const std::string type = line.substr(0, c1);
    std::size_t p = c1 + 1;
    std::string props;
    if (line[p] == '"') {
      const std::size_t e = line.find('"', p + 1);
      props = line.substr(p + 1, e - p - 1);
    } else {
      props = line.substr(p, line.find(',', p) - p);
    }
    const std::string lbt = line.substr(line.rfind(',') + 1);
    const std::string key = type + "|" + lbt;
    if (seen[key]) continue;
    seen[key] = true;
    pattern_template t;
    t.type = type;
    for (char ch : props) t.n += ch == '\'';
    t.n /= 2;
    t.lbt = lbt;
    auto r = ltl::parse_lbt(lbt);
    if (!r) throw std::runtime_error("cannot parse template " + lbt + ": " + r.message());
    t.f = r.value;
    t.spot_states = spot_state_count(type, t.n);
    out.push_back(std::move(t));
  }
  return out;
}

inline std::vector<letter> to_letters(const tgba& a, const std::vector<ltl::valuation>& vs) {
  std::vector<letter> r;
  for (const auto& v : vs) r.push_back(a.letter_of(v));
  return r;
}

/// Runs a shell command with `input` on stdin and returns its stdout (test-only I/O).
inline std::string run_command(const std::string& cmd, const std::string& input,
                               int* status = nullptr) {
  char tmpl[] = "/tmp/l2l_aut_test_XXXXXX";
  const int fd = mkstemp(tmpl);
  if (fd < 0) throw std::runtime_error("mkstemp failed");
  {
    std::ofstream f(tmpl);
    f << input;
  }
  std::string out;
  FILE* p = popen((cmd + " < " + tmpl).c_str(), "r");
  if (!p) throw std::runtime_error("popen failed");
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int st = pclose(p);
  if (status) *status = st;
  std::remove(tmpl);
  ::close(fd);
  return out;
}

/// Reads the LBTT generalized Büchi automaton printed by `lbt` (state-based acceptance:
/// the marks of a state are put on its outgoing edges). Propositions are p0, p1, ... and
/// become the given formulas (index = number after `p`).
inline tgba read_lbtt(const std::string& text, const std::vector<ltl::formula>& props) {
  std::istringstream in(text);
  unsigned num_states = 0, num_sets = 0;
  if (!(in >> num_states >> num_sets)) throw std::runtime_error("lbtt: bad header");
  std::map<unsigned, unsigned> set_index;
  struct raw_state {
    unsigned id;
    bool initial;
    std::vector<unsigned> sets;
    std::vector<std::pair<unsigned, std::vector<cube>>> trans;
  };
  std::vector<raw_state> states;
  // Gate: prefix formula over p<i>, t, !, &, | -> DNF as cubes.
  auto read_token = [&]() {
    std::string t;
    if (!(in >> t)) throw std::runtime_error("lbtt: truncated");
    return t;
  };
  std::function<std::vector<cube>(bool)> gate = [&](bool neg) -> std::vector<cube> {
    const std::string t = read_token();
    if (t == "t") return neg ? std::vector<cube>{} : std::vector<cube>{cube{}};
    if (t == "f") return neg ? std::vector<cube>{cube{}} : std::vector<cube>{};
    if (t == "!") return gate(!neg);
    if (t == "&" || t == "|") {
      const bool conj = (t == "&") != neg;
      auto a = gate(neg);
      auto b = gate(neg);
      if (!conj) {
        a.insert(a.end(), b.begin(), b.end());
        return a;
      }
      std::vector<cube> r;
      for (const cube& x : a) {
        for (const cube& y : b) {
          cube c{x.pos | y.pos, x.neg | y.neg};
          if (!(c.pos & c.neg)) r.push_back(c);
        }
      }
      return r;
    }
    if (t.size() > 1 && t[0] == 'p') {
      const unsigned i = static_cast<unsigned>(std::stoul(t.substr(1)));
      if (i >= props.size()) throw std::runtime_error("lbtt: unknown proposition " + t);
      cube c;
      (neg ? c.neg : c.pos) = letter{1} << i;
      return {c};
    }
    throw std::runtime_error("lbtt: bad gate token " + t);
  };
  for (unsigned s = 0; s < num_states; ++s) {
    raw_state r;
    int init = 0;
    in >> r.id >> init;
    r.initial = init == 1;
    for (;;) {
      int x;
      in >> x;
      if (x == -1) break;
      r.sets.push_back(static_cast<unsigned>(x));
    }
    for (;;) {
      int d;
      in >> d;
      if (d == -1) break;
      r.trans.emplace_back(static_cast<unsigned>(d), gate(false));
    }
    states.push_back(std::move(r));
  }
  for (const auto& s : states) {
    for (unsigned x : s.sets) set_index.try_emplace(x, static_cast<unsigned>(set_index.size()));
  }
  const unsigned k = num_sets;
  if (set_index.size() > k) throw std::runtime_error("lbtt: undeclared acceptance set");
  tgba a(props, k);
  std::map<unsigned, std::uint32_t> id;
  for (const auto& s : states) id[s.id] = a.add_state();
  for (const auto& s : states) {
    if (s.initial) a.set_initial(id.at(s.id));
    mark_set m = 0;
    for (unsigned x : s.sets) m |= mark_set{1} << set_index.at(x);
    // An LBTT acceptance set that no state belongs to makes the language empty; with k
    // declared sets, absent sets simply never appear on an edge, as required.
    for (const auto& [dst, cubes] : s.trans) {
      for (const cube& c : cubes) a.add_edge(id.at(s.id), id.at(dst), c, m);
    }
  }
  return a;
}

}  // namespace lang2ltl::automata::test
