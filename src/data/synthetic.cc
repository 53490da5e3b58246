// SPDX-License-Identifier: MIT
// The synthetic lifted-command generator. The English is a small template grammar written for
// this project: `(x|y)` choice, `[x]` optional, `<rule>` a named rule, `$1`/`$2` the bound
// propositions, `@name` a value computed from the instance (lists, counts, chains). Every
// template is parsed once; sampling and counting walk the same trees, so the counts of surface
// forms are exact for the grammar. Gold formulas come from ltl::instantiate, never from text.
#include "lang2ltl/data/synthetic.hh"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <unordered_set>

#include "lang2ltl/data/clause_order.hh"
#include "lang2ltl/data/splits.hh"

namespace lang2ltl::data {

namespace {

using ltl::pattern;

// ---- the template language -----------------------------------------------------------------

struct gnode {
  enum class kind : std::uint8_t { word, seq, choice, rule, var, dyn };
  kind k = kind::seq;
  std::string text;  // word, rule name or dyn spec
  int index = 0;     // var: 1-based proposition index
  std::vector<gnode> kids;
};

class template_parser {
 public:
  explicit template_parser(std::string_view s) : s_(s) {}

  gnode parse() {
    gnode n = parse_seq();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return n;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw std::logic_error("synthetic grammar: " + why + " in template: " + std::string(s_));
  }

  static bool is_word_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '-' || c == '\'';
  }

  gnode parse_seq() {
    gnode seq;
    seq.k = gnode::kind::seq;
    while (true) {
      while (pos_ < s_.size() && s_[pos_] == ' ') ++pos_;
      if (pos_ >= s_.size()) break;
      const char c = s_[pos_];
      if (c == ')' || c == '|' || c == ']') break;
      seq.kids.push_back(parse_item());
    }
    return seq;
  }

  gnode parse_item() {
    const char c = s_[pos_];
    if (c == '(' || c == '[') {
      const char close = c == '(' ? ')' : ']';
      ++pos_;
      gnode ch;
      ch.k = gnode::kind::choice;
      while (true) {
        ch.kids.push_back(parse_seq());
        if (pos_ >= s_.size()) fail("unclosed group");
        if (s_[pos_] == '|') {
          ++pos_;
          continue;
        }
        if (s_[pos_] != close) fail("mismatched bracket");
        ++pos_;
        break;
      }
      // `[x]` and `(x)?` are optional: add the empty alternative.
      if (close == ']') {
        ch.kids.push_back(gnode{});
      } else if (pos_ < s_.size() && s_[pos_] == '?') {
        ++pos_;
        ch.kids.push_back(gnode{});
      }
      return ch;
    }
    if (c == '<') {
      const auto end = s_.find('>', pos_);
      if (end == std::string_view::npos) fail("unclosed rule name");
      gnode r;
      r.k = gnode::kind::rule;
      r.text = std::string(s_.substr(pos_ + 1, end - pos_ - 1));
      pos_ = end + 1;
      return r;
    }
    if (c == '$') {
      if (pos_ + 1 >= s_.size() || s_[pos_ + 1] < '1' || s_[pos_ + 1] > '9') fail("bad $");
      gnode v;
      v.k = gnode::kind::var;
      v.index = s_[pos_ + 1] - '0';
      pos_ += 2;
      return v;
    }
    if (c == '@') {
      std::size_t end = pos_ + 1;
      while (end < s_.size() && (is_word_char(s_[end]) || s_[end] == ':' || s_[end] == '_')) ++end;
      gnode d;
      d.k = gnode::kind::dyn;
      d.text = std::string(s_.substr(pos_ + 1, end - pos_ - 1));
      pos_ = end;
      return d;
    }
    if (c == ',' || c == '.' || c == ';' || c == ':' || c == '?') {
      ++pos_;
      gnode w;
      w.k = gnode::kind::word;
      w.text = std::string(1, c);
      return w;
    }
    if (!is_word_char(c)) fail("unexpected character '" + std::string(1, c) + "'");
    std::size_t end = pos_;
    while (end < s_.size() && is_word_char(s_[end])) ++end;
    gnode w;
    w.k = gnode::kind::word;
    w.text = std::string(s_.substr(pos_, end - pos_));
    pos_ = end;
    return w;
  }

