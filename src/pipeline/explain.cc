// SPDX-License-Identifier: MIT
// The read-back: pattern instances get one template clause each (pattern_clause); everything
// else is rendered operator by operator (the renderer), with "both/either" and brackets where
// English nesting would be ambiguous. Rules and examples: docs/explanations.md.
#include "lang2ltl/pipeline/explain.hh"

#include <algorithm>
#include <cctype>
#include <string_view>
#include <vector>

namespace lang2ltl::pipeline {

using ltl::formula;
using ltl::op;
using ltl::pattern;

namespace {

constexpr std::string_view count_words[] = {
    "",           "once",         "twice",       "three times", "four times",
    "five times", "six times",    "seven times", "eight times", "nine times",
    "ten times",  "eleven times", "twelve times"};

std::string number_word(int n) {
  constexpr std::string_view words[] = {"zero",  "one",   "two",  "three", "four",   "five",  "six",
                                        "seven", "eight", "nine", "ten",   "eleven", "twelve"};
  if (n >= 0 && n <= 12)
    return std::string(words[n]);
  return std::to_string(n);
}

bool has_upper(std::string_view s) {
  for (unsigned char c : s) {
    if (std::isupper(c))
      return true;
  }
  return false;
}

bool starts_with_article(std::string_view s) {
  for (std::string_view a : {"the ", "a ", "an ", "The ", "A ", "An "}) {
    if (s.substr(0, a.size()) == a)
      return true;
  }
  return false;
}

// "A", "A and B", "A, B and C" (or with "or").
std::string join_list(const std::vector<std::string>& xs, std::string_view last) {
  std::string out;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (i > 0)
      out += (i + 1 == xs.size()) ? std::string(" ") + std::string(last) + " " : ", ";
    out += xs[i];
  }
  return out;
}

bool is_literal(formula f) {
  return f.is_ap() || f.is_constant() || (f.is(op::Not) && f[0].is_ap());
}

// A clause needs brackets when it is an operand of a binary connective and has inner structure
// a reader could attach to the wrong operator.
bool needs_brackets(std::string_view text) {
  for (std::string_view w : {",", " and ", " or ", " until ", "if ", " when ", ";"}) {
    if (text.find(w) != std::string_view::npos)
      return true;
  }
  return false;
}

std::string bracket(std::string text) {
  return needs_brackets(text) ? "(" + text + ")" : text;
}

class renderer {
 public:
  explicit renderer(const explain_options& o) : o_(o) {}

  /// A sequence of places that comes back to one of them, F (a & F (b & F a)): "visit A, then
  /// B, then A again" (the pattern recognizer reads sequences of distinct places only). Empty
  /// for any other formula.
  std::string returning_sequence(formula f) const {
    std::vector<formula> steps;
    for (formula g = f; g.is(op::F);) {
      if (g[0].is_ap()) {
        steps.push_back(g[0]);
        break;
      }
      if (!g[0].is(op::And) || g[0].children().size() != 2 || !g[0][0].is_ap() ||
          !g[0][1].is(op::F))
        return {};
      steps.push_back(g[0][0]);
      g = g[0][1];
    }
    std::string out;
    bool repeats = false;
    for (auto step = steps.begin(); step != steps.end(); ++step) {
      const bool again = std::find(steps.begin(), step, *step) != step;
      repeats = repeats || again;
      out += (step == steps.begin() ? "visit " : ", then ") + name(*step) + (again ? " again" : "");
    }
    return repeats ? out : std::string();
  }

  std::string name(formula p) const {
    std::string n;
    if (o_.name_of)
      n = o_.name_of(p);
    if (n.empty()) {
      n = p.ap_name();
      for (char& c : n) {
        if (c == '_')
          c = ' ';
      }
    }
    if (n.empty())
      n = "?";
    if (o_.articles && n.size() > 1 && !has_upper(n) && !starts_with_article(n))
      n = "the " + n;
    return n;
  }

  std::vector<std::string> names(const std::vector<formula>& ps) const {
    std::vector<std::string> out;
    for (formula p : ps) out.push_back(name(p));
    return out;
  }

  // ---- state conditions (Boolean formulas): "at A", "not at A", "both at A and at B" -------

