// SPDX-License-Identifier: MIT
#include "lifted_corpus.hh"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/data/clause_order.hh"
#include "lang2ltl/data/synthetic.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/patterns.hh"
#include "lang2ltl/ltl/recognize.hh"
#include "lang2ltl/ltl/simplify.hh"

namespace lang2ltl::training {

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw error(error::kind::io, "cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool is_slot(const std::string& t) { return t.size() >= 2 && t[0] == '@'; }
bool is_count(const std::string& t) { return t.size() >= 2 && t[0] == '#'; }
int slot_index(const std::string& t) { return std::stoi(t.substr(1)); }

bool is_list_pattern(const std::string& p) {
  return p == "visit" || p == "sequenced_visit" || p == "ordered_visit" ||
         p == "strictly_ordered_visit" || p == "patrolling" || p == "global_avoidance";
}

int num_slots(const std::vector<std::string>& toks) {
  int m = 0;
  for (const auto& t : toks)
    if (is_slot(t)) m = std::max(m, slot_index(t) + 1);
  return m;
}

int num_counts(const std::vector<std::string>& toks) {
  int m = 0;
  for (const auto& t : toks)
    if (is_count(t)) m = std::max(m, std::stoi(t.substr(1)));
  return m;
}

// Renumbers a second part's slots and counts after the first part's `slots` and `counts`;
// with `shared` >= 0 its first slot becomes the first part's slot `shared` instead (the same
// place named again), and the others follow the first part's.
std::vector<std::string> shifted(const std::vector<std::string>& toks, int slots, int counts,
                                 int shared = -1) {
  std::vector<std::string> out;
  for (const auto& t : toks) {
    if (is_slot(t)) {
      const int i = slot_index(t);
      const int to = shared < 0 ? i + slots : i == 0 ? shared : i - 1 + slots;
      out.push_back("@" + std::to_string(to));
    }
    else if (is_count(t)) out.push_back("#" + std::to_string(std::stoi(t.substr(1)) + counts));
    else out.push_back(t);
  }
  return out;
}

std::vector<std::string> words(std::string_view s) {
  std::vector<std::string> out;
  std::istringstream in{std::string(s)};
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// `pattern @0 .. @k-1 ;`
std::vector<std::string> list_program(const std::string& pattern, int k) {
  std::vector<std::string> p{pattern};
  for (int i = 0; i < k; ++i) p.push_back("@" + std::to_string(i));
  p.emplace_back(";");
  return p;
}

// Where a list-pattern example names its places, when it names each once, in its program's
// order (`pattern @0 .. @n-1 ;`), with no count or quantifier over the list; empty otherwise.
std::vector<std::size_t> places_in_order(const pair_example& e) {
  const auto& s = e.source;
  std::vector<std::size_t> pos;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (is_count(s[i])) return {};
    if (s[i] == "both" || s[i] == "all" || s[i] == "each" || s[i] == "either" ||
        s[i] == "neither" || s[i] == "every")
      return {};
    if (is_slot(s[i])) pos.push_back(i);
  }
  const int n = static_cast<int>(pos.size());
  if (n != e.n) return {};
  for (int i = 0; i < n; ++i)
    if (slot_index(s[pos[i]]) != i) return {};
  if (e.program != list_program(e.pattern, n)) return {};
  return pos;
}

}  // namespace

bool list_variant(const pair_example& e, int k, pair_example& out) {
  const auto& s = e.source;
  const auto pos = places_in_order(e);
  const int n = static_cast<int>(pos.size());
  if (n < 1) return false;
  static const std::set<std::string> seps{"and", "or", "then", "also", "finally", "lastly", "nor"};
  std::vector<std::string> last_sep;
  for (int i = 0; i + 1 < n; ++i) {
    std::vector<std::string> sep(s.begin() + static_cast<long>(pos[i]) + 1,
                                 s.begin() + static_cast<long>(pos[i + 1]));
    for (const auto& w : sep)
      if (!seps.count(w)) return false;
    if (i + 2 == n) last_sep = sep;
  }
  if (n == 1) last_sep = {e.pattern == "global_avoidance" ? "or" : "and"};
  out = e;
  out.human = false;
  out.n = k;
  out.source.assign(s.begin(), s.begin() + static_cast<long>(pos.front()));
  for (int i = 0; i < k; ++i) {
    if (i + 1 == k && k > 1) out.source.insert(out.source.end(), last_sep.begin(), last_sep.end());
    out.source.push_back("@" + std::to_string(i));
  }
  out.source.insert(out.source.end(), s.begin() + static_cast<long>(pos.back()) + 1, s.end());
  out.program = list_program(e.pattern, k);
  return true;
}

bool clause_variant(const pair_example& e, int k, pair_example& out) {
  if (k < 2) return false;
  const auto& s = e.source;
  const auto pos = places_in_order(e);
  const int n = static_cast<int>(pos.size());
  if (n < 2) return false;
  // clause i (1..n-1): the words after place i-1 up to and including place i
  auto clause = [&](int i) {
    return std::vector<std::string>(s.begin() + static_cast<long>(pos[i - 1]) + 1,
                                    s.begin() + static_cast<long>(pos[i]) + 1);
  };
  static const std::set<std::string> closing{"finally", "lastly", "last", "eventually", "end"};
  std::vector<std::string> repeat = clause(1);
  if (n == 2)
    for (const auto& w : repeat)
      if (closing.count(w)) return false;  // the only clause closes the list
  if (repeat.size() > 8) return false;
  std::vector<std::vector<std::string>> clauses;  // the clauses of the variant, before the last
  for (int i = 1; i + 1 < n && static_cast<int>(clauses.size()) + 2 < k; ++i) clauses.push_back(clause(i));
  while (static_cast<int>(clauses.size()) + 2 < k) clauses.push_back(repeat);
  clauses.push_back(clause(n - 1));
  out = e;
  out.human = false;
  out.n = k;
  out.source.assign(s.begin(), s.begin() + static_cast<long>(pos.front()) + 1);
  for (std::size_t j = 0; j < clauses.size(); ++j) {
    out.source.insert(out.source.end(), clauses[j].begin(), clauses[j].end() - 1);
    out.source.push_back("@" + std::to_string(j + 1));
  }
  out.source.insert(out.source.end(), s.begin() + static_cast<long>(pos.back()) + 1, s.end());
  out.program = list_program(e.pattern, k);
  return true;
}

namespace {

// A sentence as slot values (-1: a word) beside its words.
struct sentence {
  std::vector<std::string> words;  // "@" for a slot
  std::vector<int> slots;
};

sentence as_sentence(const std::vector<std::string>& toks) {
  sentence s;
  for (const auto& t : toks) {
    s.words.push_back(is_slot(t) ? "@" : t);
    s.slots.push_back(is_slot(t) ? slot_index(t) : -1);
  }
  return s;
}

// The longest run of clauses that each link two consecutive places of a chain, the next clause
// the same words with both places one further ("do not go to @0 until @1 is visited and | do
// not go to @1 until @2 is visited and | ..."): period p covers tokens [start + p * length, ...)
// and names places first + p and first + p + 1 (in either order).
struct chain_periods {
  std::size_t start = 0, length = 0;
  int count = 0;     // periods that name both their places
  int first = 0;     // the chain's first place
};

std::optional<chain_periods> find_chain(const sentence& s) {
  const std::size_t size = s.words.size();
  std::optional<chain_periods> best;
  std::size_t best_cover = 0;
  for (std::size_t len = 3; 2 * len <= size + 1; ++len) {
    for (std::size_t st = 0; st + len < size; ++st) {
      std::vector<std::size_t> offs;  // the period's slot offsets
      for (std::size_t i = st; i < st + len; ++i)
        if (s.slots[i] >= 0) offs.push_back(i - st);
      if (offs.size() != 2) continue;
      const int v1 = s.slots[st + offs[0]], v2 = s.slots[st + offs[1]];
      if (std::abs(v1 - v2) != 1) continue;
      std::size_t r = 0;  // tokens beyond the first period that repeat the one before
      while (st + len + r < size) {
        const std::size_t i = st + r, j = i + len;
        const bool same = s.slots[i] < 0 ? s.slots[j] < 0 && s.words[i] == s.words[j]
                                         : s.slots[j] == s.slots[i] + 1;
        if (!same) break;
        ++r;
      }
      // periods with all their tokens, and a last one without its separator that still names
      // both places
      const int count = static_cast<int>(r / len) + 1 + (r % len > offs[1] ? 1 : 0);
      if (count < 2 || len + r <= best_cover) continue;
      best_cover = len + r;
      best = chain_periods{st, len, count, std::min(v1, v2)};
    }
  }
  return best;
}

// The list program's places in order, when it is `pattern` + each place once + `;`.
std::optional<std::vector<int>> list_places(const pair_example& e) {
  const auto& p = e.program;
  if (p.size() < 3 || p.back() != ";") return std::nullopt;
  std::vector<int> out;
  std::set<int> seen;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    if (!is_slot(p[i]) || !seen.insert(slot_index(p[i])).second) return std::nullopt;
    out.push_back(slot_index(p[i]));
  }
  return out;
}

// One place fewer (`grow` false: the chain's second place, its two clauses merged into one) or
// more (a new place after the chain's first, its clause written twice) in a chain sentence,
// and the same change to the program's list; false when the example is no such sentence.
bool change_chain(sentence& s, std::vector<int>& list, bool grow) {
  const auto c = find_chain(s);
  if (!c) return false;
  const int w0 = c->first, w1 = c->first + 1;
  // the chain must run through the list in order or against it
  auto at = [&](int place) {
    return static_cast<int>(std::find(list.begin(), list.end(), place) - list.begin());
  };
  const int n = static_cast<int>(list.size());
  const int step = at(w1) - at(w0);
  if (std::abs(step) != 1) return false;
  for (int q = 0; q <= c->count; ++q)
    if (at(w0 + q) >= n || at(w0 + q) - at(w0) != q * step) return false;
  const auto first = s.words.begin() + static_cast<long>(c->start);
  const auto first_slots = s.slots.begin() + static_cast<long>(c->start);
  const auto len = static_cast<long>(c->length);
  if (!grow) {
    // the second place may be named in periods 0 and 1 only
    if (std::count(s.slots.begin(), s.slots.end(), w1) != 2) return false;
    for (long i = len; i < 2 * len && c->start + static_cast<std::size_t>(i) < s.slots.size(); ++i)
      if (first_slots[i] == w1) first_slots[i] = w0;
    s.words.erase(first, first + len);
    s.slots.erase(first_slots, first_slots + len);
    list.erase(list.begin() + at(w1));
    return true;
  }
  const int fresh = 1 << 20;  // renumbered by the caller
  std::vector<std::string> words(first, first + len);
  std::vector<int> a(first_slots, first_slots + len), b = a;
  std::replace(a.begin(), a.end(), w1, fresh);  // w0 .. new
  std::replace(b.begin(), b.end(), w0, fresh);  // new .. w1
  s.words.insert(first, words.begin(), words.end());
  s.slots.erase(first_slots, first_slots + len);
  a.insert(a.end(), b.begin(), b.end());
  s.slots.insert(s.slots.begin() + static_cast<long>(c->start), a.begin(), a.end());
  list.insert(list.begin() + std::max(at(w0), at(w1)), fresh);
  return true;
}

}  // namespace