  std::string_view s_;
  std::size_t pos_ = 0;
};

gnode parse_template(std::string_view s) { return template_parser(s).parse(); }

// ---- the grammar text ----------------------------------------------------------------------

/// How a form may be wrapped and joined: `imp` a plain imperative ("could you X", "you must
/// X"); `neg` an imperative that only takes "please"-like wrappers (negated, or after a
/// subordinate clause); `decl` a full sentence ("note that X"); `ger` a gerund phrase (after
/// "while"); `wout` a phrase after "without"; `ell` a count that leaves out its place, said
/// of the place the first part names ("visit a at least twice , but at most four times").
// Forms by their kind of sentence: imperative, negated, declarative, gerund ("visiting a"),
// after "without", elliptical (a count alone: "at least twice") and afterthoughts (an order
// or a count said after the places, drawn only with synth_options::afterthoughts).
enum class tag : std::uint8_t { imp, neg, decl, ger, wout, ell, aft };

struct form_spec {
  tag t;
  int min_k;  // bounds on the number of props (list patterns) or the count (counted patterns)
  int max_k;
  const char* text;
};

constexpr int any = 1000;

// Shared rules.
const std::pair<const char*, const char*> k_rules[] = {
    {"go", "(go to|visit|reach|head to|get to|make your way to|travel to|move to|proceed to|"
           "navigate to|stop by|arrive at|drive to)"},
    {"going", "(going to|visiting|reaching|getting to|heading to|stopping by|arriving at)"},
    {"gone", "(been to|visited|reached|gotten to|arrived at|gone to)"},
    {"cv", "(visit|go to|enter|stop by|pass through|drop by)"},
    {"eventually", "(eventually|at some point|sooner or later|before you are done|at some time|"
                   "before the end of the task)"},
    {"eventually_pre", "(eventually|at some point|sooner or later)"},
    {"anyorder", "(in any order|in whatever order you like|no matter the order|"
                 "in no particular order|in any sequence you like|in an arbitrary order)"},
    {"must", "(must|have to|need to|should)"},
    {"always", "(at all times|always|the whole time|throughout the task|no matter what|"
               "under any circumstances|for the entire mission)"},
    {"ever", "(at any time|ever|at any point|under any circumstances)"},
    {"forbidden", "(forbidden|not allowed|prohibited|off limits|not permitted)"},
    {"cannot", "(cannot|can not|are not allowed to|must not|may not|should not)"},
    {"forever", "(forever|endlessly|indefinitely|over and over|again and again|"
                "without end|infinitely often|for as long as you operate)"},
    {"inorder", "(in that order|in this order|in the given order|one after another|"
                "in sequence|in the order listed|sequentially)"},
    {"strictorder", "(in this exact order|in that exact order|in strict order|"
                    "strictly in this order|in precisely this order)"},
    {"once1", "(only once|exactly once|just once|one time only)"},
    {"then", "(then|after that|next|afterwards|later|subsequently)"},
    {"finally", "(and finally|finally|and then|then|and lastly|lastly|and at the end)"},
    {"first", "(first|to begin|to start|first of all)"},
    {"after_going", "(<going>|you have <gone>|you <go>)"},
    {"immediately", "(immediately|right away|straight away|at once|without delay|"
                    "in the very next step|at the next time step)"},
    {"right", "(right|immediately|directly|just)"},
    {"stay", "(stay|remain|wait|linger)"},
    {"see", "(see|reach|get to|arrive at|visit|observe)"},
    {"later", "(afterwards|later|eventually|at some later point|sooner or later|after that|"
              "at some point after that)"},
    {"every_time", "(whenever|every time|each time|any time)"},
    {"sep", "(,|, and|. also ,|;)"},
    {"lastsep", "(, and|, and also|; and|. also ,)"},
};

struct pattern_forms {
  pattern p;
  std::vector<form_spec> forms;
};

// The forms of each pattern. $1, $2: the props (trigger, response for pair patterns).
const std::vector<pattern_forms>& pattern_table() {
  static const std::vector<pattern_forms> table = {
      {pattern::visit,
       {
           {tag::imp, 1, any, "<go> @and [<anyorder>]"},
           {tag::imp, 1, any, "<eventually_pre> <go> @and"},
           {tag::imp, 1, any, "<go> @and <eventually>"},
           {tag::imp, 1, 1, "(find|reach|locate|end up at) $1 [<eventually>]"},
           {tag::imp, 2, any, "(visit|go to|reach|stop by) (each of|all of|every one of) @andp "
                              "[<anyorder>]"},
           {tag::imp, 2, any, "make sure (to visit|you visit|you go to|you reach) @and "
                              "[<anyorder>]"},
           {tag::imp, 1, 1, "make sure (to visit|you visit|you go to|you reach) $1 "
                            "[<eventually>]"},
           {tag::decl, 1, any, "you <must> <go> @and [<anyorder>]"},
           {tag::decl, 1, 1, "$1 (must|has to|should) be visited [<eventually>]"},
           {tag::decl, 2, any, "@and (must|have to|should) (all)? be visited [<anyorder>]"},
           {tag::decl, 2, any, "the (places|locations|spots|stops) (to visit|you need to visit|"
                               "on your list) are @andp [, <anyorder>]"},
           {tag::decl, 1, 1, "your (destination|goal|target) is $1"},
           {tag::decl, 1, any, "at some point (you <must> <go>|<go>) @and"},
           {tag::ger, 1, any, "(visiting|going to|reaching) @and"},
       }},
      {pattern::sequenced_visit,
       {
           {tag::imp, 2, any, "@chain:sv_first:sv_mid:sv_last"},
           {tag::imp, 2, any, "<go> @andp <inorder>"},
           {tag::imp, 2, any, "<go> @andp <inorder> , (stopping elsewhere in between is fine|"
                              "other stops in between are fine|you may pass other places in "
                              "between|detours along the way are allowed)"},
           {tag::imp, 2, any, "@rpairs:sv_rlink:sep:lastsep"},
           {tag::imp, 2, 2, "<go> $1 (and|,) (later|afterwards|some time after that|"
                            "after that) <go> $2"},
           {tag::imp, 2, 2, "<go> $2 (at some point)? after (<going>|you have <gone>) $1"},
           // a place to pass on the way: "go to a via b" visits b, then a ("via b and c": b,
           // c, then a)
           {tag::imp, 2, any, "<go> @last (through|via|by way of) @butlast"},
           {tag::imp, 2, 2, "<go> $2 , (passing|going) through $1 (first|on the way|along the "
                            "way)?"},
           {tag::imp, 2, any, "(pass|go) through @butlast on (the|your) way to @last"},
           {tag::imp, 2, 2, "<go> $2 , but (go|pass) through $1 first"},
           {tag::imp, 2, 2, "<go> $2 after passing (through)? $1"},
           // both places named, then which comes first: "go to a and b , but visit b first"
           {tag::imp, 2, 2, "<go> (both)? ($1 and $2|$2 and $1) , but (<go> $1 first|start "
                            "with $1|$1 (comes|goes) first)"},
           {tag::decl, 2, any, "@chain:sv_first_you:sv_mid:sv_last"},
           {tag::decl, 2, any, "(your route|the route|your plan) (is|should be) @andp , "
                               "<inorder>"},
           // the order said after both places (synth_options::afterthoughts)
           // (not "visit b after a", "before b": the human data reads those as ordered visits)
           {tag::aft, 2, 2, "<go> (both)? ($1 and $2|$2 and $1) , but (<go>|visit) $1 first"},
           {tag::aft, 2, 2, "<go> ($1 and $2|$2 and $1) , (but|with)? $1 first"},
           {tag::aft, 2, 2, "<go> ($1 and $2|$2 and $1) , (but|and)? (make sure|be sure) (to "
                            "<go> $1 first|that $1 comes first)"},
           {tag::aft, 2, 2, "<go> ($1 and $2|$2 and $1) , (making sure|so that) $1 (comes|is) "
                            "first"},
           {tag::aft, 2, 2, "<go> ($1 and $2|$2 and $1) , but $1 (has to|must|should) (come|be) "
                            "first"},
           {tag::aft, 2, 2, "<go> ($1 and $2|$2 and $1) , but (<go>|visit) $2 (last|second)"},
           {tag::aft, 2, 2, "<go> ($1 and $2|$2 and $1) , (starting|beginning) (with|at) $1"},
       }},
      {pattern::ordered_visit,
       {
           {tag::neg, 2, any, "@pairs:ov_link:sep:lastsep , (and|) (eventually|finally|"
                              "in the end) <go> @last"},
           {tag::imp, 2, any, "<go> @andp (in that order|in this order|in exactly this order|"
                              "in this specific order) , (and|but) (never|do not) (visit|go to|"
                              "enter) (any of them|any place) (out of order|"
                              "out of turn|ahead of its turn|before the one before it)"},
           {tag::imp, 2, any, "<go> @andp in order , without (visiting|reaching|entering) "
                              "(any of them|any one of them) (out of order|out of turn|"
                              "before the previous one)"},
           {tag::imp, 2, any, "@rpairs:ov_rlink:sep:lastsep"},
           {tag::imp, 2, 2, "<go> $2 , but (not|never) (before|until) (<going>|you have "
                            "<gone>|you <go>) $1"},
           // the earlier place said last: "go to b , but first go to a" (a before b, both)
           {tag::imp, 2, 2, "<go> $2 , but (before that|first) <go> $1"},
           {tag::imp, 2, 2, "<go> $2 , but <go> $1 (first|before that|beforehand)"},
           {tag::neg, 2, 2, "(do not|never) <go> $2 (until|before) (you have <gone>|you <go>|"
                            "<going>) $1 , (and|but) (do|make sure to) <go> $2 "
                            "(eventually|in the end|at some point)"},
           {tag::decl, 2, 2, "you (can|may) only <go> $2 after (<going>|you have <gone>) $1 , "
                             "and you <must> <go> $2 (eventually|in the end|at some point)"},
           {tag::imp, 3, any, "<go> @last , but only after (visiting|going to|reaching) "
                               "@butlast (in that order|in this order|in order) , (never|"
                               "without) (visiting|entering) (one|any of them) (before|ahead of) "
                               "the one (preceding|before) it"},
       }},
      {pattern::strictly_ordered_visit,
       {
           {tag::imp, 2, any, "<go> @andp <strictorder> , (visiting|going to|stopping at) each "
                              "(place|location|one|of them)? <once1>"},
           {tag::imp, 2, any, "<go> @andp <strictorder> , (never|without ever) (going back to|"
                              "returning to|revisiting) (one|any of them) (before reaching|"
                              "until you reach|before you reach) the next"},
           {tag::imp, 2, any, "<go> @andp <strictorder> , (with no|without) (revisits|"
                              "backtracking|repeat visits) (and no|or) (skipping ahead|"
                              "out of order visits|visits out of order)"},
           {tag::neg, 2, any, "@rpairs:sov_rlink:sep:lastsep"},
           {tag::imp, 2, any, "@chain:sov_first:sov_mid:sov_last , (and|) (never|do not) "
                              "(visit them out of order|go out of order|skip ahead)"},
           {tag::decl, 2, any, "you <must> <go> @andp <strictorder> , and you (may|can) "
                               "(visit|enter) each (one|place|of them) only once"},
       }},
      {pattern::patrolling,
       {
           {tag::imp, 1, any, "(keep|continue|go on) (visiting|going to|returning to|cycling "
                              "through) @and [<forever>]"},
           {tag::imp, 1, any, "(patrol|keep patrolling|circle through|loop through) @and "
                              "[<forever>]"},
           {tag::imp, 1, any, "(always eventually|infinitely often) (visit|go to|reach) @and"},
           {tag::imp, 1, any, "(visit|go to) @and (infinitely often|again and again|over and "
                              "over|forever|endlessly|an infinite number of times|repeatedly , "
                              "forever)"},
           {tag::neg, 1, any, "(never stop|do not ever stop|do not stop) (visiting|going to|"
                              "returning to) @and"},
           {tag::imp, 2, any, "(keep (moving|going|traveling)|go on (moving|traveling)) (back "
                              "and forth|around) between @andp [<forever>]"},
           {tag::imp, 1, any, "(visit|go to|cycle through) @andp (in an endless loop|on repeat|"
                              "in an infinite loop|round and round)"},
           {tag::decl, 1, any, "you <must> (keep|continue) (visiting|going to|returning to) @and "
                               "[<forever>]"},
           {tag::decl, 1, any, "@and (must|should|have to) be visited (infinitely often|again "
                               "and again , forever|over and over , without end|repeatedly , "
                               "forever)"},
           {tag::ger, 1, any, "(patrolling|endlessly visiting|repeatedly visiting|circling "
                              "through) @and"},
       }},
      {pattern::past_avoidance,
       {
           {tag::neg, 2, 2, "(do not|never) <go> $1 (until|before|till) (you <see> $2|you have "
                            "<gone> $2|<going> $2|$2 (has been|is) (visited|reached))"},
           {tag::imp, 2, 2, "(stay away from|avoid|keep away from|keep out of|steer clear of) $1 "
                            "(until|till) (you <see> $2|you have <gone> $2|$2 has been "
                            "visited)"},
           {tag::decl, 2, 2, "you <cannot> <go> $1 ((until|before) (you <see> $2|you have "
                             "<gone> $2)|unless you have first <gone> $2)"},
           {tag::decl, 2, 2, "$1 (is|stays|remains) <forbidden> (until|till) (you <see> $2|you "
                             "have <gone> $2|$2 has been visited)"},
           {tag::imp, 2, 2, "<go> $2 before (you <go>|<going>|you ever <go>) $1"},
           {tag::imp, 2, 2, "before (you <go>|<going>|you ever <go>) $1 , <go> $2"},
           {tag::imp, 2, 2, "[first] <go> $2 , (and)? only (then|after that) (are you allowed "
                            "to|may you|can you) <go> $1"},
           {tag::decl, 2, 2, "(reaching|visiting) $2 (unlocks|opens up|is what unlocks) $1 , "
                             "(and|so) (do not|never) <go> $1 before (that|then)"},
           {tag::decl, 2, 2, "$2 (must|has to) (be visited|come) before (any visit to|you "
                             "enter|you <go>) $1"},
           // the avoidance lasts while the robot is on its way: "go to b without passing a"
           // (not "without visiting": the human data's "do not visit b without visiting a"
           // means the opposite order; and no "go to b , but never pass a on the way": it
           // reads as "go to b , but never pass a", an avoidance for good, up to its last words)
           {tag::imp, 2, 2, "<go> $2 without (going through|passing through|passing|going "
                            "past) $1 [(first|on the way|along the way)]"},
           {tag::imp, 2, 2, "<go> $2 while (avoiding|staying away from|steering clear of|"
                            "keeping away from) $1"},
           {tag::imp, 2, 2, "<go> $2 , but not (through|via|by way of|past) $1"},
           {tag::imp, 2, 2, "(avoid|stay away from|steer clear of|do not (go|pass) through) $1 "
                            "(while <going>|on (the|your) way to|as you head to) $2"},
           {tag::imp, 2, 2, "on (the|your) way to $2 , (avoid|stay away from|do not (go|pass) "
                            "through|do not <go>) $1"},
       }},
      {pattern::future_avoidance,
       {
           {tag::neg, 2, 2, "(once|after|as soon as) you (<go>|have <gone>) $1 , (never|do "
                             "not ever|do not) <go> $2 (again|afterwards|after that|from then "
                             "on|from that point on)"},
           {tag::neg, 2, 2, "never <go> $2 (once|after) you have <gone> $1"},
           {tag::neg, 2, 2, "(do not|never) <go> $2 (after|once) (you have <gone>|<going>|you "
                            "<go>) $1"},
           {tag::neg, 2, 2, "if you (ever)? <go> $1 , (you (can|may) never <go> $2 "
                             "(again|afterwards|after that)|stay away from $2 from then on|$2 "
                             "becomes off limits [for good])"},
           {tag::decl, 2, 2, "(visiting|reaching) $1 (means|implies) (that)? you (can|may) "
                             "never <go> $2 (afterwards|after that|again)"},
           {tag::decl, 2, 2, "$2 is <forbidden> (once|after) you (have <gone>|<go>) $1"},
           {tag::imp, 2, 2, "(avoid|stay away from|steer clear of) $2 [forever] (once|after) "
                            "you (have <gone>|<go>) $1"},
       }},
      {pattern::global_avoidance,
       {
           {tag::imp, 1, any, "(avoid|stay away from|keep away from|steer clear of|keep out "
                              "of) @and [<always>]"},
           {tag::imp, 1, any, "avoid (going to|visiting|entering) @or [<always>]"},
           {tag::imp, 1, any, "(keep|continue|keep on) (avoiding|staying away from|steering clear "
                              "of|keeping away from) @and [<always>]"},
           {tag::neg, 1, any, "(never|do not ever) (<go>|enter|set foot in|go through|pass "
                              "through|pass by|cross) @or"},
           {tag::neg, 1, any, "do not (<go>|enter) @or [<ever>]"},
           {tag::decl, 1, any, "you (must|should|may) never (<go>|enter) @or"},
           {tag::decl, 1, any, "you <cannot> (<go>|enter) @or [<ever>]"},
           {tag::decl, 1, any, "@and (must|should) (never|not ever) be (visited|entered)"},
           {tag::decl, 1, any, "(visiting|going to|entering) @or is <forbidden>"},
           {tag::decl, 1, any, "@and @is (off limits|out of bounds|forbidden) [<always>]"},
           {tag::imp, 1, any, "make sure (that)? you never (<go>|enter) @or"},
           {tag::ger, 1, any, "(avoiding|staying away from|steering clear of|keeping away "
                              "from) @and"},
           {tag::ger, 1, any, "(never going to|never visiting|never entering|never passing "
                              "through|never going through) @or"},
           {tag::wout, 1, any, "(ever)? (going to|visiting|entering|setting foot in|going "
                               "through|passing through) @or"},
       }},
      {pattern::upper_restricted_avoidance,
       {
           {tag::imp, 1, any, "<cv> $1 (at most|no more than|not more than|up to|a maximum of) "
                              "@times"},
           {tag::neg, 1, any, "(do not|never) <cv> $1 more than @times"},
           {tag::decl, 1, any, "you (may|can|are allowed to) <cv> $1 (at most|no more than) "
                               "@times"},
           {tag::neg, 1, any, "(do not|never) <cv> $1 on more than @occ"},
           {tag::imp, 1, any, "<cv> $1 @times (or fewer|or less|at the most|tops)"},
           {tag::decl, 1, any, "(visits|trips) to $1 (are limited to|must not exceed|cannot "
                               "exceed|are capped at) @num"},
           {tag::imp, 1, any, "<cv> $1 fewer than @times1"},
           {tag::neg, 1, any, "(do not|never) <cv> $1 @times1 or more"},
           {tag::neg, 1, any, "(do not|never) <cv> $1 @times1"},
           {tag::decl, 1, any, "you <cannot> <cv> $1 (more than @times|@times1 or more)"},
           {tag::neg, 1, 1, "never (return to|go back to|revisit) $1 (once you have left it|"
                            "after leaving it|after your first visit)"},
           {tag::decl, 1, any, "(make|pay) no more than @visits to $1"},
           {tag::ell, 1, any, "(at most|no more than|not more than|up to|a maximum of) @times"},
           {tag::ell, 1, any, "(never|not) more than @times"},
           {tag::ell, 1, any, "@times (at the most|tops|or fewer)"},
           // a limit said after a permission (synth_options::afterthoughts): no visit is
           // asked for, unlike "visit a , but at most twice" (& F a and the limit)
           {tag::aft, 1, any, "(you (may|can)|feel free to) <cv> $1 , but (no more than|at most|"
                              "not more than|never more than) @times"},
           {tag::aft, 1, any, "<cv> $1 (as often as you like|if you want|if you like) , but (no "
                              "more than|at most|not more than) @times"},
       }},
      {pattern::lower_restricted_avoidance,
       {
           {tag::imp, 1, any, "<cv> $1 (at least|no fewer than|not less than|a minimum of|no "
                              "less than) @times"},
           {tag::imp, 1, any, "<cv> $1 @times or more"},
           {tag::imp, 1, any, "<cv> $1 on at least @occ"},
           {tag::neg, 2, any, "(do not|never) <cv> $1 (fewer|less) than @times"},
           {tag::imp, 2, any, "<cv> $1 more than @timesm1"},
           {tag::imp, 1, any, "make (at least @visits|@num or more visits) to $1"},
           {tag::decl, 1, any, "you <must> <cv> $1 (at least|no fewer than) @times"},
           {tag::decl, 2, any, "you <cannot> <cv> $1 fewer than @times"},
           {tag::decl, 1, any, "$1 (must|has to|should) be visited (at least|no fewer than) "
                               "@times"},
           {tag::ell, 1, any, "(at least|no fewer than|not less than|a minimum of) @times"},
           {tag::ell, 1, any, "@times or more"},
           // the count said after the visit (synth_options::afterthoughts)
           {tag::aft, 1, any, "<cv> $1 , (but|and)? (at least|no fewer than|not less than|a "
                              "minimum of) @times"},
           {tag::aft, 1, any, "<cv> $1 , (and|but) (do it|do so|go there)? @times or more"},
       }},
      {pattern::exact_restricted_avoidance,
       {
           {tag::imp, 1, any, "<cv> $1 (exactly|precisely) @times"},
           {tag::imp, 1, any, "<cv> $1 @times"},
           {tag::imp, 1, 1, "<cv> $1 (only|just) once"},
           {tag::decl, 1, any, "you <must> <cv> $1 @times"},
           {tag::ell, 1, any, "(exactly|precisely) @times"},
           {tag::ell, 1, any, "only @times"},
           {tag::imp, 1, any, "<cv> $1 @times , (no more , no less|no more and no fewer|not "
                              "more and not less|neither more nor less|no more and no less)"},
           {tag::imp, 1, any, "<cv> $1 on exactly @occ"},
           {tag::imp, 1, any, "make exactly @visits to $1"},
           {tag::imp, 1, any, "<cv> $1 no more and no fewer than @times"},
           {tag::decl, 1, any, "you <must> <cv> $1 exactly @times"},
           {tag::decl, 1, any, "the number of (visits|trips) to $1 (must|should|has to) be "
                               "exactly @num"},
           {tag::imp, 1, any, "<cv> $1 @times and (then)? (never again|not again|not any more "
                              "times)"},
           // the count said after the visit (synth_options::afterthoughts)
           {tag::aft, 1, any, "<cv> $1 , (but|and)? (only|just|exactly|precisely) @times"},
           {tag::aft, 1, any, "<cv> $1 , but (no more and no fewer than|not more and not less "
                              "than) @times"},
           {tag::aft, 1, any, "<cv> $1 , (but|and) (do it|do so|go there)? (only|exactly) "
                              "@times"},
       }},
      {pattern::delayed_reaction,
       {
           {tag::neg, 2, 2, "<every_time> you <go> $1 , (<go> $2 <later>|you <must> <go> $2 "
                             "<later>)"},
           {tag::neg, 2, 2, "<every_time> you (<go>|<see>) $1 , (you <must>)? <go> $2"},
           {tag::neg, 2, 2, "if you (ever)? <go> $1 , (then)? (you must|make sure to|you have "
                             "to) <go> $2 <later>"},
           {tag::imp, 2, 2, "(<go>|visit) $2 (at some point)? after (each|every) (visit to|time "
                            "you <go>) $1"},
           {tag::decl, 2, 2, "(each|every) (visit to|trip to) $1 (must|has to|should) "
                             "(eventually|sooner or later)? be followed by (visiting|going to) "
                             "$2"},
           {tag::neg, 2, 2, "(once|after) you (<go>|have <gone>) $1 , (you (must|have to) "
                             "<go> $2 (too|as well|later)|you (must|have to) also <go> $2|<go> $2 "
                             "(too|later|as well))"},
           {tag::decl, 2, 2, "$2 (must|has to) (eventually)? follow (every|each|any) visit to "
                             "$1"},
           {tag::decl, 2, 2, "(visiting|going to|reaching) $1 (obliges you|means you have|"
                             "requires you) to <go> $2 <later>"},
       }},
      {pattern::prompt_reaction,
       {
           {tag::neg, 2, 2, "(whenever|every time|each time|as soon as) you (<go>|get to|"
                             "reach) $1 , (<go>|move to|proceed to|go straight to) $2 "
                             "<immediately>"},
           {tag::neg, 2, 2, "(immediately|right|directly) after (visiting|reaching|each visit "
                             "to|every visit to|<going>) $1 , (<go>|you must <go>|head straight "
                             "to|move on to) $2"},
           {tag::imp, 2, 2, "(always)? (<go>|go straight to) $2 (immediately|right|directly) "
                            "after (you <go>|<going>|each visit to) $1"},
           {tag::decl, 2, 2, "if you (<go>|reach) $1 , (your very next stop|the very next place "
                             "you visit|the next place you go) (must|has to|should) be $2"},
           {tag::decl, 2, 2, "$1 must (always)? be (immediately|directly) followed by $2"},
           {tag::decl, 2, 2, "(any|every|each) visit to $1 (must|has to) be followed "
                             "<immediately> by (visiting|going to|one visit to) $2"},
       }},
      {pattern::bound_delay,
       {
           {tag::imp, 2, 2, "<go> $2 <right> after (each visit to|every visit to|<going>|you "
                            "<go>) $1 , and (at no other time|never at any other time|never "
                            "otherwise|not at any other time)"},
           {tag::imp, 2, 2, "<go> $2 (right after|immediately after|directly after) $1 (and "
                            "only then|but only then|and at no other time|and never "
                            "otherwise)"},
           {tag::decl, 2, 2, "(every|each) visit to $1 (must|has to) be (immediately|directly) "
                             "followed by (visiting|going to|one visit to) $2 , and $2 (may|can) only be "
                             "visited (right|immediately|directly) after $1"},
           {tag::decl, 2, 2, "$2 (must|has to) come (right|immediately|directly) after $1 , and "
                             "only (right|immediately|directly) after $1"},
           {tag::decl, 2, 2, "you (must|should) be at $2 (in the next step|at the next "
                             "moment|one step later) (if and only if|exactly when|precisely "
                             "when) you are at $1 (now)?"},
           {tag::neg, 2, 2, "(whenever|each time) you (<go>|reach) $1 , (go|move|head) "
                             "(straight|directly)? to $2 (next|right after) , and (never|do "
                             "not) (go to|visit|enter) $2 (at any other time|otherwise|under "
                             "any other circumstances)"},
           {tag::imp, 2, 2, "(visit|reach) $2 <right> after $1 , and (only|never except) "
                             "(right|immediately|directly) after $1"},
       }},
      {pattern::wait,
       {
           {tag::imp, 2, 2, "<stay> (at|in) $1 (until|till) (you (see|reach|get to) $2|$2 "
                            "(is reached|appears|shows up)|reaching $2)"},
           {tag::neg, 2, 2, "(do not|never) leave $1 (until|before|till) (you (see|reach|get "
                            "to|<go>) $2|$2 (is reached|appears))"},
           {tag::imp, 2, 2, "(keep|continue) (staying at|being at|waiting at) $1 until you "
                            "(reach|see|get to) $2"},
           {tag::imp, 2, 2, "(remain at|stay at|hold at) $1 (and wait)? (for|until) $2"},
           {tag::imp, 2, 2, "wait (at|in) $1 (for|until) $2"},
           {tag::decl, 2, 2, "you (must|have to|should) (stay|remain) (at|in) $1 (until|till) "
                             "(you (see|reach|get to) $2|$2 (is reached|appears))"},
           {tag::neg, 2, 2, "(until|till) you (reach|see|get to) $2 , (stay|remain|wait) "
                            "(at|in) $1"},
           {tag::decl, 2, 2, "$1 is where you (must|should) (stay|remain|wait) until (you reach|"
                             "you see|you get to) $2"},
       }},
  };
  return table;
}

// Links of the chain forms. $1 $2: consecutive props (a pair) or one prop (a chain item).
const std::pair<const char*, const char*> k_link_rules[] = {
    {"sv_first", "[first] <go> $1"},
    {"sv_first_you", "[first ,] you <must> <go> $1"},
    {"sv_mid", "<then> [<go>] $1"},
    {"sv_last", "<finally> [<go>] $1"},
    {"sv_rlink", "<go> $2 (at some point)? after (<going>|you have <gone>) $1"},
    {"ov_link", "(do not|never) <go> $2 (until|before) (you <go>|you have <gone>|<going>) $1"},
    {"ov_rlink", "(<go>|visit) $2 only after (<going>|you have <gone>) $1"},
    {"sov_rlink", "(do not|never) <go> $2 (until|before) (you <go>|you have <gone>) $1 , and "
                  "(visit|go to|enter) $1 only once before (reaching|visiting) $2"},
    {"sov_first", "[first] <go> $1 <once1>"},
    {"sov_mid", "(then|only then|after that) <go> $1 <once1>"},
    {"sov_last", "<finally> <go> $1"},
};

// Wrappers of whole commands, by tag; "X" stands for the command.
const char* const k_imp_wrappers[] = {
    "please X", "X , please", "could you X ?", "can you X ?", "would you X ?",
    "i need you to X", "i would like you to X", "i want you to X", "your task is to X",
    "your job is to X", "you should X", "you must X", "you have to X", "you need to X",
    "make sure to X", "remember to X", "be sure to X", "kindly X", "go ahead and X",
    "please , X", "try to X",
};
const char* const k_neg_wrappers[] = {"please X", "X , please", "please , X", "remember , X",
                                      "and remember , X", "important : X"};
const char* const k_decl_wrappers[] = {"note that X", "remember that X", "keep in mind that X",
                                       "be aware that X", "please note that X"};
const char* const k_openers[] = {"okay ,", "robot ,", "hey robot ,", "alright ,", "now ,",
                                 "so ,", "for this task ,", "for this mission ,", "listen ,",
                                 "here is your task :", "ok robot ,", "new task :",
                                 "next ,"};
const char* const k_closers[] = {", thanks", ", thank you", ". thanks", ", if you can",
                                 ". that is all", ", okay ?"};

const char* const k_number_words[] = {
    "zero",   "one",    "two",       "three",    "four",    "five",    "six",
    "seven",  "eight",  "nine",      "ten",      "eleven",  "twelve",  "thirteen",
    "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen", "twenty"};

// A visit of one place after which the robot stays there for good ("go to a and stay there",
// F G a); drawn only with synth_options::stays. Not "wait there", which the human data follows
// with "until" (the wait pattern).
const char* const k_stay_forms[] = {
    "<go> $1 and (stay|remain) there",
    "<go> $1 and (stay|remain) there (forever|for good|from then on|indefinitely)",
    "<go> $1 and (do not|never) leave (it|again)?",
    "(end up|finish|end) at $1 and (stay|remain) there",
    "<go> $1 and (stay|remain) put",
    "(stay|remain) at $1 (forever|for good) once you (get|arrive) there",
    "<go> $1 and (park|settle) there",
};

// The last step of a sequence that comes back to one of its places ($1), said after the
// sequence; drawn only with synth_options::revisits.
const char* const k_return_forms[] = {
    ", (then|and then|and after that|and finally|finally) (come back to|return to|go back to|"
    "head back to) $1",
    ", (then|and then|and finally) <go> $1 again",
    ", (and)? then back to $1",
    "and then (come back to|return to|go back to) $1",
    ", (then|and then|and finally) (come|go|head) back to $1 (again)?",
};

// ---- composition connectors ---------------------------------------------------------------

// A and B: "A" and "B" stand for the parts; "G" for B's gerund form, "W" for its "without"
// phrase, "E" for its count said without the place (of A's one place). "P": a choice between
// places, every part the visit of one place said as the bare place ("go to a or b", F a | F b).
// "S": a sequence of three places, one step of it a choice between two: op 's' chooses first
// ("go to either a or b , then go to c", F & | a b F c), op 't' last (F & a F | b c); drawn only
// with synth_options::choice_parts. "Q" (op 'q'): a sequence of two places whose last step is
// counted or a stay, A the first place and B the step ("go to a , then b twice", F & a and then
// exactly two visits of b); drawn only with synth_options::counted_steps.
struct connector {
  const char* text;
  int parts;
  char op;        // '&', '|', 'm' (A & (B | C)), or 's' / 't' (sequences with a choice)
  bool b_restrictive = false;  // only when the last part is an avoidance
  char needs = 0;              // 'G' / 'W' / 'E': the last part must have that form; 'P'
                               // every part is a bare place; 'S' as 'P', a sequence; 'Q' a
                               // sequence with a counted last step
};

const connector k_connectors[] = {
    {"A and B", 2, '&'},
    {"A , and B", 2, '&'},
    {"A . in addition , B", 2, '&'},
    {"A . also , B", 2, '&'},
    {"A . additionally , B", 2, '&'},
    {"A , and also B", 2, '&'},
    {"A . on top of that , B", 2, '&'},
    {"A , but B", 2, '&', true},
    {"A , but also B", 2, '&', true},
    {"A while G", 2, '&', false, 'G'},
    {"A , all while G", 2, '&', false, 'G'},
    {"A without W", 2, '&', false, 'W'},
    {"A , but E", 2, '&', false, 'E'},
    {"A but E", 2, '&', false, 'E'},
    {"A and E", 2, '&', false, 'E'},
    {"either A , or B", 2, '|'},
    {"A , or B", 2, '|'},
    {"either A or B", 2, '|'},
    {"A . alternatively , B", 2, '|'},
    {"A , or alternatively B", 2, '|'},
    {"A , or else B", 2, '|'},
    {"A or B , whichever you prefer", 2, '|'},
    {"do one of the following : A , or B", 2, '|'},
    {"A , B , and C", 3, '&'},
    {"A . in addition , B . also , C", 3, '&'},
    {"A , B , and also C", 3, '&'},
    {"A and B . additionally , C", 3, '&'},
    {"either A , B , or C", 3, '|'},
    {"A , B , or alternatively C", 3, '|'},
    {"do one of the following : A ; B ; or C", 3, '|'},
    {"<go> A or B", 2, '|', false, 'P'},
    {"<go> either A or B", 2, '|', false, 'P'},
    {"<go> A or B , whichever (you prefer|is closest|is nearer|is easier)", 2, '|', false, 'P'},
    {"<go> (one|any|any one) of A or B", 2, '|', false, 'P'},
    {"<go> one of A and B", 2, '|', false, 'P'},
    {"<go> A , B , or C", 3, '|', false, 'P'},
    {"<go> either A , B , or C", 3, '|', false, 'P'},
    {"<go> (one|any|any one) of A , B , or C", 3, '|', false, 'P'},
    {"<go> A , B , or C , whichever (you prefer|is closest|is nearer|is easier)", 3, '|', false,
     'P'},
    {"<go> either A or B , then <go> C", 3, 's', false, 'S'},
    {"<go> A or B first , and then <go> C", 3, 's', false, 'S'},
    {"after you visit A or B , <go> C", 3, 's', false, 'S'},
    {"<go> A , then <go> either B or C", 3, 't', false, 'S'},
    {"<go> A first , and then <go> B or C", 3, 't', false, 'S'},
    {"<go> A , then B", 2, 'q', false, 'Q'},
    {"<go> A and then B", 2, 'q', false, 'Q'},
    {"first <go> A , then B", 2, 'q', false, 'Q'},
    {"<go> A first , and then B", 2, 'q', false, 'Q'},
    {"<go> A , and after that B", 2, 'q', false, 'Q'},
    {"A , and either B or C", 3, 'm'},
    {"A . in addition , either B or C", 3, 'm'},
};

// How often a pattern is drawn as a part of a composition, relative to the others: robot tasks
// are mostly goals (visit, sequence, patrol, ordered visit) joined with avoidances, so those
// come three or two times as often as the rest; conjunctions three times as often as choices.
int composition_weight(pattern p) {
  switch (p) {
    case pattern::visit:
    case pattern::sequenced_visit:
    case pattern::global_avoidance: return 3;
    case pattern::patrolling:
    case pattern::ordered_visit: return 2;
    default: return 1;
  }
}

int connector_weight(const connector& c) { return c.op == '&' && c.needs != 'E' ? 3 : 1; }

// Tasks that are over once a finite sequence of visits is done.
bool ends_when_done(pattern p) {
  return p == pattern::sequenced_visit || p == pattern::ordered_visit ||
         p == pattern::strictly_ordered_visit || p == pattern::lower_restricted_avoidance ||
         p == pattern::exact_restricted_avoidance;
}

bool is_restrictive(pattern p) {
  return p == pattern::global_avoidance || p == pattern::past_avoidance ||
         p == pattern::future_avoidance || p == pattern::upper_restricted_avoidance;
}

// ---- expansion -----------------------------------------------------------------------------

std::size_t pick(std::mt19937_64& rng, std::size_t n) { return n == 0 ? 0 : rng() % n; }

bool chance(std::mt19937_64& rng, double p) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53 < p;
}