  std::string state(formula f) const {
    switch (f.kind()) {
      case op::tt:
        return "anywhere";
      case op::ff:
        return "nowhere";
      case op::ap:
        return "at " + name(f);
      case op::Not:
        if (f[0].is_ap())
          return "not at " + name(f[0]);
        return "not " + state_operand(f[0]);
      case op::And:
      case op::Or: {
        std::vector<std::string> xs;
        for (formula g : f.children()) xs.push_back(state_operand(g));
        const bool conj = f.is(op::And);
        if (xs.size() == 2)
          return (conj ? "both " : "either ") + xs[0] + (conj ? " and " : " or ") + xs[1];
        return (conj ? "all of " : "at least one of ") + join_list(xs, conj ? "and" : "or");
      }
      case op::Implies:
        return "if " + state_operand(f[0]) + " then " + state_operand(f[1]);
      case op::Equiv:
        return state_operand(f[0]) + " exactly when " + state_operand(f[1]);
      case op::Xor:
        return "either " + state_operand(f[0]) + " or " + state_operand(f[1]) + " but not both";
      default:
        return "(" + clause(f) + ")";  // not Boolean: should not happen
    }
  }

  std::string state_operand(formula f) const {
    return is_literal(f) ? state(f) : "(" + state(f) + ")";
  }

  // ---- clauses: imperative phrases that hold from the current step on -----------------------

  // "you are at A" / "(eventually be at A) holds": a condition or an event.
  std::string cond(formula f) const {
    if (f.is_boolean())
      return "you are " + state(f);
    return "(" + clause(f) + ") holds";
  }

  // What must hold at every step of a stretch: "stay at A", "stay away from A".
  std::string hold(formula f) const {
    if (f.is(op::Not) && f[0].is_ap())
      return "stay away from " + name(f[0]);
    if (f.is_boolean())
      return "stay " + state(f);
    return "at every step, (" + clause(f) + "),";
  }

  std::string clause(formula f) const {
    if (f.is_boolean()) {
      if (f.is_tt())
        return "do anything";
      if (f.is_ff())
        return "do the impossible";
      if (f.is(op::Not) && f[0].is_ap())
        return "do not be at " + name(f[0]);
      return "be " + state(f);
    }
    switch (f.kind()) {
      case op::Not:
        if (f[0].is(op::F) && f[0][0].is_boolean())
          return "never be " + state(f[0][0]);
        return "do not do this: (" + clause(f[0]) + ")";
      case op::X: {
        int k = 0;
        formula g = f;
        for (; g.is(op::X); g = g[0]) ++k;
        const std::string when = k == 1 ? "at the next step" : number_word(k) + " steps later";
        return when + (g.is_boolean() ? " " : ", ") + clause(g);
      }
      case op::F:
        if (f[0].is_boolean())
          return "eventually " + clause(f[0]);
        if (f[0].is(op::G) && f[0][0].is_ap())
          return "go to " + name(f[0][0]) + " and stay there";
        if (const std::string back = returning_sequence(f); !back.empty())
          return back;
        // a step of a sequence followed by a pattern that is not a plain visit: "eventually be
        // at A, and after that visit B exactly twice" (F (a & L2(b)) counts from where a holds)
        if (f[0].is(op::And) && f[0].children().size() == 2 && f[0][0].is_boolean() &&
            !(f[0][1].is(op::F) && f[0][1][0].is_boolean())) {
          const ltl::recognition rec = ltl::recognize(f[0][1], o_.recognize);
          if (rec.shape == ltl::recognition::shape_kind::single && rec.parts.size() == 1)
            return "eventually " + clause(f[0][0]) + ", and after that " +
                   pattern_clause(rec.parts[0]);
        }
        // a step of a sequence: F (b & F g), b a state ("be at A or at B, then ...")
        if (f[0].is(op::And) && f[0].children().size() == 2 && f[0][0].is_boolean() &&
            f[0][1].is(op::F))
          return "eventually " + clause(f[0][0]) + ", and after that " + clause(f[0][1]);
        return (f[0].is(op::G) ? "from some point on, " : "at some point, ") + clause(f[0]);
      case op::G:
        if (f[0].is(op::Not) && f[0][0].is_ap())
          return "never be at " + name(f[0][0]);
        if (f[0].is_boolean())
          return "always be " + state(f[0]);
        return "at every step, " + clause(f[0]);
      case op::U:
        return hold(f[0]) + " until " + cond(f[1]) + ", which must eventually happen";
      case op::W:
        return hold(f[0]) + " until " + cond(f[1]) + ", or forever if that never happens";
      case op::M:
        return hold(f[1]) + " up to and including the moment " + cond(f[0])
               + ", which must eventually happen";
      case op::R:
        return hold(f[1]) + " up to and including the moment " + cond(f[0])
               + ", or forever if that never happens";
      case op::And:
      case op::Or: {
        std::vector<std::string> xs;
        for (formula g : f.children()) xs.push_back(bracket(clause(g)));
        const bool conj = f.is(op::And);
        if (xs.size() == 2)
          return (conj ? "both " : "either ") + xs[0] + (conj ? " and " : " or ") + xs[1];
        return (conj ? "all of " : "at least one of ") + join_list(xs, conj ? "and" : "or");
      }
      case op::Implies:
        return "if " + cond(f[0]) + ", then " + bracket(clause(f[1]));
      case op::Equiv:
        return "make sure that " + cond(f[0]) + " exactly when " + cond(f[1]);
      case op::Xor:
        return "make sure that either " + cond(f[0]) + " or " + cond(f[1]) + ", but not both";
      default:
        return "be " + state(f);
    }
  }