bool period_variant(const pair_example& e, int k, pair_example& out) {
  const auto places = list_places(e);
  if (!places || k < 2 || k == e.n || static_cast<int>(places->size()) != e.n) return false;
  for (const auto& t : e.source)
    if (is_count(t)) return false;
  sentence s = as_sentence(e.source);
  std::vector<int> list = *places;
  while (static_cast<int>(list.size()) != k) {
    if (!change_chain(s, list, static_cast<int>(list.size()) < k)) return false;
    // slots renumbered by first mention, as the tokenizer numbers them
    std::map<int, int> renumber;
    for (int v : s.slots)
      if (v >= 0 && !renumber.count(v)) renumber.emplace(v, static_cast<int>(renumber.size()));
    if (renumber.size() != list.size()) return false;
    for (int& v : s.slots)
      if (v >= 0) v = renumber.at(v);
    for (int& v : list) v = renumber.at(v);
  }
  out = e;
  out.human = false;
  out.n = k;
  out.source.clear();
  for (std::size_t i = 0; i < s.words.size(); ++i)
    out.source.push_back(s.slots[i] < 0 ? s.words[i] : "@" + std::to_string(s.slots[i]));
  out.program = {e.pattern};
  for (int v : list) out.program.push_back("@" + std::to_string(v));
  out.program.emplace_back(";");
  return true;
}