std::string number_word(int n) {
  if (n >= 0 && n <= 20) return k_number_words[n];
  return std::to_string(n);
}

/// The renderings of a count: "once"/"twice"/"thrice" or "N times", words and digits.
std::vector<std::string> times_forms(int n) {
  std::vector<std::string> out;
  if (n == 1) return {"once", "one time", "1 time"};
  if (n == 2) out.push_back("twice");
  if (n == 3) out.push_back("thrice");
  if (n <= 20) out.push_back(number_word(n) + " times");
  out.push_back(std::to_string(n) + " times");
  return out;
}

std::vector<std::string> num_forms(int n) {
  std::vector<std::string> out;
  if (n <= 20) out.push_back(number_word(n));
  out.push_back(std::to_string(n));
  return out;
}

std::vector<std::string> noun_forms(int n, std::string_view singular, std::string_view plural,
                                    std::vector<std::string_view> adjectives) {
  std::vector<std::string> out;
  for (const auto& num : num_forms(n)) {
    for (auto adj : adjectives) {
      std::string s = num;
      if (!adj.empty()) s += " " + std::string(adj);
      s += " " + std::string(n == 1 ? singular : plural);
      out.push_back(std::move(s));
    }
  }
  return out;
}

struct context {
  std::span<const std::string> props;
  int n = 0;
  bool punct = true;  // commas kept: list styles that differ only in commas are distinct
};