  // The whole formula, compositionally.
  std::string top(formula f) const {
    if (f.is_tt())
      return "no constraint: any walk will do";
    if (f.is_ff())
      return "nothing: no walk can satisfy this";
    if (f.is_boolean()) {
      if (f.is(op::Not) && f[0].is_ap())
        return "do not start at " + name(f[0]);
      return "start " + state(f);
    }
    if (f.is(op::And)) {
      std::vector<std::string> xs;
      for (formula g : f.children()) xs.push_back(bracket(top_operand(g)));
      return join_clauses(xs, ", and ");
    }
    return clause(f);
  }

  std::string top_operand(formula f) const {
    if (f.is_boolean())
      return f.is(op::Not) && f[0].is_ap() ? "do not start at " + name(f[0]) : "start " + state(f);
    return clause(f);
  }

  static std::string join_clauses(const std::vector<std::string>& xs, std::string_view sep) {
    std::string out;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      if (i > 0)
        out += sep;
      out += xs[i];
    }
    return out;
  }

  // ---- pattern clauses ------------------------------------------------------------------------

  // "(A before B, B before C)"
  std::string before_chain(const std::vector<std::string>& ns) const {
    std::vector<std::string> xs;
    for (std::size_t i = 0; i + 1 < ns.size(); ++i) xs.push_back(ns[i] + " before " + ns[i + 1]);
    std::string out;
    for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + xs[i];
    return "(" + out + ")";
  }

  // "in the cycle A, B, C, A": the cycle of the fairness constraints.
  std::string cycle(const std::vector<std::string>& ns) const {
    std::string out = "in the cycle ";
    for (const auto& n : ns) out += n + ", ";
    return out + ns[0];
  }

  /// An upper bound on the visits of a place that must also be visited: "visit A at least
  /// once, but at most twice" (the words the default model reads back to the same formula).
  std::string bounded_visit(const ltl::pattern_instance& bound) const {
    const std::string place = names(bound.props)[0];
    if (bound.n == 1) return "visit " + place + " exactly once";
    return "visit " + place + " at least once, but at most " + count_phrase(bound.n);
  }