leak_guard::leak_guard(data::held_out held) : held_(std::move(held)) {
  for (const auto& [name, n] : held_.pattern_n)
    if (auto p = ltl::pattern_from_name(name)) held_pairs_.emplace_back(*p, n);
  for (const auto& name : held_.pattern_types) {
    const auto p = ltl::pattern_from_name(name);
    if (!p) continue;
    if (ltl::arity(*p).kind == ltl::arity_kind::counted) {
      for (int n = 1; n <= nlp::max_counts; ++n) held_pairs_.emplace_back(*p, n);
    } else {
      held_pairs_.emplace_back(*p, 0);
    }
  }
}

bool leak_guard::leaks(const pair_example& e) {
  if (held_pairs_.empty()) return false;
  if (auto it = seen_.find(e.program); it != seen_.end() && e.counts.empty()) return it->second;
  nlp::tokenized_command cmd;
  cmd.tokens = e.source;
  for (int i = 0; i < num_slots(e.program); ++i) cmd.letters.push_back(ltl::placeholder(static_cast<std::size_t>(i)));
  cmd.counts = e.counts;
  while (static_cast<int>(cmd.counts.size()) < num_counts(e.program)) cmd.counts.push_back(1);
  const auto lbt = nlp::expand_program(e.program, cmd);
  if (!lbt.ok()) throw error(error::kind::internal, "training program does not expand: " + lbt.message());
  const auto parsed = ltl::parse_lbt(lbt.value);
  if (!parsed.ok()) throw error(error::kind::internal, "training formula does not parse: " + lbt.value);
  const ltl::formula f = parsed.value;
  auto verdict = [&]() {
    for (const auto& g : {f, ltl::simplify(f)})
      for (const auto& instance : ltl::recognize_single(g))
        if (held_.excludes(ltl::pattern_name(instance.p), instance.n)) return true;
    const auto atoms = f.atomic_propositions();
    std::vector<ltl::formula> props(atoms.begin(), atoms.end());
    const std::size_t m = props.size();
    for (const auto& [p, n] : held_pairs_) {
      const auto a = ltl::arity(p);
      const bool counted = a.kind == ltl::arity_kind::counted;
      if (counted ? m != 1 : (m < a.min_props || (a.max_props && m > a.max_props) || (n && n != static_cast<int>(m))))
        continue;
      const bool symmetric = p == ltl::pattern::visit || p == ltl::pattern::patrolling ||
                             p == ltl::pattern::global_avoidance;
      if (!symmetric && m > 5) continue;
      std::vector<ltl::formula> order = props;
      std::sort(order.begin(), order.end());
      do {
        try {
          if (checker_.are_equivalent(f, ltl::instantiate_formula(p, order, counted ? n : 0))) return true;
        } catch (const error&) {
          return true;  // too large to decide: kept out
        }
      } while (!symmetric && std::next_permutation(order.begin(), order.end()));
    }
    return false;
  };
  const bool v = verdict();
  if (e.counts.empty()) seen_[e.program] = v;
  return v;
}