class grammar {
 public:
  grammar() {
    for (const auto& [name, text] : k_rules) rules_.emplace(name, parse_template(text));
    for (const auto& [name, text] : k_link_rules) rules_.emplace(name, parse_template(text));
    for (const auto& pf : pattern_table()) {
      auto& v = forms_[static_cast<std::size_t>(pf.p)];
      for (const auto& f : pf.forms) v.push_back({f, parse_template(f.text)});
    }
    for (const char* w : k_imp_wrappers) imp_wrappers_.push_back(parse_template(w));
    for (const char* w : k_neg_wrappers) neg_wrappers_.push_back(parse_template(w));
    for (const char* w : k_decl_wrappers) decl_wrappers_.push_back(parse_template(w));
    // Check every rule reference once, so a typo fails at construction, not mid-sample.
    for (const auto& [name, node] : rules_) check(node);
    for (const auto& v : forms_) {
      for (const auto& f : v) check(f.tree);
    }
  }

  struct form {
    form_spec spec;
    gnode tree;
  };

  const std::vector<form>& forms(pattern p) const { return forms_[static_cast<std::size_t>(p)]; }

  /// The forms of `p` with tag in `tags` that fit k (props or count).
  std::vector<const form*> eligible(pattern p, int k, std::initializer_list<tag> tags) const {
    std::vector<const form*> out;
    for (const auto& f : forms(p)) {
      if (k < f.spec.min_k || k > f.spec.max_k) continue;
      if (std::find(tags.begin(), tags.end(), f.spec.t) == tags.end()) continue;
      out.push_back(&f);
    }
    return out;
  }

  void expand(const gnode& n, const context& c, std::mt19937_64& rng,
              std::vector<std::string>& out) const {
    switch (n.k) {
      case gnode::kind::word: out.push_back(n.text); return;
      case gnode::kind::seq:
        for (const auto& k : n.kids) expand(k, c, rng, out);
        return;
      case gnode::kind::choice: expand(n.kids[pick(rng, n.kids.size())], c, rng, out); return;
      case gnode::kind::rule: expand(rule(n.text), c, rng, out); return;
      case gnode::kind::var: out.push_back(var(c, n.index)); return;
      case gnode::kind::dyn: expand_dyn(n.text, c, rng, out); return;
    }
  }

  double count(const gnode& n, const context& c) const {
    switch (n.k) {
      case gnode::kind::word:
      case gnode::kind::var: return 1;
      case gnode::kind::seq: {
        double p = 1;
        for (const auto& k : n.kids) p *= count(k, c);
        return p;
      }
      case gnode::kind::choice: {
        double s = 0;
        for (const auto& k : n.kids) s += count(k, c);
        return s;
      }
      case gnode::kind::rule: return count(rule(n.text), c);
      case gnode::kind::dyn: return count_dyn(n.text, c);
    }
    return 1;
  }

  const std::vector<gnode>& wrappers(tag t) const {
    static const std::vector<gnode> none;
    switch (t) {
      case tag::imp: return imp_wrappers_;
      case tag::neg: return neg_wrappers_;
      case tag::decl: return decl_wrappers_;
      case tag::aft: return imp_wrappers_;
      default: return none;
    }
  }

 private:
  const gnode& rule(const std::string& name) const {
    auto it = rules_.find(name);
    if (it == rules_.end()) throw std::logic_error("synthetic grammar: no rule <" + name + ">");
    return it->second;
  }

  void check(const gnode& n) const {
    if (n.k == gnode::kind::rule) (void)rule(n.text);
    if (n.k == gnode::kind::dyn && n.text.find(':') != std::string::npos) {
      std::size_t start = n.text.find(':') + 1;
      while (start <= n.text.size()) {
        std::size_t end = n.text.find(':', start);
        if (end == std::string::npos) end = n.text.size();
        (void)rule(n.text.substr(start, end - start));
        start = end + 1;
      }
    }
    for (const auto& k : n.kids) check(k);
  }

