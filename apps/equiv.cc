// SPDX-License-Identifier: MIT
// `lang2ltl equiv`: semantic equivalence of LTL formulas (one pair, or a batch file).
#include <algorithm>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hh"
#include "lang2ltl/automata/equivalence.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/print.hh"

namespace lang2ltl::apps {

namespace {

struct equiv_args {
  std::vector<std::string> formulas;
  std::string batch;
  bool lbt = false;
  bool infix = false;
};

parsed<ltl::formula> read_formula(const std::string& text, const equiv_args& a) {
  if (a.lbt) return ltl::parse_lbt(text);
  if (a.infix) return ltl::parse_infix(text);
  return ltl::parse_formula(text);
}

ltl::formula read_or_throw(const std::string& text, const equiv_args& a) {
  auto r = read_formula(text, a);
  if (!r) throw usage_error("cannot read formula '" + text + "': " + r.message());
  return r.value;
}

std::vector<ltl::formula> word_props(ltl::formula f, ltl::formula g) {
  std::vector<ltl::formula> v(f.atomic_propositions().begin(), f.atomic_propositions().end());
  for (ltl::formula p : g.atomic_propositions()) {
    if (std::find(v.begin(), v.end(), p) == v.end()) v.push_back(p);
  }
  std::sort(v.begin(), v.end(),
            [](ltl::formula x, ltl::formula y) { return x.ap_name() < y.ap_name(); });
  return v;
}

int run_pair(const equiv_args& a) {
  if (a.formulas.size() != 2) throw usage_error("equiv: give two formulas, or --batch FILE");
  const ltl::formula f = read_or_throw(a.formulas[0], a);
  const ltl::formula g = read_or_throw(a.formulas[1], a);
  // No random-lasso filter: the product's BFS witness is the shortest word to show.
  automata::checker_options o;
  o.random_lassos = 0;
  automata::language_checker lc(o);
  const auto w = lc.difference(f, g);
  if (!w) {
    std::cout << "equivalent\n";
    return exit_ok;
  }
  std::cout << "not equivalent\n"
            << automata::to_string(*w, word_props(f, g)) << "\n"
            << (w->in_first ? "accepted by the first formula only\n"
                            : "accepted by the second formula only\n");
  return exit_negative;
}

int run_batch(const equiv_args& a) {
  if (!a.formulas.empty()) throw usage_error("equiv: --batch takes no formula arguments");
  const std::string text = read_file_or_stdin(a.batch);
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines.push_back(line);
    }
    while (!lines.empty() && lines.back().empty()) lines.pop_back();
  }
  // Read every line first: a malformed line is an error before any verdict is printed.
  std::vector<std::pair<ltl::formula, ltl::formula>> pairs;
  pairs.reserve(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string where = a.batch + ":" + std::to_string(i + 1) + ": ";
    const std::size_t tab = lines[i].find('\t');
    if (tab == std::string::npos || lines[i].find('\t', tab + 1) != std::string::npos) {
      throw usage_error(where + "expected two formulas separated by one tab");
    }
    auto f = read_formula(lines[i].substr(0, tab), a);
    if (!f) throw usage_error(where + "first formula: " + f.message());
    auto g = read_formula(lines[i].substr(tab + 1), a);
    if (!g) throw usage_error(where + "second formula: " + g.message());
    pairs.emplace_back(f.value, g.value);
  }
  automata::language_checker lc;
  std::string out;
  out.reserve(2 * pairs.size());
  for (const auto& [f, g] : pairs) out += lc.are_equivalent(f, g) ? "1\n" : "0\n";
  std::cout << out;
  return exit_ok;
}

}  // namespace

command add_equiv(CLI::App& root) {
  command c;
  auto a = std::make_shared<equiv_args>();
  c.app = root.add_subcommand("equiv", "Semantic equivalence of LTL formulas");
  c.app->description(
      "Decides whether two LTL formulas have the same models (as spot.are_equivalent), by\n"
      "emptiness of the products A(f) x A(!g) and A(g) x A(!f). Formulas are read as Spot\n"
      "infix, or LBT prefix if infix fails (--lbt/--infix force one).\n"
      "  lang2ltl equiv F G      prints 'equivalent' (exit 0) or 'not equivalent', a word in\n"
      "                          exactly one language (Spot's syntax: a&!b;cycle{!a}) and\n"
      "                          which side accepts it (exit 1).\n"
      "  lang2ltl equiv --batch FILE   FILE ('-' = standard input) has lines F<TAB>G; prints\n"
      "                          1 (equivalent) or 0 per line, in order; exit 0. A malformed\n"
      "                          line is an error naming the line (exit 2, nothing printed).");
  c.app->add_option("formulas", a->formulas, "the two formulas F G");
  c.app->add_option("--batch", a->batch, "file of F<TAB>G lines ('-' for standard input)");
  auto* lbt = c.app->add_flag("--lbt", a->lbt, "read formulas in LBT prefix syntax");
  auto* infix = c.app->add_flag("--infix", a->infix, "read formulas in Spot's infix syntax");
  lbt->excludes(infix);
  c.run = [a]() -> int { return a->batch.empty() ? run_pair(*a) : run_batch(*a); };
  return c;
}

}  // namespace lang2ltl::apps