corpus build_corpus(const std::string& data_dir, const corpus_options& o) {
  auto csv = data::parse_lifted_csv(read_file(data_dir + "/lang2ltl_lifted/symbolic_batch12_noperm.csv"));
  if (!csv.ok()) throw error(error::kind::input, "lifted CSV: " + csv.message());
  std::vector<data::lifted_example> rows = csv.value;
  corpus c;
  if (!o.split.empty()) {
    auto tsv = data::parse_split_tsv(data::gunzip(
        read_file(data_dir + "/lang2ltl_lifted/splits/" + o.split + ".test.tsv.gz")));
    if (!tsv.ok()) throw error(error::kind::input, "split " + o.split + ": " + tsv.message());
    c.held = data::held_out_by(rows, tsv.value);
    rows = data::training_rows(rows, tsv.value);
  }
  for (const auto& path : o.extra_csv) {
    auto more = data::parse_lifted_csv(read_file(path));
    if (!more.ok()) throw error(error::kind::input, path + ": " + more.message());
    for (auto& r : more.value) r.csv_row = -1;  // not a row of the dataset's CSV
    c.extra_rows += static_cast<int>(more.value.size());
    rows.insert(rows.end(), std::make_move_iterator(more.value.begin()),
                std::make_move_iterator(more.value.end()));
  }
  if (!o.validation_types.empty()) {
    for (const auto& t : o.validation_types)
      if (!ltl::pattern_from_name(t) || !ltl::in_paper_dataset(*ltl::pattern_from_name(t)))
        throw error(error::kind::input, "validation type '" + t + "' is none of the dataset's 15 patterns");
    std::vector<data::lifted_example> kept;
    for (auto& r : rows) {
      if (std::find(o.validation_types.begin(), o.validation_types.end(), r.pattern_type) !=
          o.validation_types.end())
        c.validation.push_back(std::move(r));
      else
        kept.push_back(std::move(r));
    }
    rows = std::move(kept);
    for (const auto& t : o.validation_types) c.held.pattern_types.insert(t);
  }
  // The permutation expansion of the paper is a no-op here: slots are numbered by first
  // mention, so every permutation of a row gives the same (source, program) pair.
  std::vector<pair_example> human;
  std::vector<std::size_t> human_row;  // index into rows
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    auto cmd = nlp::tokenize_lifted(r.utterance);
    auto prog = nlp::program_for_formula(r.ltl, cmd, o.style, r.pattern_type);
    if (!prog) {
      ++c.skipped_rows;
      continue;
    }
    human.push_back({cmd.tokens, *prog, r.pattern_type, data::num_props(r), cmd.counts, true});
    human_row.push_back(i);
  }
  // validation: a seeded choice of distinct sentences (all rows with that source), kept out of
  // everything below
  if (o.validation > 0) {
    std::map<std::vector<std::string>, std::vector<std::size_t>> by_source;
    for (std::size_t i = 0; i < human.size(); ++i) by_source[human[i].source].push_back(i);
    std::vector<const std::vector<std::size_t>*> groups;
    for (const auto& [src, idx] : by_source) groups.push_back(&idx);
    std::mt19937_64 vrng(0x9e3779b97f4a7c15ull + static_cast<std::uint64_t>(o.validation));  // same set for every seed
    std::shuffle(groups.begin(), groups.end(), vrng);
    std::vector<bool> drop(human.size(), false);
    for (std::size_t g = 0; g < groups.size() && g < static_cast<std::size_t>(o.validation); ++g) {
      for (auto i : *groups[g]) drop[i] = true;
      c.validation.push_back(rows[human_row[(*groups[g]).front()]]);
    }
    std::vector<pair_example> kept;
    std::vector<std::size_t> kept_row;
    for (std::size_t i = 0; i < human.size(); ++i) {
      if (drop[i]) continue;
      kept.push_back(std::move(human[i]));
      kept_row.push_back(human_row[i]);
    }
    human = std::move(kept);
    human_row = std::move(kept_row);
  }
  c.human_rows = human.size();
  // the training rows again with their opening clauses put last; they count as human rows
  // below (repeated, varied and composed alike)
  if (o.postposed_clauses) {
    auto pun = data::parse_lifted_csv(
        read_file(data_dir + "/lang2ltl_lifted/symbolic_batch12_noperm_pun.csv"));
    if (!pun.ok()) throw error(error::kind::input, "punctuated lifted CSV: " + pun.message());
    const std::size_t rows_before = human.size();
    for (std::size_t i = 0; i < rows_before; ++i) {
      const auto& r = rows[human_row[i]];
      if (r.csv_row < 0) continue;  // an extra_csv row: no punctuated version
      const auto at = static_cast<std::size_t>(r.csv_row);
      if (at >= pun.value.size() || pun.value[at].ltl != r.ltl ||
          pun.value[at].pattern_type != r.pattern_type)
        throw error(error::kind::input, "punctuated lifted CSV: row " + std::to_string(r.csv_row) +
                                            " is not the plain CSV's row");
      const auto text = data::postposed_clauses(pun.value[at].utterance);
      if (text.empty()) continue;
      auto cmd = nlp::tokenize_lifted(text);
      auto prog = nlp::program_for_formula(r.ltl, cmd, o.style, r.pattern_type);
      if (!prog || cmd.tokens == human[i].source) continue;
      human.push_back({cmd.tokens, *prog, r.pattern_type, human[i].n, cmd.counts, false});
      ++c.postposed;
    }
  }
  // each row human_repeat times; rows of rare pattern types more often (min_type_examples)
  std::map<std::string, int> per_type;
  for (const auto& e : human) ++per_type[e.pattern];
  for (const auto& e : human) {
    int rep = o.human_repeat;
    if (o.min_type_examples > 0) {
      const int need = (o.min_type_examples + per_type[e.pattern] - 1) / per_type[e.pattern];
      rep = std::max(rep, std::min(need, 4 * std::max(1, o.human_repeat)));
    }
    for (int k = 0; k < rep; ++k) c.examples.push_back(e);
  }

  std::mt19937_64 rng(o.seed);
  leak_guard guard(c.held);
  // a synthetic example is kept only if it is no held-out formula
  auto admitted = [&](const pair_example& e) {
    if (!guard.leaks(e)) return true;
    ++c.dropped_leaks;
    return false;
  };
  // list-length variants, never of a held-out (pattern, n) nor a held-out type
  if (o.style == nlp::target_style::macro) {
    for (const auto& e : human) {
      if (!is_list_pattern(e.pattern)) continue;
      for (int k = 1; k <= o.max_list; ++k) {
        if (k == e.n || c.held.excludes(e.pattern, k)) continue;
        // visit of one place is F a, as lower_restricted_avoidance with count 1
        if (k == 1 && e.pattern == "visit" && c.held.excludes("lower_restricted_avoidance", 1)) continue;
        if (k == 1 && (e.pattern == "sequenced_visit" || e.pattern == "ordered_visit" ||
                       e.pattern == "strictly_ordered_visit"))
          continue;
        pair_example v;
        if (list_variant(e, k, v) || (o.clause_lists && clause_variant(e, k, v)) ||
            (o.period_lists && period_variant(e, k, v))) {
          if (!admitted(v)) continue;
          c.examples.push_back(std::move(v));
          ++c.synthetic;
        }
      }
    }
  }
  // and / or compositions of two training rows
  static const std::vector<std::string> and_words{"and", "and also", "in addition", "but",
                                                  "also", "and then also", "additionally"};
  static const std::vector<std::string> or_words{"or", "or alternatively", "alternatively",
                                                 "or else", "otherwise"};
  if (!human.empty()) {
    std::uniform_int_distribution<std::size_t> pick(0, human.size() - 1);
    std::bernoulli_distribution use_or(0.35);
    std::vector<std::size_t> one_place;  // rows naming one place and no count
    for (std::size_t i = 0; i < human.size(); ++i) {
      if (num_slots(human[i].source) == 1 && num_counts(human[i].source) == 0)
        one_place.push_back(i);
    }
    // Each option draws from the generator only when it is on, so recipes without it keep
    // their corpus.
    auto chance = [&](double p) { return p > 0 && std::bernoulli_distribution(p)(rng); };
    auto part = [&]() -> const pair_example& {
      if (!one_place.empty() && chance(o.short_parts))
        return human[one_place[rng() % one_place.size()]];
      return human[pick(rng)];
    };
    for (int i = 0; i < o.compositions; ++i) {
      const auto& a = part();
      const auto& b = part();
      int sa = num_slots(a.source), ca = num_counts(a.source);
      if (sa + num_slots(b.source) > nlp::max_slots || ca + num_counts(b.source) > nlp::max_counts)
        continue;
      bool is_or = use_or(rng);
      const auto& conj = is_or ? or_words : and_words;
      const int shared = sa > 0 && chance(o.shared_places) ? static_cast<int>(rng() % sa) : -1;
      pair_example e;
      if (is_or && chance(o.either)) e.source.push_back("either");
      e.source.insert(e.source.end(), a.source.begin(), a.source.end());
      auto w = words(conj[rng() % conj.size()]);
      e.source.insert(e.source.end(), w.begin(), w.end());
      auto bs = shifted(b.source, sa, ca, shared);
      e.source.insert(e.source.end(), bs.begin(), bs.end());
      e.program = {is_or ? "|" : "&"};
      e.program.insert(e.program.end(), a.program.begin(), a.program.end());
      auto bp = shifted(b.program, sa, ca, shared);
      e.program.insert(e.program.end(), bp.begin(), bp.end());
      e.pattern = a.pattern + (is_or ? "|" : "&") + b.pattern;
      e.counts = a.counts;
      e.counts.insert(e.counts.end(), b.counts.begin(), b.counts.end());
      if (!admitted(e)) continue;
      c.examples.push_back(std::move(e));
      ++c.synthetic;
    }
  }
  // commands from the project's grammar, never of a held-out (pattern, n) nor type
  if (o.synthetic > 0) {
    data::synth_options so;
    so.composition_rate = o.synthetic_composition_rate;
    so.reused_places = o.synthetic_reused_places;
    so.choice_parts = o.synthetic_choice_parts;
    so.counted_steps = o.synthetic_counted_steps;
    so.stays = o.synthetic_stays;
    so.revisits = o.synthetic_revisits;
    so.afterthoughts = o.synthetic_afterthoughts;
    if (o.postposed_clauses) so.postposed_clauses = 0.5;
    data::exclude_held_out(so, c.held);
    data::synthesizer gen(so);
    for (auto& r : gen.generate(static_cast<std::size_t>(o.synthetic), o.seed * 7919 + 3)) {
      // belt and braces: the generator's exclusions must have held
      if (r.pattern_type.find('+') == std::string::npos) {
        if (c.held.excludes(r.pattern_type, data::num_props(r)))
          throw error(error::kind::internal, "synthetic example of held-out " + r.pattern_type);
      } else {
        std::istringstream parts(r.pattern_type);
        for (std::string p; std::getline(parts, p, '+');)
          if (c.held.pattern_types.count(p))
            throw error(error::kind::internal, "synthetic composition with held-out " + p);
      }
      auto cmd = nlp::tokenize_lifted(r.utterance);
      if (cmd.tokens.empty() || cmd.tokens.size() > 80) continue;
      auto prog = nlp::program_for_formula(r.ltl, cmd, o.style, r.pattern_type);
      if (!prog || prog->size() > 80) continue;
      pair_example e{cmd.tokens, *prog, r.pattern_type, data::num_props(r), cmd.counts};
      if (!admitted(e)) continue;
      c.examples.push_back(std::move(e));
      ++c.synthetic;
      ++c.grammar_synthetic;
    }
  }
  return c;
}

nlp::vocabulary build_vocabulary(const corpus& c) {
  nlp::vocabulary v;
  for (int i = 0; i < nlp::max_slots; ++i) v.add("@" + std::to_string(i));
  for (int i = 1; i <= nlp::max_counts; ++i) v.add("#" + std::to_string(i));
  std::set<std::string> ws;
  for (const auto& e : c.examples)
    for (const auto& t : e.source) ws.insert(t);
  for (const auto& w : ws) v.add(w);
  return v;
}

}  // namespace lang2ltl::training