  static const std::string& var(const context& c, int index) {
    if (index < 1 || static_cast<std::size_t>(index) > c.props.size()) {
      throw std::logic_error("synthetic grammar: $" + std::to_string(index) + " unbound");
    }
    return c.props[static_cast<std::size_t>(index - 1)];
  }

  static std::vector<std::string> split_colon(const std::string& s) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= s.size()) {
      std::size_t end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      out.push_back(s.substr(start, end - start));
      start = end + 1;
    }
    return out;
  }

  /// The list renderings: style 0 "a , b and c", 1 "a , b , and c", 2 "a b and c" (k >= 3);
  /// k == 2: "a and b", "both a and b" / "a or b", "either a or b".
  /// k >= 3: with punctuation styles 0, 1, 3; in the plain style only "a b and c" and
  /// "all of a b and c" differ (0 and 3). Style 2 (no commas) is what style 0 becomes in plain.
  static std::size_t num_list_styles(std::size_t k, bool punct) {
    if (k <= 1) return 1;
    if (k == 2) return 2;
    return punct ? 3 : 2;
  }

  static std::size_t list_style(std::size_t k, bool punct, std::size_t r) {
    if (k < 3) return r;
    if (punct) return r == 2 ? 3 : r;
    return r == 1 ? 3 : 0;
  }

  /// Styles without "both" / "all of": "a and b"; "a , b and c", "a , b , and c", "a b and c".
  static std::size_t plain_style(std::size_t k, bool punct, std::size_t r) {
    return k >= 3 && punct ? r % 2 : 0;
  }

  static void render_list(std::span<const std::string> items, bool with_or, std::size_t style,
                          std::vector<std::string>& out) {
    const std::string conj = with_or ? "or" : "and";
    const std::size_t k = items.size();
    if (k == 0) return;
    if (k == 1) {
      out.push_back(items[0]);
      return;
    }
    if (k == 2) {
      if (style == 1) out.push_back(with_or ? "either" : "both");
      out.push_back(items[0]);
      out.push_back(conj);
      out.push_back(items[1]);
      return;
    }
    if (style == 3) {
      out.push_back(with_or ? "any of" : "all of");
      style = 0;
    }
    for (std::size_t i = 0; i < k; ++i) {
      if (i + 1 == k) {
        if (style == 1) out.push_back(",");
        out.push_back(conj);
      } else if (i > 0 && style != 2) {
        out.push_back(",");
      }
      out.push_back(items[i]);
    }
  }

  static std::vector<std::string> count_forms(const std::string& name, int n) {
    if (name == "times") return times_forms(n);
    if (name == "times1") return times_forms(n + 1);
    if (name == "timesm1") return times_forms(std::max(1, n - 1));
    if (name == "num") return num_forms(n);
    if (name == "occ") return noun_forms(n, "occasion", "occasions", {"", "separate", "different", "distinct"});
    if (name == "visits") return noun_forms(n, "visit", "visits", {"", "separate"});
    return {};
  }

  void expand_dyn(const std::string& name, const context& c, std::mt19937_64& rng,
                  std::vector<std::string>& out) const {
    if (name == "and" || name == "or") {
      const bool with_or = name == "or";
      const std::size_t k = c.props.size();
      render_list(c.props, with_or, list_style(k, c.punct, pick(rng, num_list_styles(k, c.punct))),
                  out);
      return;
    }
    if (name == "andp") {
      render_list(c.props, false, plain_style(c.props.size(), c.punct, pick(rng, 2)), out);
      return;
    }
    if (name == "last") {
      out.push_back(c.props.back());
      return;
    }
    if (name == "butlast") {
      const auto head = c.props.first(c.props.size() - 1);
      render_list(head, false,
                  list_style(head.size(), c.punct, pick(rng, num_list_styles(head.size(), c.punct))),
                  out);
      return;
    }
    if (name == "is") {
      out.push_back(c.props.size() == 1 ? "is" : "are");
      return;
    }
    if (auto forms = count_forms(name, c.n); !forms.empty()) {
      const auto& f = forms[pick(rng, forms.size())];
      std::size_t start = 0;
      while (start < f.size()) {
        std::size_t sp = f.find(' ', start);
        if (sp == std::string::npos) sp = f.size();
        out.push_back(f.substr(start, sp - start));
        start = sp + 1;
      }
      return;
    }
    const auto parts = split_colon(name);
    const std::size_t k = c.props.size();
    if (parts[0] == "chain" && parts.size() == 4) {
      for (std::size_t i = 0; i < k; ++i) {
        if (i > 0) out.push_back(",");
        const auto& r = rule(i == 0 ? parts[1] : i + 1 == k ? parts[3] : parts[2]);
        expand(r, {c.props.subspan(i, 1), c.n, c.punct}, rng, out);
      }
      return;
    }
    if ((parts[0] == "pairs" || parts[0] == "rpairs") && parts.size() == 4) {
      const bool reverse = parts[0] == "rpairs";
      for (std::size_t j = 0; j + 1 < k; ++j) {
        const std::size_t i = reverse ? k - 2 - j : j;
        if (j > 0) expand(rule(j + 2 == k ? parts[3] : parts[2]), c, rng, out);
        expand(rule(parts[1]), {c.props.subspan(i, 2), c.n, c.punct}, rng, out);
      }
      return;
    }
    throw std::logic_error("synthetic grammar: unknown @" + name);
  }

  double count_dyn(const std::string& name, const context& c) const {
    if (name == "and" || name == "or") {
      return static_cast<double>(num_list_styles(c.props.size(), c.punct));
    }
    if (name == "andp") return c.props.size() >= 3 && c.punct ? 2 : 1;
    if (name == "last" || name == "is") return 1;
    if (name == "butlast") {
      return static_cast<double>(num_list_styles(c.props.size() - 1, c.punct));
    }
    if (auto forms = count_forms(name, c.n); !forms.empty()) {
      return static_cast<double>(forms.size());
    }
    const auto parts = split_colon(name);
    const std::size_t k = c.props.size();
    double total = 1;
    if (parts[0] == "chain") {
      for (std::size_t i = 0; i < k; ++i) {
        const auto& r = rule(i == 0 ? parts[1] : i + 1 == k ? parts[3] : parts[2]);
        total *= count(r, {c.props.subspan(i, 1), c.n, c.punct});
      }
      return total;
    }
    if (parts[0] == "pairs" || parts[0] == "rpairs") {
      for (std::size_t j = 0; j + 1 < k; ++j) {
        if (j > 0) total *= count(rule(j + 2 == k ? parts[3] : parts[2]), c);
        total *= count(rule(parts[1]), {c.props.subspan(j, 2), c.n, c.punct});
      }
      return total;
    }
    throw std::logic_error("synthetic grammar: unknown @" + name);
  }

  std::map<std::string, gnode, std::less<>> rules_;
  std::array<std::vector<form>, ltl::num_patterns> forms_;
  std::vector<gnode> imp_wrappers_, neg_wrappers_, decl_wrappers_;
};

const grammar& the_grammar() {
  static const grammar g;  // immutable after construction (thread-safe static init)
  return g;
}

/// Joins tokens: plain style drops punctuation; otherwise punctuation sticks to the word
/// before it and repeated marks collapse.
std::string join_tokens(const std::vector<std::string>& toks, bool punctuation) {
  std::string out;
  auto is_punct = [](const std::string& t) {
    return t == "," || t == "." || t == ";" || t == ":" || t == "?";
  };
  for (std::size_t i = 0; i < toks.size(); ++i) {
    const auto& t = toks[i];
    if (t.empty()) continue;
    if (is_punct(t)) {
      if (!punctuation || out.empty()) continue;
      const char last = out.back();
      if (last == ',' || last == '.' || last == ';' || last == ':' || last == '?') {
        // ", ." -> "." ; ". ," -> "."
        if (t == "," ) continue;
        out.back() = t[0];
        continue;
      }
      out += t;
      continue;
    }
    if (!out.empty()) out += ' ';
    out += t;
  }
  return out;
}

struct rendered {
  std::vector<std::string> tokens;
  tag t = tag::imp;
};

/// The pattern type of a stay (F G a): not one of the dataset's patterns.
constexpr std::string_view k_stay_type = "stay";

bool is_list(pattern p) { return ltl::arity(p).kind == ltl::arity_kind::list; }
bool is_counted(pattern p) { return ltl::arity(p).kind == ltl::arity_kind::counted; }

}  // namespace

// ---- the synthesizer -----------------------------------------------------------------------

struct synthesizer::impl {
  synth_options opts;
  std::set<std::string> excluded_formulas;  // canonical LBT of excluded (pattern, n)
  std::vector<std::pair<pattern, int>> pairs;
  std::vector<pattern> patterns;  // patterns with at least one allowed n

  int min_k(pattern p) const {
    const int m = static_cast<int>(ltl::arity(p).min_props);
    return is_list(p) ? std::max(m, opts.min_props) : (is_counted(p) ? 1 : 2);
  }
  int max_k(pattern p) const {
    return is_list(p) ? opts.max_props : (is_counted(p) ? opts.max_count : 2);
  }

  static std::string canonical_lbt(pattern p, int n) {
    std::vector<std::string> props;
    if (is_counted(p)) {
      props = {ltl::placeholder(0)};
    } else {
      for (int i = 0; i < n; ++i) props.push_back(ltl::placeholder(static_cast<std::size_t>(i)));
    }
    return ltl::instantiate(p, props, is_counted(p) ? n : 0).lbt;
  }

  std::set<std::pair<pattern, int>> allowed_set;  // filled by the constructor

  bool allowed(pattern p, int n) const { return allowed_set.contains({p, n}); }

  bool compute_allowed(pattern p, int n) const {
    if (!ltl::in_paper_dataset(p)) return false;
    const std::string name(ltl::pattern_name(p));
    if (opts.exclude_types.contains(name)) return false;
    if (!opts.only_types.empty() && !opts.only_types.contains(name)) return false;
    if (n < min_k(p) || n > max_k(p)) return false;
    if (opts.exclude_pattern_n.contains({name, n})) return false;
    if (!excluded_formulas.empty() && excluded_formulas.contains(canonical_lbt(p, n))) return false;
    return true;
  }