  std::string pattern_clause(const ltl::pattern_instance& in) const {
    const std::vector<std::string> ns = names(in.props);
    const std::string all = join_list(ns, "and");
    const std::string a = ns.empty() ? "?" : ns[0];
    const std::string b = ns.size() > 1 ? ns[1] : "?";
    const int n = in.n;
    switch (in.p) {
      case pattern::visit:
        return ns.size() == 1 ? "visit " + a : "visit " + all + " in any order";
      case pattern::sequenced_visit: {
        std::string out = "visit " + ns[0];
        for (std::size_t i = 1; i < ns.size(); ++i) out += ", then " + ns[i];
        return out;
      }
      case pattern::ordered_visit: {
        // what sets it apart from the sequenced visit: no place before the one it follows
        std::vector<std::string> xs;
        for (std::size_t i = 1; i < ns.size(); ++i) xs.push_back(ns[i] + " before " + ns[i - 1]);
        return "visit " + all + " in this order, never visiting " + join_list(xs, "or");
      }
      case pattern::strictly_ordered_visit: {
        std::vector<std::string> once(ns.begin(), ns.end() - 1);
        return "visit " + all + " in this order " + before_chain(ns) + ", visiting "
               + join_list(once, "and") + (once.size() > 1 ? " only once each" : " only once")
               + " before moving on to the next";
      }
      case pattern::patrolling:
        return "visit " + all + " infinitely often";
      case pattern::past_avoidance:
        return "avoid " + a + " until you reach " + b;
      case pattern::future_avoidance:
        return "once you have visited " + a + ", never go to " + b + " after that";
      case pattern::global_avoidance:
        return "never go to " + join_list(ns, "or");
      case pattern::upper_restricted_avoidance:
        return "visit " + a + " at most " + count_phrase(n);
      case pattern::lower_restricted_avoidance:
        return "visit " + a + " at least " + count_phrase(n);
      case pattern::exact_restricted_avoidance:
        return "visit " + a + " exactly " + count_phrase(n);
      case pattern::delayed_reaction:
        return "whenever you visit " + a + ", visit " + b + " afterwards";
      case pattern::prompt_reaction:
        return "whenever you visit " + a + ", go to " + b + " right after";
      case pattern::bound_delay:
        return "go to " + b + " right after each visit to " + a + ", and only right after " + a;
      case pattern::wait:
        return "stay at " + a + " until you reach " + b;
      case pattern::fair_visit:
        return "visit " + all + ", and after each visit to one of them do not return to it "
               + "before visiting the next one " + cycle(ns);
      case pattern::sequenced_patrolling: {
        std::string out = "forever, repeatedly visit " + ns[0];
        for (std::size_t i = 1; i < ns.size(); ++i) out += ", then " + ns[i];
        return out;
      }
      case pattern::ordered_patrolling:
        return "patrol " + all + " in this order forever " + before_chain(ns)
               + ", and after each visit to one of them do not return to it before visiting the "
               + "one before it " + cycle(ns);
      case pattern::strictly_ordered_patrolling: {
        // k = 2 is the same formula as ordered_patrolling and is recognized as that.
        std::vector<std::string> first(ns.begin(), ns.end() - 1);
        return "patrol " + all + " strictly in this order forever " + before_chain(ns)
               + ", after each visit to one of them do not return to it before visiting the one "
               + "before it " + cycle(ns) + ", and after each visit to " + join_list(first, "or")
               + " do not return to it before visiting the next one in the list";
      }
      case pattern::fair_patrolling:
        return "visit " + all + " infinitely often, and after each visit to one of them do not "
               + "return to it before visiting the next one " + cycle(ns);
      case pattern::instantaneous_reaction:
        return "whenever you are at " + a + ", be at " + b + " as well";
      case pattern::bound_reaction:
        return "be at " + a + " exactly when you are at " + b;
    }
    return "satisfy " + std::string(ltl::pattern_name(in.p));
  }

 private:
  const explain_options& o_;
};

}  // namespace

std::string count_phrase(int n) {
  if (n >= 1 && n <= 12)
    return std::string(count_words[n]);
  return std::to_string(n) + " times";
}

std::string explain_instance(const ltl::pattern_instance& instance,
                             const explain_options& options) {
  return renderer(options).pattern_clause(instance);
}

std::string explain(formula f, const explain_options& options) {
  const renderer r(options);
  if (!options.use_patterns)
    return r.top(f);
  const ltl::recognition rec = ltl::recognize(f, options.recognize);
  using shape = ltl::recognition::shape_kind;
  // In a conjunction, the visit of a place and a bound on its visits are one clause (F a and
  // at most two visits: "visit A at least once, but at most twice"), not two that read like
  // three visits ("visit A, and visit A at most twice").
  const auto is_visit_of = [](const ltl::pattern_instance& q, formula place) {
    return q.p == pattern::visit && q.props.size() == 1 && q.props[0] == place;
  };
  const auto bounded = [&](const ltl::pattern_instance& part) {
    return rec.shape == shape::conjunction && part.p == pattern::upper_restricted_avoidance
           && part.props.size() == 1
           && std::any_of(rec.parts.begin(), rec.parts.end(),
                          [&](const auto& q) { return is_visit_of(q, part.props[0]); });
  };
  std::vector<std::string> clauses;
  std::vector<formula> said_with_bound;
  for (const auto& part : rec.parts)
    if (bounded(part)) said_with_bound.push_back(part.props[0]);
  for (const auto& part : rec.parts) {
    if (std::any_of(said_with_bound.begin(), said_with_bound.end(),
                    [&](formula place) { return is_visit_of(part, place); }))
      continue;
    clauses.push_back(bounded(part) ? r.bounded_visit(part) : r.pattern_clause(part));
  }
  switch (rec.shape) {
    case shape::single:
    case shape::conjunction:
      return renderer::join_clauses(clauses, ", and ");
    case shape::disjunction:
      return renderer::join_clauses(clauses, "; or alternatively, ");
    case shape::unknown:
      break;
  }
  if (rec.parts.empty() || !(f.is(op::And) || f.is(op::Or)))
    return r.top(f);
  for (formula g : rec.unmatched) clauses.push_back(bracket(r.top_operand(g)));
  return renderer::join_clauses(clauses, f.is(op::And) ? ", and " : "; or alternatively, ");
}

std::string explain(formula f, const std::function<std::string(formula prop)>& name_of) {
  explain_options options;
  options.name_of = name_of;
  return explain(f, options);
}

}  // namespace lang2ltl::pipeline