  std::vector<std::string> draw_letters(std::size_t k, std::vector<std::string>& pool,
                                        std::mt19937_64& rng) const {
    if (pool.size() < k) throw std::invalid_argument("synthetic: not enough placeholder letters");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t j = opts.letters_in_order ? 0 : pick(rng, pool.size());
      out.push_back(pool[j]);
      pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(j));
    }
    return out;
  }

  int draw_n(pattern p, std::mt19937_64& rng, int cap_props) const {
    std::vector<int> ns;
    const int hi = is_list(p) ? std::min(max_k(p), cap_props) : max_k(p);
    for (int n = min_k(p); n <= hi; ++n) {
      if (allowed(p, n)) ns.push_back(n);
    }
    if (ns.empty()) return -1;
    if (is_counted(p)) {
      // Counts 1..9 three times as likely as larger ones.
      std::vector<int> weighted;
      for (int n : ns) {
        for (int w = 0; w < (n <= 9 ? 3 : 1); ++w) weighted.push_back(n);
      }
      return weighted[pick(rng, weighted.size())];
    }
    return ns[pick(rng, ns.size())];
  }

  /// The size of one part of a composition: one place (list patterns) in a quarter of the
  /// draws, else as draw_n (so with sizes 1..3 one place is twice as likely as each other size),
  /// since people mostly join one-place clauses ("go to a , but never go to b").
  int draw_part_n(pattern p, std::mt19937_64& rng) const {
    if (is_list(p) && allowed(p, min_k(p)) && chance(rng, 0.25)) return min_k(p);
    return draw_n(p, rng, opts.max_props_per_part);
  }

  /// The body of one pattern instance with a form of one of `tags`.
  rendered render(pattern p, int n, std::span<const std::string> letters,
                  std::initializer_list<tag> tags, std::mt19937_64& rng) const {
    const auto& g = the_grammar();
    const int k = is_counted(p) ? n : static_cast<int>(letters.size());
    const auto forms = g.eligible(p, k, tags);
    if (forms.empty()) throw std::logic_error("synthetic grammar: no form for a pattern");
    const auto* f = forms[pick(rng, forms.size())];
    rendered r;
    r.t = f->spec.t;
    g.expand(f->tree, {letters, n, opts.punctuation}, rng, r.tokens);
    return r;
  }

  /// Whether a pattern instance is said as an afterthought form (tag::aft): a share
  /// synth_options::afterthoughts of the instances of patterns that have one for their size.
  /// Spends no random draw when the option is 0 or the pattern has none.
  bool afterthought(pattern p, int n, std::size_t places, std::mt19937_64& rng) const {
    if (opts.afterthoughts <= 0) return false;
    const int k = is_counted(p) ? n : static_cast<int>(places);
    if (the_grammar().eligible(p, k, {tag::aft}).empty()) return false;
    return chance(rng, opts.afterthoughts);
  }

  static std::vector<std::string> props_of(pattern p, int n,
                                           const std::vector<std::string>& letters) {
    if (is_counted(p)) return std::vector<std::string>(static_cast<std::size_t>(n), letters[0]);
    return letters;
  }

  static std::string lbt_of(pattern p, int n, const std::vector<std::string>& letters) {
    return ltl::instantiate(p, letters, is_counted(p) ? n : 0).lbt;
  }

  void add_fillers(std::vector<std::string>& toks, tag t, std::mt19937_64& rng) const {
    if (!opts.fillers) return;
    const auto& g = the_grammar();
    const auto& wraps = g.wrappers(t);
    if (!wraps.empty() && chance(rng, 0.35)) {
      std::vector<std::string> wrapped;
      const auto& w = wraps[pick(rng, wraps.size())];
      for (const auto& piece : w.kids) {
        if (piece.k == gnode::kind::word && piece.text == "X") {
          wrapped.insert(wrapped.end(), toks.begin(), toks.end());
        } else {
          g.expand(piece, {}, rng, wrapped);
        }
      }
      toks = std::move(wrapped);
    }
    if (chance(rng, 0.2)) {
      const std::string_view o = k_openers[pick(rng, std::size(k_openers))];
      std::vector<std::string> pre;
      the_grammar().expand(parse_template(o), {}, rng, pre);
      toks.insert(toks.begin(), pre.begin(), pre.end());
    }
    if (chance(rng, 0.06)) {
      std::vector<std::string> post;
      the_grammar().expand(parse_template(k_closers[pick(rng, std::size(k_closers))]), {}, rng,
                           post);
      toks.insert(toks.end(), post.begin(), post.end());
    }
  }

  lifted_example single(pattern p, int n, std::mt19937_64& rng) const {
    std::vector<std::string> pool = opts.letters;
    const std::size_t k = is_counted(p) ? 1 : static_cast<std::size_t>(n);
    const auto letters = draw_letters(k, pool, rng);
    if (p == pattern::visit && n == 1 && opts.stays > 0 && chance(rng, opts.stays)) {
      auto toks = stay(letters[0], rng);
      add_fillers(toks, tag::imp, rng);
      lifted_example e;
      e.pattern_type = k_stay_type;
      e.props = letters;
      e.utterance = join_tokens(toks, opts.punctuation);
      e.ltl = stay_formula(letters[0]);
      return e;
    }
    if (p == pattern::sequenced_visit && n == 2 && opts.afterthoughts > 0 && !pool.empty() &&
        allowed(pattern::visit, 1) && chance(rng, opts.afterthoughts / 3)) {
      return sequence_or_visit(letters, draw_letters(1, pool, rng)[0], rng);
    }
    if (p == pattern::upper_restricted_avoidance && opts.afterthoughts > 0 &&
        allowed(pattern::visit, 1) && chance(rng, opts.afterthoughts / 2)) {
      return limited_visit(letters[0], n, rng);
    }
    if (p == pattern::sequenced_visit && (n == 2 || n == 3) && opts.revisits > 0 &&
        allowed(p, n + 1) && chance(rng, opts.revisits)) {
      return revisit(letters, rng);
    }
    auto r = afterthought(p, n, letters.size(), rng)
                 ? render(p, n, letters, {tag::aft}, rng)
                 : render(p, n, letters, {tag::imp, tag::neg, tag::decl}, rng);
    if (opts.postposed_clauses > 0 && chance(rng, opts.postposed_clauses)) {
      if (auto moved = postpose_opening_clauses(r.tokens); !moved.empty()) r.tokens = std::move(moved);
    }
    add_fillers(r.tokens, r.t, rng);
    lifted_example e;
    e.pattern_type = std::string(ltl::pattern_name(p));
    e.props = props_of(p, n, letters);
    e.utterance = join_tokens(r.tokens, opts.punctuation);
    e.ltl = lbt_of(p, n, letters);
    return e;
  }

  /// The text of connector `c` with its parts' bodies in place: A is bodies[0], C bodies[2],
  /// B (or its G / W / E form) bodies[1].
  std::vector<std::string> connect(const connector& c,
                                   const std::vector<std::vector<std::string>>& bodies,
                                   std::mt19937_64& rng) const {
    std::vector<std::string> toks;
    for (const auto& piece : parse_template(c.text).kids) {
      if (piece.k == gnode::kind::word && piece.text.size() == 1 &&
          std::string_view("ABCGWE").find(piece.text[0]) != std::string_view::npos) {
        const char which = piece.text[0];
        const std::size_t idx = which == 'A' ? 0 : which == 'C' ? 2 : 1;
        toks.insert(toks.end(), bodies[idx].begin(), bodies[idx].end());
      } else {
        the_grammar().expand(piece, {}, rng, toks);
      }
    }
    return toks;
  }

  /// One of the connectors of need `needs` (and `parts` parts, unless 0), drawn uniformly.
  static const connector& draw_connector(char needs, int parts, std::mt19937_64& rng) {
    std::vector<const connector*> forms;
    for (const auto& f : k_connectors)
      if (f.needs == needs && (parts == 0 || f.parts == parts)) forms.push_back(&f);
    return *forms[pick(rng, forms.size())];
  }

  /// Connector `c`'s text with each of its parts a bare place ("go to a or b").
  std::vector<std::string> say_places(const connector& c, const std::vector<std::string>& places,
                                      std::mt19937_64& rng) const {
    std::vector<std::vector<std::string>> bodies;
    for (const auto& l : places) bodies.push_back({l});
    return connect(c, bodies, rng);
  }

  /// The visit of any one of `places`: F a | F b | ...
  static std::string any_visit(const std::vector<std::string>& places) {
    std::string f;
    for (std::size_t i = places.size(); i-- > 0;) {
      const std::string visit = lbt_of(pattern::visit, 1, {places[i]});
      f = f.empty() ? visit : "| " + visit + " " + f;
    }
    return f;
  }

  /// The words of a visit of `place` after which the robot stays there ("go to a and stay
  /// there") and its formula, F G a.
  std::vector<std::string> stay(const std::string& place, std::mt19937_64& rng) const {
    std::vector<std::string> toks;
    const std::vector<std::string> letters = {place};
    the_grammar().expand(parse_template(k_stay_forms[pick(rng, std::size(k_stay_forms))]),
                         {letters, 0, opts.punctuation}, rng, toks);
    return toks;
  }
  static std::string stay_formula(const std::string& place) { return "F G " + place; }

  /// A sequence of `letters` in order that then comes back to one of its places before the
  /// last ("go to a , then b , then come back to a": F & a F & b F a; "... , then c , and
  /// finally return to b"), its pattern type "sequenced_visit". The sequence is said in one of
  /// its imperative forms, the return as a step of its own.
  lifted_example revisit(const std::vector<std::string>& letters, std::mt19937_64& rng) const {
    const std::size_t back = letters.size() == 2 || chance(rng, 0.7) ? 0 : 1;
    const std::vector<std::string> returned = {letters[back]};
    auto toks = render(pattern::sequenced_visit, static_cast<int>(letters.size()), letters,
                       {tag::imp}, rng)
                    .tokens;
    the_grammar().expand(parse_template(k_return_forms[pick(rng, std::size(k_return_forms))]),
                         {returned, 0, opts.punctuation}, rng, toks);
    add_fillers(toks, tag::imp, rng);
    std::vector<std::string> steps = letters;
    steps.push_back(letters[back]);
    lifted_example e;
    e.pattern_type = std::string(ltl::pattern_name(pattern::sequenced_visit));
    e.props = steps;
    e.utterance = join_tokens(toks, opts.punctuation);
    e.ltl = lbt_of(pattern::sequenced_visit, static_cast<int>(steps.size()), steps);
    return e;
  }

  /// A sequence of two places or, said after it, a visit of `other` ("go to a and then b , or
  /// go to c": | F & a F b F c), or the visit first ("go to c , or else go to a and then b");
  /// drawn with synth_options::afterthoughts. Before, a choice said after a sequence was only
  /// drawn as a rare composition, and "a and then b , or c" was read as a choice of the last
  /// step (F & a F | b c).
  lifted_example sequence_or_visit(const std::vector<std::string>& steps, const std::string& other,
                                   std::mt19937_64& rng) const {
    const auto& g = the_grammar();
    const std::vector<std::string> alone = {other};
    auto sequence = render(pattern::sequenced_visit, 2, steps, {tag::imp}, rng).tokens;
    std::vector<std::string> visit;
    g.expand(parse_template("<go> $1"), {alone, 0, opts.punctuation}, rng, visit);
    const bool visit_last = chance(rng, 0.7);
    std::vector<std::string> toks;
    if (chance(rng, 0.3)) toks.push_back("either");
    const auto& first = visit_last ? sequence : visit;
    const auto& second = visit_last ? visit : sequence;
    toks.insert(toks.end(), first.begin(), first.end());
    g.expand(parse_template(", or (else|alternatively|instead)?"), {}, rng, toks);
    toks.insert(toks.end(), second.begin(), second.end());
    if (visit_last && chance(rng, 0.3)) toks.push_back("instead");
    add_fillers(toks, tag::imp, rng);
    const std::string seq = lbt_of(pattern::sequenced_visit, 2, steps);
    const std::string one = lbt_of(pattern::visit, 1, alone);
    lifted_example e;
    const std::string seq_name(ltl::pattern_name(pattern::sequenced_visit));
    const std::string visit_name(ltl::pattern_name(pattern::visit));
    e.pattern_type = visit_last ? seq_name + "+" + visit_name : visit_name + "+" + seq_name;
    e.props = visit_last ? std::vector<std::string>{steps[0], steps[1], other}
                         : std::vector<std::string>{other, steps[0], steps[1]};
    e.utterance = join_tokens(toks, opts.punctuation);
    e.ltl = visit_last ? "| " + seq + " " + one : "| " + one + " " + seq;
    return e;
  }

  /// A visit of `place` with a limit said after it ("visit a , but at most twice"): the visit
  /// and the upper bound, & F a and the bound, as the composition "A , but E" reads it (drawn
  /// with synth_options::afterthoughts, beside the permission forms that ask for no visit:
  /// "you may visit a , but at most twice").
  lifted_example limited_visit(const std::string& place, int n, std::mt19937_64& rng) const {
    const pattern limit = pattern::upper_restricted_avoidance;
    const std::vector<std::string> letters = {place};
    std::vector<std::string> toks;
    the_grammar().expand(parse_template("<cv> $1 , (but|and)"), {letters, 0, opts.punctuation},
                         rng, toks);
    const auto bound = render(limit, n, letters, {tag::ell}, rng).tokens;
    toks.insert(toks.end(), bound.begin(), bound.end());
    add_fillers(toks, tag::imp, rng);
    lifted_example e;
    e.pattern_type = std::string(ltl::pattern_name(pattern::visit)) + "+" +
                     std::string(ltl::pattern_name(limit));
    e.props = letters;
    e.utterance = join_tokens(toks, opts.punctuation);
    e.ltl = "& " + lbt_of(pattern::visit, 1, letters) + " " + lbt_of(limit, n, letters);
    return e;
  }

  /// The formula of a sequence of three places with a choice for a step, connector `c` ('S'):
  /// F & | a b F c when it chooses first (op 's'), F & a F | b c when last.
  static std::string choice_sequence(const connector& c, const std::vector<std::string>& l) {
    return c.op == 's' ? "F & | " + l[0] + " " + l[1] + " F " + l[2]
                       : "F & " + l[0] + " F | " + l[1] + " " + l[2];
  }

  /// The last step of a sequence of two places ('Q'), a counted visit or (a share `stays` of
  /// them) a stay: its words ("b twice", "visit b at least three times", "go to b and stay
  /// there"), its formula (the count of `place` from the moment of the step before, or F G b)
  /// and the composition's type name. A bare count is exact, as everywhere in the grammar. None
  /// when the options allow no count of two or more (or not the sequence of two places).
  struct last_step_text {
    std::vector<std::string> body;
    std::string formula, type_name;
  };
  std::optional<last_step_text> last_step(const std::string& place, std::mt19937_64& rng) const {
    if (opts.stays > 0 && chance(rng, opts.stays)) {
      if (!allowed(pattern::sequenced_visit, 2)) return std::nullopt;
      return last_step_text{stay(place, rng), stay_formula(place),
                            std::string(ltl::pattern_name(pattern::sequenced_visit)) + "+" +
                                std::string(k_stay_type)};
    }
    const pattern p = chance(rng, 0.6) ? pattern::exact_restricted_avoidance
                                       : pattern::lower_restricted_avoidance;
    const int n = draw_n(p, rng, 0);
    if (n < 2 || !allowed(p, n) || !allowed(pattern::sequenced_visit, 2)) return std::nullopt;
    const auto& g = the_grammar();
    last_step_text out;
    const std::vector<std::string> letters = {place};
    if (chance(rng, 0.5)) {
      out.body = render(p, n, letters, {tag::imp}, rng).tokens;
    } else {
      // "b twice" / "go to b at least three times"
      if (chance(rng, 0.4)) g.expand(parse_template("<go>"), {}, rng, out.body);
      out.body.push_back(place);
      std::vector<std::string> phrase;
      if (p == pattern::exact_restricted_avoidance && chance(rng, 0.5)) {
        const auto forms = times_forms(n);
        g.expand(parse_template(forms[pick(rng, forms.size())]), {}, rng, phrase);
      } else {
        phrase = render(p, n, letters, {tag::ell}, rng).tokens;
      }
      out.body.insert(out.body.end(), phrase.begin(), phrase.end());
    }
    out.formula = lbt_of(p, n, letters);
    out.type_name = std::string(ltl::pattern_name(pattern::sequenced_visit)) + "+" +
                    std::string(ltl::pattern_name(p));
    return out;
  }

  /// A choice between `parts` places, connector `c` ('P'): "go to a or b" is F a | F b; or a
  /// sequence of three places with a choice for a step ('S'): "go to either a or b , then go
  /// to c" is F & | a b F c. None when the options do not allow a visit of one place (nor,
  /// for a sequence, a sequenced visit of two) or lack the letters.
  std::optional<lifted_example> choice_of_places(const connector& c, int parts,
                                                 std::mt19937_64& rng) const {
    if (!allowed(pattern::visit, 1)) return std::nullopt;
    if (c.needs == 'S' && !allowed(pattern::sequenced_visit, 2)) return std::nullopt;
    std::vector<std::string> pool = opts.letters;
    if (pool.size() < static_cast<std::size_t>(parts)) return std::nullopt;
    const auto letters = draw_letters(static_cast<std::size_t>(parts), pool, rng);
    const auto toks = say_places(c, letters, rng);
    lifted_example e;
    e.props = letters;
    const std::string visit_name(ltl::pattern_name(pattern::visit));
    if (c.needs == 'S') {
      e.ltl = choice_sequence(c, letters);
      e.pattern_type = std::string(ltl::pattern_name(pattern::sequenced_visit)) + "+" + visit_name;
      e.utterance = join_tokens(toks, opts.punctuation);
      return e;
    }
    e.ltl = any_visit(letters);
    for (int i = 0; i < parts; ++i) e.pattern_type += (i > 0 ? "+" : "") + visit_name;
    e.utterance = join_tokens(toks, opts.punctuation);
    return e;
  }

  lifted_example composition(int parts, std::mt19937_64& rng) const {
    const auto& g = the_grammar();
    // Pick a connector, then patterns that fit it.
    std::vector<const connector*> conns;
    for (const auto& c : k_connectors) {
      if (c.needs == 'S' && opts.choice_parts <= 0) continue;  // (the draws of before)
      if (c.needs == 'Q' && opts.counted_steps <= 0) continue;
      if (c.parts == parts) conns.push_back(&c);
    }
    int conn_total = 0;
    for (const auto* c : conns) conn_total += connector_weight(*c);
    for (int attempt = 0; attempt < 100; ++attempt) {
      const connector* cp = conns.back();
      for (int r = static_cast<int>(pick(rng, static_cast<std::size_t>(conn_total)));
           const auto* x : conns) {
        if ((r -= connector_weight(*x)) < 0) {
          cp = x;
          break;
        }
      }
      const connector& c = *cp;
      if (c.needs == 'P' || c.needs == 'S') {
        if (auto e = choice_of_places(c, parts, rng)) return *std::move(e);
        continue;
      }
      if (c.needs == 'Q') {
        if (!chance(rng, opts.counted_steps)) continue;
        std::vector<std::string> pool = opts.letters;
        if (pool.size() < 2) continue;
        const auto letters = draw_letters(2, pool, rng);
        auto step = last_step(letters[1], rng);
        if (!step) continue;
        lifted_example e;
        e.props = letters;
        e.ltl = "F & " + letters[0] + " " + step->formula;
        e.pattern_type = step->type_name;
        e.utterance = join_tokens(connect(c, {{letters[0]}, step->body}, rng), opts.punctuation);
        return e;
      }
      std::vector<pattern> chosen;
      std::vector<pattern> candidates = patterns;
      for (int i = 0; i < parts && !candidates.empty(); ++i) {
        const bool last = i + 1 == parts;
        std::vector<pattern> ok;
        for (pattern p : candidates) {
          if (last && c.b_restrictive && !is_restrictive(p)) continue;
          if (last && c.needs == 'G' && g.eligible(p, 1, {tag::ger}).empty()) continue;
          if (last && c.needs == 'W' && g.eligible(p, 1, {tag::wout}).empty()) continue;
          if (last && c.needs == 'E' && g.eligible(p, 1, {tag::ell}).empty()) continue;
          // the count of a place the first part visits ("go to a , but at most twice")
          if (i == 0 && c.needs == 'E' && p != pattern::visit && !is_counted(p)) continue;
          ok.push_back(p);
        }
        if (ok.empty()) break;
        int total = 0;
        for (pattern q : ok) total += composition_weight(q);
        pattern p = ok.back();
        for (int r = static_cast<int>(pick(rng, static_cast<std::size_t>(total))); pattern q : ok) {
          if ((r -= composition_weight(q)) < 0) {
            p = q;
            break;
          }
        }
        chosen.push_back(p);
        candidates.erase(std::find(candidates.begin(), candidates.end(), p));
      }
      if (static_cast<int>(chosen.size()) != parts) continue;
      // "A while avoiding B" / "A without going to B": the avoidance lasts as long as A does.
      // A visit ends when its place is reached, so "go to a while avoiding b" is !b U a, as
      // the human data reads it (a past avoidance, hence only where that may be produced);
      // an endless A (patrolling, reactions) keeps G !b; a finite sequence or count would
      // leave it unclear which step the avoidance belongs to, so it is not drawn.
      const bool avoids_while = (c.needs == 'G' || c.needs == 'W') &&
                                chosen.back() == pattern::global_avoidance;
      const bool until_reading = avoids_while && chosen.front() == pattern::visit;
      if (until_reading && !allowed(pattern::past_avoidance, 2)) continue;
      if (avoids_while && ends_when_done(chosen.front())) continue;
      std::vector<std::string> pool = opts.letters;
      std::vector<std::vector<std::string>> bodies;
      std::vector<std::string> formulas, type_names, props;
      std::vector<std::vector<std::string>> part_letters;
      bool failed = false;
      for (int i = 0; i < parts; ++i) {
        const pattern p = chosen[static_cast<std::size_t>(i)];
        const bool last = i + 1 == parts;
        // a part of a conjunction in its own words, which may then take another shape: a
        // choice, a sequence with a counted or a choice step, a stay
        const bool reshapable =
            c.op == '&' && c.needs != 'E' && !(last && c.needs) && !avoids_while;
        // a visit said as a choice between two or three places ("go to a or b , but never go
        // to c"), in a conjunction of parts said in the imperative
        const bool as_choice = reshapable && p == pattern::visit && opts.choice_parts > 0 &&
                               allowed(pattern::visit, 1) && chance(rng, opts.choice_parts);
        // a sequence of two places with a counted last step ("go to a , then b twice , and
        // always avoid c")
        const bool as_counted = reshapable && !as_choice && p == pattern::sequenced_visit &&
                                opts.counted_steps > 0 && chance(rng, opts.counted_steps);
        // a sequence of three places with a choice for a step ("go to a or b , then c , and
        // never go to d")
        const bool as_choice_step = reshapable && !as_choice && !as_counted &&
                                    p == pattern::sequenced_visit && opts.choice_parts > 0 &&
                                    allowed(pattern::visit, 1) && chance(rng, opts.choice_parts);
        const int n = as_choice        ? (chance(rng, 0.75) ? 2 : 3)
                      : as_counted     ? 2
                      : as_choice_step ? 3
                                       : draw_part_n(p, rng);
        // a visit of one place after which the robot stays there ("go to a and stay there ,
        // but never go to b")
        const bool as_stay = reshapable && !as_choice && p == pattern::visit && n == 1 &&
                             opts.stays > 0 && chance(rng, opts.stays);
        const std::size_t k = is_counted(p) ? 1 : static_cast<std::size_t>(n);
        if (n < 0 || pool.size() < k) {
          failed = true;
          break;
        }
        auto letters = draw_letters(k, pool, rng);
        // a later part may be about a place an earlier part names ("go to a , and whenever
        // you visit a , go to b right after"), or only about such places ("go to a then b ,
        // and once you have visited a , never go to b after that")
        // (never the place an avoidance forbids: "go to a and never go to a" says nothing)
        if (i > 0 && !props.empty() && p != pattern::global_avoidance) {
          if (k >= 2 && props.size() >= k && chance(rng, opts.reused_places)) {
            std::vector<std::string> earlier = props;
            std::shuffle(earlier.begin(), earlier.end(), rng);
            std::copy_n(earlier.begin(), k, letters.begin());
          } else if (chance(rng, 0.3)) {
            letters[pick(rng, letters.size())] = props[pick(rng, props.size())];
          }
        }
        // a count said without its place counts visits to the first part's one place
        if (last && c.needs == 'E') {
          if (part_letters.front().size() != 1 || letters.size() != 1) {
            failed = true;
            break;
          }
          letters = part_letters.front();
        }
        std::vector<std::string> body;
        std::string formula;
        if (as_counted) {
          auto step = last_step(letters[1], rng);
          if (!step) {
            failed = true;
            break;
          }
          body = connect(draw_connector('Q', 2, rng), {{letters[0]}, step->body}, rng);
          formula = "F & " + letters[0] + " " + step->formula;
          type_names.push_back(std::move(step->type_name));
        } else if (as_stay) {
          body = stay(letters[0], rng);
          formula = stay_formula(letters[0]);
          type_names.emplace_back(k_stay_type);
        } else if (as_choice_step) {
          const connector& f = draw_connector('S', 3, rng);
          body = say_places(f, letters, rng);
          formula = choice_sequence(f, letters);
          type_names.push_back(std::string(ltl::pattern_name(pattern::sequenced_visit)) + "+" +
                               std::string(ltl::pattern_name(pattern::visit)));
        } else if (as_choice) {
          body = say_places(draw_connector('P', static_cast<int>(k), rng), letters, rng);
        } else {
          // the last part in the form its connector needs
          const char needs = last ? c.needs : 0;
          body = needs == 'G'   ? render(p, n, letters, {tag::ger}, rng).tokens
                 : needs == 'W' ? render(p, n, letters, {tag::wout}, rng).tokens
                 : needs == 'E' ? render(p, n, letters, {tag::ell}, rng).tokens
                 : afterthought(p, n, letters.size(), rng)
                     ? render(p, n, letters, {tag::aft}, rng).tokens
                     : render(p, n, letters, {tag::imp, tag::neg, tag::decl}, rng).tokens;
        }
        bodies.push_back(std::move(body));
        part_letters.push_back(letters);
        if (!as_counted && !as_choice_step && !as_stay) {
          formula = as_choice ? any_visit(letters) : lbt_of(p, n, letters);
          type_names.emplace_back(ltl::pattern_name(p));
        }
        formulas.push_back(std::move(formula));
        for (const auto& q : props_of(p, n, letters))
          if (std::find(props.begin(), props.end(), q) == props.end()) props.push_back(q);
      }
      if (failed) continue;
      std::vector<std::string> toks = connect(c, bodies, rng);
      if (opts.fillers && chance(rng, 0.15)) {
        std::vector<std::string> pre;
        g.expand(parse_template(k_openers[pick(rng, std::size(k_openers))]), {}, rng, pre);
        toks.insert(toks.begin(), pre.begin(), pre.end());
      }
      lifted_example e;
      for (std::size_t i = 0; i < type_names.size(); ++i) {
        if (i > 0) e.pattern_type += '+';
        e.pattern_type += type_names[i];
      }
      e.props = std::move(props);
      e.utterance = join_tokens(toks, opts.punctuation);
      const std::string op(1, c.op == '|' ? '|' : '&');
      if (until_reading) {
        // one goal: the past avoidance !b U a of each avoided place ("go to a while avoiding
        // b and c" is & U ! b a U ! c a), as many as the avoidance names (at most three)
        const auto& avoided = part_letters[1];
        if (part_letters[0].size() != 1 || avoided.empty() || avoided.size() > 3) continue;
        const std::string& goal = part_letters[0][0];
        const std::string name(ltl::pattern_name(pattern::past_avoidance));
        e.props.clear();
        e.ltl.clear();
        e.pattern_type.clear();
        for (std::size_t j = avoided.size(); j-- > 0;) {
          const std::string one = lbt_of(pattern::past_avoidance, 2, {avoided[j], goal});
          e.ltl = e.ltl.empty() ? one : "& " + one + " " + e.ltl;
          e.pattern_type = e.pattern_type.empty() ? name : name + "+" + e.pattern_type;
        }
        e.props = avoided;
        e.props.push_back(goal);
      } else if (parts == 2) {
        e.ltl = op + " " + formulas[0] + " " + formulas[1];
      } else if (c.op == 'm') {
        e.ltl = "& " + formulas[0] + " | " + formulas[1] + " " + formulas[2];
      } else {
        e.ltl = op + " " + formulas[0] + " " + op + " " + formulas[1] + " " + formulas[2];
      }
      return e;
    }
    throw std::invalid_argument("synthetic: the options leave no composition to generate");
  }
};

void exclude_held_out(synth_options& opts, const held_out& h) {
  opts.exclude_pattern_n.insert(h.pattern_n.begin(), h.pattern_n.end());
  opts.exclude_types.insert(h.pattern_types.begin(), h.pattern_types.end());
}

synthesizer::synthesizer(synth_options options) : impl_(std::make_unique<impl>()) {
  (void)the_grammar();  // parse the grammar (and check its rule references) up front
  impl_->opts = std::move(options);
  auto& o = impl_->opts;
  if (o.letters.empty()) throw std::invalid_argument("synthetic: no placeholder letters");
  if (o.max_props < 1 || o.min_props < 1 || o.min_props > o.max_props) {
    throw std::invalid_argument("synthetic: bad props range");
  }
  if (o.max_count < 1) throw std::invalid_argument("synthetic: max_count must be >= 1");
  if (o.composition_rate < 0 || o.composition_rate > 1) {
    throw std::invalid_argument("synthetic: composition_rate must lie in [0, 1]");
  }
  if (!(o.reused_places >= 0 && o.reused_places <= 1))
    throw std::invalid_argument("synthetic: reused_places must lie in [0, 1]");
  if (!(o.postposed_clauses >= 0 && o.postposed_clauses <= 1))
    throw std::invalid_argument("synthetic: postposed_clauses must lie in [0, 1]");
  if (!(o.choice_parts >= 0 && o.choice_parts <= 1))
    throw std::invalid_argument("synthetic: choice_parts must lie in [0, 1]");
  if (!(o.counted_steps >= 0 && o.counted_steps <= 1))
    throw std::invalid_argument("synthetic: counted_steps must lie in [0, 1]");
  if (!(o.stays >= 0 && o.stays <= 1))
    throw std::invalid_argument("synthetic: stays must lie in [0, 1]");
  if (!(o.revisits >= 0 && o.revisits <= 1))
    throw std::invalid_argument("synthetic: revisits must lie in [0, 1]");
  if (!(o.afterthoughts >= 0 && o.afterthoughts <= 1))
    throw std::invalid_argument("synthetic: afterthoughts must lie in [0, 1]");
  if (o.max_parts < 2 || o.max_parts > 3) o.max_parts = std::clamp(o.max_parts, 2, 3);
  for (const auto& [type, n] : o.exclude_pattern_n) {
    const auto p = ltl::pattern_from_name(type);
    if (!p) throw std::invalid_argument("synthetic: unknown pattern type " + type);
    if (ltl::check_arguments(*p, is_counted(*p) ? 1 : static_cast<std::size_t>(n), n)) continue;
    impl_->excluded_formulas.insert(impl::canonical_lbt(*p, n));
  }
  for (const auto& t : o.exclude_types) {
    if (!ltl::pattern_from_name(t)) throw std::invalid_argument("synthetic: unknown pattern type " + t);
  }
  for (const auto& t : o.only_types) {
    if (!ltl::pattern_from_name(t)) throw std::invalid_argument("synthetic: unknown pattern type " + t);
  }
  std::set<std::string> dedup(o.letters.begin(), o.letters.end());
  if (dedup.size() != o.letters.size()) throw std::invalid_argument("synthetic: repeated letters");
  for (pattern p : ltl::all_patterns()) {
    if (!ltl::in_paper_dataset(p)) continue;
    bool any_n = false;
    for (int n = impl_->min_k(p); n <= impl_->max_k(p); ++n) {
      if (!impl_->compute_allowed(p, n)) continue;
      if (!is_counted(p) && static_cast<std::size_t>(n) > o.letters.size()) continue;
      impl_->allowed_set.insert({p, n});
      impl_->pairs.push_back({p, n});
      any_n = true;
    }
    if (any_n) impl_->patterns.push_back(p);
  }
  if (impl_->pairs.empty()) throw std::invalid_argument("synthetic: the options exclude everything");
}

synthesizer::~synthesizer() = default;
synthesizer::synthesizer(synthesizer&&) noexcept = default;
synthesizer& synthesizer::operator=(synthesizer&&) noexcept = default;

const synth_options& synthesizer::options() const noexcept { return impl_->opts; }

bool synthesizer::allowed(ltl::pattern p, int n) const { return impl_->allowed(p, n); }

std::vector<std::pair<ltl::pattern, int>> synthesizer::allowed_pairs() const {
  return impl_->pairs;
}

lifted_example synthesizer::sample_pattern(ltl::pattern p, int n, std::mt19937_64& rng) const {
  if (!impl_->allowed(p, n)) {
    throw std::invalid_argument("synthetic: (" + std::string(ltl::pattern_name(p)) + ", " +
                                std::to_string(n) + ") is not allowed");
  }
  return impl_->single(p, n, rng);
}

lifted_example synthesizer::sample_composition(int parts, std::mt19937_64& rng) const {
  if (parts < 2 || parts > 3) throw std::invalid_argument("synthetic: 2 or 3 parts");
  return impl_->composition(parts, rng);
}

lifted_example synthesizer::sample(std::mt19937_64& rng) const {
  const auto& o = impl_->opts;
  if (o.composition_rate > 0 && impl_->patterns.size() >= 2 && chance(rng, o.composition_rate)) {
    const int parts =
        (o.max_parts >= 3 && impl_->patterns.size() >= 3 && chance(rng, 0.25)) ? 3 : 2;
    return impl_->composition(parts, rng);
  }
  // Pattern first (uniform), then n among the allowed ones.
  const pattern p = impl_->patterns[pick(rng, impl_->patterns.size())];
  const int n = impl_->draw_n(p, rng, o.max_props);
  return impl_->single(p, n, rng);
}

std::vector<lifted_example> synthesizer::generate(std::size_t count, std::uint64_t seed) const {
  std::mt19937_64 rng(seed);
  std::vector<lifted_example> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) out.push_back(sample(rng));
  return out;
}

surface_count synthesizer::count_surface_forms(ltl::pattern p, int n, std::size_t samples,
                                               std::uint64_t seed) const {
  const auto& g = the_grammar();
  surface_count sc;
  std::vector<std::string> letters;
  const std::size_t k = is_counted(p) ? 1 : static_cast<std::size_t>(n);
  for (std::size_t i = 0; i < k; ++i) letters.push_back(ltl::placeholder(i));
  const int kk = is_counted(p) ? n : static_cast<int>(k);
  const double n_openers = static_cast<double>(std::size(k_openers));
  const double n_closers = static_cast<double>(std::size(k_closers));
  for (const auto* f : g.eligible(p, kk, {tag::imp, tag::neg, tag::decl})) {
    double c = g.count(f->tree, {letters, n, impl_->opts.punctuation});
    if (impl_->opts.fillers) {
      double wraps = 1;
      for (const auto& w : g.wrappers(f->spec.t)) wraps += g.count(w, {});
      c *= wraps * (1 + n_openers) * (1 + n_closers);
    }
    sc.derivations += c;
  }
  std::mt19937_64 rng(seed);
  std::unordered_set<std::string> seen;
  synth_options o = impl_->opts;
  o.letters = letters;
  o.letters_in_order = true;
  impl sub;
  sub.opts = o;
  sub.allowed_set = impl_->allowed_set;
  for (std::size_t i = 0; i < samples; ++i) seen.insert(sub.single(p, n, rng).utterance);
  sc.distinct_sampled = seen.size();
  sc.samples = samples;
  return sc;
}

}  // namespace lang2ltl::data
