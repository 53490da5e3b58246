// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/reg.hh"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "lang2ltl/data/grounded.hh"

namespace lang2ltl::nlp::reg {

namespace {

constexpr std::string_view k_colors[] = {
    "red", "orange", "yellow", "green", "blue", "purple", "violet", "pink", "brown", "black",
    "white", "grey", "gray", "silver", "beige", "tan", "navy", "cyan", "magenta", "maroon",
    "teal", "turquoise", "golden", "gold", "ivory", "cream", "lavender", "olive", "crimson"};
constexpr std::string_view k_materials[] = {
    "wood", "wooden", "metal", "metallic", "steel", "glass", "plastic", "stone", "brick",
    "concrete", "leather", "fabric", "marble", "iron", "aluminum", "aluminium", "granite",
    "ceramic", "wool", "woolen", "cotton", "velvet", "oak", "pine", "bamboo", "wicker", "copper",
    "brass", "chrome", "tile", "rattan", "cardboard", "paper", "rubber"};
constexpr std::string_view k_stop[] = {
    "the", "an", "on", "in", "at", "with", "of", "named", "called", "selling", "sells", "serving",
    "serves", "made", "to", "near", "by", "for", "and", "or", "that", "which", "is", "are",
    "its", "it", "this", "one", "some", "any", "&", "@", "-", "/", "s", "st", "from", "has",
    "have", "where", "known", "as", "there", "located", "place"};
// OpenStreetMap tags whose values describe a landmark (other tags are bookkeeping).
constexpr std::string_view k_osm_descriptive[] = {
    "amenity", "shop", "tourism", "leisure", "cuisine", "addr:street", "brand", "name:en",
    "short_name", "alt_name", "official_name", "religion", "denomination", "highway", "railway",
    "public_transport", "historic", "sport", "office", "craft", "place", "building", "operator",
    "bus", "healthcare", "man_made", "natural", "landuse", "power", "memorial"};
constexpr std::string_view k_osm_markers[] = {"amenity", "shop", "tourism", "leisure", "highway",
                                              "building", "railway", "public_transport", "place",
                                              "historic", "office", "addr:street", "source"};

/// The least anchor (best single-word match, see grounder::anchor) of a grounded expression.
/// Naming matches reach 0.6 and more (synonyms 0.9, a hypernym 0.7, "bookcase" ~ "bookshelf"
/// by their shared first part 0.6); related words that name other things stay below
/// ("refrigerator" ~ "kitchen" by vectors 0.53, dropped anyway between WordNet-unrelated words).
constexpr double k_min_anchor = 0.55;

/// How much worse than its own best landmark a part of a joined expression may fit the whole's
/// landmark (cross_check's joining of side-by-side expressions).
constexpr double k_part_slack = 0.1;

// Words of the task itself, not of places, that the tagger may take for an expression: nouns of
// time, order and counting, and their usual modifiers ("the very next time step", "any order").
constexpr std::string_view k_task_words[] = {
    "way", "order", "sequence", "time", "times", "moment", "instant", "future", "end", "rest",
    "beginning", "step", "turn", "cost", "costs", "task", "mission", "location", "locations",
    "landmark", "landmarks", "places", "point", "points", "predecessor", "successor", "minimum",
    "maximum", "chance", "visit", "visits", "path", "route", "trip", "journey", "number", "ones",
    "other", "others", "occasion", "occasions", "round", "rounds", "loop", "cycle", "list",
    "next", "previous", "following", "same", "very", "first", "second", "third", "fourth",
    "fifth", "last", "final", "specific", "exact", "strict", "required", "entire", "whole",
    "single", "all", "every", "each", "both", "either", "no", "more", "fewer", "less", "few",
    "many", "two", "three", "four", "five", "infinite", "finite", "arbitrary", "remaining"};

template <std::size_t N>
bool in(const std::string_view (&list)[N], std::string_view w) {
  return std::find(std::begin(list), std::end(list), w) != std::end(list);
}

bool is_word_char(unsigned char c) { return std::isalnum(c) || c >= 0x80; }

/// Lower-case words: runs of letters, digits and non-ASCII bytes; apostrophes are dropped
/// inside words ("Dunkin'" -> dunkin, "McDonald's" -> mcdonalds); everything else splits.
std::vector<std::string> words_of(std::string_view text) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 0; i < text.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(text[i]);
    if (is_word_char(c)) {
      cur += static_cast<char>(std::tolower(c));
    } else if (c == '\'' && !cur.empty()) {
      continue;
    } else if (!cur.empty()) {
      out.push_back(std::move(cur));
      cur.clear();
    }
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  return out;
}

std::string lower_copy(std::string_view text) {
  std::string s(text);
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string normalized(std::string_view text) {
  auto ws = words_of(text);
  std::size_t from = 0;
  if (!ws.empty() && (ws[0] == "the" || ws[0] == "a" || ws[0] == "an")) from = 1;
  std::string s;
  for (std::size_t k = from; k < ws.size(); ++k) {
    if (!s.empty()) s += ' ';
    s += ws[k];
  }
  return s;
}

std::vector<std::uint32_t> trigrams(std::string_view w) {
  std::vector<std::uint32_t> g;
  std::string b = "^" + std::string(w) + "$";
  for (std::size_t k = 0; k + 3 <= b.size(); ++k)
    g.push_back(static_cast<std::uint32_t>(static_cast<unsigned char>(b[k])) << 16 |
                static_cast<std::uint32_t>(static_cast<unsigned char>(b[k + 1])) << 8 |
                static_cast<unsigned char>(b[k + 2]));
  std::sort(g.begin(), g.end());
  g.erase(std::unique(g.begin(), g.end()), g.end());
  return g;
}

/// Whether two sorted ranges share an element (one merge pass; word_info keeps its sets
/// sorted for it).
template <class A, class B>
bool meet(const A& a, const B& b) {
  auto x = a.begin();
  auto y = b.begin();
  while (x != a.end() && y != b.end()) {
    if (*x < *y) ++x;
    else if (*y < *x) ++y;
    else return true;
  }
  return false;
}

/// The dot product of two vectors of one size, in eight interleaved partial sums (element k
/// goes to sum k mod 8) added at the end: independent sums the compiler can keep in vector
/// registers, where one running sum is a chain of dependent additions.
float dot(const std::vector<float>& a, const std::vector<float>& b) {
  constexpr std::size_t lanes = 8;
  float part[lanes] = {};
  std::size_t k = 0;
  for (; k + lanes <= a.size(); k += lanes)
    for (std::size_t q = 0; q < lanes; ++q) part[q] += a[k + q] * b[k + q];
  float c = 0;
  for (std::size_t q = 0; q < lanes; ++q) c += part[q];
  for (; k < a.size(); ++k) c += a[k] * b[k];
  return c;
}

template <class T>
void sort_unique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

enum word_class_kind : std::uint8_t { plain = 0, colour = 1, material = 2 };

struct word_info {
  std::string text;
  std::vector<int> lemmas;
  std::vector<std::uint32_t> senses, hypers;
  std::vector<std::uint32_t> primary;  ///< the first (most frequent) senses of each lemma
  std::vector<int> derived;
  std::vector<std::string> forms;  ///< base forms (for lexicon-free lemma matching)
  int vec = -1;
  std::vector<float> v;  ///< the unit vector as floats (empty when none)
  std::vector<std::uint32_t> grams;
  std::uint8_t kind = plain;
  /// Under a negation in the expression ("the hallway without paintings", "with no door"):
  /// evidence against the landmarks it matches, none for them.
  bool negated = false;
  /// A word of a street of the map after "on", "at" or "along" ("the restaurant on Kinross
  /// Avenue"): it says where the landmark is, so it matches streets, not names ("Kinross
  /// Building North").
  bool on_street = false;
};

std::string canonical_colour(std::string_view w) {
  if (w == "gray") return "grey";
  if (w == "golden") return "gold";
  return std::string(w);
}

// Words that tie a description to its head ("the chair that is not blue", "the table in the
// atrium", "the office with the wooden door").
constexpr std::string_view k_joint_words[] = {
    "in", "at", "on", "with", "without", "near", "by", "inside", "next", "to", "beside", "that",
    "which", "is", "are", "not", "no", "has", "have", "made", "of", "decorated", "located",
    "painted"};

/// True when every word of `text` is a stop word or a word of the task (k_task_words).
bool is_task_phrase(std::string_view text) {
  for (const auto& w : words_of(text))
    if (w != "a" && !in(k_stop, w) && !in(k_task_words, w)) return false;
  return true;
}

}  // namespace

struct grounder::index {
  struct lm_word {
    std::uint32_t vocab;
    std::uint8_t field;  ///< 0 name, 1 type, 2 attribute, 3 part of a compound
  };
  struct entry {
    std::string key, proposition;
    std::vector<std::string> names;
    std::vector<std::string> normalized_names;
    std::vector<std::vector<std::string>> name_tokens;  ///< lower-case rer tokens of each name
    std::vector<lm_word> words;
    std::vector<std::uint32_t> street_words;  ///< the words of its addr:street
    std::vector<std::string> colours, materials, cuisines;
    std::size_t num_name_words = 0;
  };
  resources res;
  grounder_options options;
  std::vector<entry> entries;
  std::vector<word_info> vocab;
  std::unordered_map<std::string, std::uint32_t> vocab_ids;
  std::vector<std::string> cuisine_words;  ///< the cuisine words of the map, but kinds of place
  std::vector<std::string> streets;        ///< normalized addr:street values
  /// The map's words as `knows` matches them: spellings and base forms, WordNet senses (all and
  /// frequent), lemmas and derivations.
  struct {
    std::unordered_set<std::string> forms;
    std::unordered_set<std::uint32_t> senses, primary;
    std::unordered_set<int> lemmas, derived;
  } known;
  std::vector<std::string> warnings;
  std::vector<float> scratch;

  word_info make_info(std::string_view w) const {
    word_info x;
    x.text = std::string(w);
    if (in(k_colors, w)) x.kind = colour;
    else if (in(k_materials, w)) x.kind = material;
    if (res.lex && !res.lex->empty()) {
      x.forms = res.lex->base_forms(w);
      x.lemmas = res.lex->lemma_ids(w);
      for (int id : x.lemmas) {
        auto ss = res.lex->senses(id);
        for (std::size_t k = 0; k < ss.size(); ++k) {
          x.senses.push_back(ss[k]);
          if (k < 3) x.primary.push_back(ss[k]);
        }
        for (auto s : res.lex->hypernyms(id)) x.hypers.push_back(s);
        for (auto d : res.lex->derived(id)) x.derived.push_back(static_cast<int>(d));
      }
      for (const auto& f : x.forms)
        for (const auto& d : res.lex->rule_derivations(f))
          if (int id = res.lex->id_of(d); id >= 0) x.derived.push_back(id);
    } else {
      x.forms.push_back(x.text);
      if (w.size() > 3 && w.back() == 's') x.forms.emplace_back(w.substr(0, w.size() - 1));
    }
    if (res.vectors && !res.vectors->empty()) {
      x.vec = res.vectors->find(w);
      if (x.vec < 0 && x.forms.size() > 1) x.vec = res.vectors->find(x.forms[1]);
      if (x.vec >= 0) {
        x.v.resize(res.vectors->dim());
        res.vectors->vector(x.vec, x.v);
      }
    }
    x.grams = trigrams(w);
    // the sets `meet` intersects, sorted (forms[1] above was the last use of their order)
    sort_unique(x.forms);
    sort_unique(x.lemmas);
    sort_unique(x.senses);
    sort_unique(x.hypers);
    sort_unique(x.primary);
    sort_unique(x.derived);
    return x;
  }

  std::uint32_t intern(std::string_view w) {
    auto it = vocab_ids.find(std::string(w));
    if (it != vocab_ids.end()) return it->second;
    auto id = static_cast<std::uint32_t>(vocab.size());
    vocab.push_back(make_info(w));
    vocab_ids.emplace(std::string(w), id);
    return id;
  }

  /// Similarity of two words, 0..1 (see the file comment of reg.hh for the evidence used).
  double sim(const word_info& a, const word_info& b) const {
    if (a.text == b.text) return 1.0;
    if (meet(a.forms, b.forms)) return 1.0;
    if (a.kind == colour || b.kind == colour)
      return a.kind == b.kind && canonical_colour(a.text) == canonical_colour(b.text) ? 1.0 : 0.0;
    const bool lexical = !a.lemmas.empty() && !b.lemmas.empty();
    if (a.kind == material || b.kind == material) {
      if (lexical && (meet(a.derived, b.lemmas) || meet(b.derived, a.lemmas))) return 0.95;
      return 0.0;
    }
    double best = 0;
    if (lexical) {
      // Synonyms through a frequent sense of either word count fully; rare senses less.
      if (meet(a.primary, b.senses) || meet(b.primary, a.senses)) return 0.9;
      if (meet(a.derived, b.lemmas) || meet(b.derived, a.lemmas)) best = 0.85;
      else if (meet(a.primary, b.hypers) || meet(b.primary, a.hypers)) best = 0.7;
    }
    if (!a.v.empty() && !b.v.empty()) {
      const float c = dot(a.v, b.v);
      if (c >= 0.55f) best = std::max(best, 0.45 + 0.45 * (c - 0.55) / 0.45);
    }
    if (a.text.size() >= 4 && b.text.size() >= 4) {
      std::size_t common = 0;
      for (std::size_t i = 0, j = 0; i < a.grams.size() && j < b.grams.size();) {
        if (a.grams[i] == b.grams[j]) ++common, ++i, ++j;
        else if (a.grams[i] < b.grams[j]) ++i;
        else ++j;
      }
      double dice = 2.0 * static_cast<double>(common) /
                    static_cast<double>(a.grams.size() + b.grams.size());
      if (dice >= 0.5) best = std::max(best, 0.9 * dice);
      // Compounds sharing a first part ("bookrack" ~ "bookshelf").
      std::size_t p = 0;
      while (p < a.text.size() && p < b.text.size() && a.text[p] == b.text[p]) ++p;
      if (p >= 4 && p < a.text.size() && p < b.text.size()) best = std::max(best, 0.6);
    }
    return best;
  }

  /// True when WordNet knows both words and relates them in no way (no shared sense, no
  /// derivation, no direct hypernym): then their vector similarity is topical relatedness
  /// ("stairs" ~ "door", "cafeteria" ~ "classroom"), not evidence that they name the same thing.
  bool lexically_unrelated(const word_info& a, const word_info& b) const {
    if (a.lemmas.empty() || b.lemmas.empty() || a.text == b.text || meet(a.forms, b.forms))
      return false;
    return !meet(a.senses, b.senses) && !meet(a.derived, b.lemmas) && !meet(b.derived, a.lemmas) &&
           !meet(a.senses, b.hypers) && !meet(b.senses, a.hypers);
  }

  /// `sim` without the vector evidence between lexically unrelated words: how well `a` can
  /// name something `b` describes (the anchor test of `ground`). A word names a thing by its
  /// own name, a synonym, a derivation or a more general word ("the room" for a kitchen), not
  /// by a narrower one: a server room is a room, but "the kitchen" does not name it, so `a`'s
  /// hypernyms do not count here (they do in `sim`, which ranks).
  double anchor_sim(const word_info& a, const word_info& b) const {
    word_info a2 = a;
    a2.hypers.clear();
    if (lexically_unrelated(a2, b)) a2.v.clear();
    return sim(a2, b);
  }

  /// The best match of one word of `expression` with one word of landmark `l` (its name, type,
  /// attributes; compound parts as in `rank`), by `anchor_sim`.
  double anchor(std::string_view expression, std::uint32_t l) const;

  /// A span's content words (with compound parts when a word is unknown).
  std::vector<word_info> content(std::string_view text) const {
    auto ws = words_of(text);
    // The words of "on|at|along <street of the map>", the longest street first.
    std::vector<bool> street_word(ws.size(), false);
    for (std::size_t k = 0; k + 1 < ws.size(); ++k) {
      if (ws[k] != "on" && ws[k] != "at" && ws[k] != "along") continue;
      const std::size_t from = k + 1 < ws.size() && ws[k + 1] == "the" ? k + 2 : k + 1;
      for (std::size_t to = ws.size(); to > from; --to) {
        std::string street;
        for (std::size_t i = from; i < to; ++i) street += (i > from ? " " : "") + ws[i];
        if (std::find(streets.begin(), streets.end(), street) == streets.end()) continue;
        for (std::size_t i = from; i < to; ++i) street_word[i] = true;
        k = to - 1;
        break;
      }
    }
    std::vector<word_info> out;
    bool negated = false;
    for (std::size_t k = 0; k < ws.size(); ++k) {
      const std::string& w = ws[k];
      // "without X", "with no X", "not X" negate the words up to the next clause.
      const std::string_view before = k > 0 ? std::string_view(ws[k - 1]) : std::string_view();
      if (w == "without" || w == "not" ||
          (w == "no" && (before == "with" || before == "has" || before == "have"))) {
        negated = true;
        continue;
      }
      if (w == "with" || w == "and" || w == "but" || w == "that" || w == "which" || w == "in" ||
          w == "on" || w == "at" || w == "near" || w == "by")
        negated = false;
      if (w == "a" && k + 1 < ws.size()) continue;  // article, not a designator ("desk A")
      // "it" after an article is a word of the place ("the it office", office=it), not a pronoun
      const bool named_it = w == "it" && (before == "the" || before == "a" || before == "an");
      if (in(k_stop, w) && !named_it) continue;
      out.push_back(make_info(w));
      out.back().negated = negated;
      out.back().on_street = street_word[k];
      const word_info& x = out.back();
      if (x.lemmas.empty() && x.vec < 0 && res.lex && w.size() >= 6 && !street_word[k]) {
        // Unknown compound: split into two known words ("bookrack" -> book + rack); not a
        // street's word, which is the street's whole.
        for (std::size_t cut = 3; cut + 3 <= w.size(); ++cut) {
          std::string l = w.substr(0, cut), r = w.substr(cut);
          if (res.lex->is_lemma(l) && res.lex->is_lemma(r)) {
            out.push_back(make_info(l));
            out.back().negated = negated;
            out.push_back(make_info(r));
            out.back().negated = negated;
            break;
          }
        }
      }
    }
    return out;
  }
};

double grounder::index::anchor(std::string_view expression, std::uint32_t l) const {
  double best = 0;
  for (const auto& x : content(expression)) {
    if (x.negated) continue;  // "without paintings" names nothing
    for (const auto& lw : entries.at(l).words) {
      const double s = anchor_sim(x, vocab[lw.vocab]);
      best = std::max(best, lw.field == 3 ? (s >= 0.85 ? 0.7 * s : 0.0) : s);
    }
  }
  return best;
}

grounder::grounder(const maps::semantic_map& map, resources res, grounder_options options)
    : index_(std::make_unique<index>()) {
  index& ix = *index_;
  ix.res = std::move(res);
  ix.options = options;
  if (!ix.res.lex || ix.res.lex->empty())
    ix.warnings.push_back("no lexicon: grounding runs without WordNet synonyms and derivations");
  if (!ix.res.vectors || ix.res.vectors->empty())
    ix.warnings.push_back("no word vectors: grounding runs without vector similarity");
  ix.entries.reserve(map.num_landmarks());
  std::uint32_t li = 0;
  for (const auto& l : map.landmarks()) {
    index::entry e;
    e.key = l.key;
    e.proposition = l.proposition;
    auto d = data::describe_landmark(l);
    e.names.push_back(l.key);
    for (const auto& a : d.alt_names) e.names.push_back(a);
    for (const auto& n : e.names) {
      e.normalized_names.push_back(normalized(n));
      std::vector<std::string> seq;
      bool content = false;
      for (auto t : rer::tokenize(n)) {
        std::string w(n.substr(t.begin, t.end - t.begin));
        for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        content |= !in(k_stop, w) && w != "a";
        seq.push_back(std::move(w));
      }
      if (!content) seq.clear();
      e.name_tokens.push_back(std::move(seq));
    }
    auto add_words = [&](std::string_view text, std::uint8_t field) {
      const auto ws = words_of(text);
      for (const auto& w : ws) {
        // a value that is a stop word on its own ("office": "it") still describes the place
        if (in(k_stop, w) && !(w == "it" && ws.size() == 1 && field != 0)) continue;
        auto id = ix.intern(w);
        bool dup = false;
        for (auto& x : e.words)
          if (x.vocab == id) {
            x.field = std::min(x.field, field);
            dup = true;
          }
        if (!dup) e.words.push_back({id, field});
        if (field == 0) ++e.num_name_words;
        // Compounds also match by their parts ("bookshelf" -> book, shelf).
        if (w.size() >= 6 && ix.res.lex)
          for (std::size_t cut = 3; cut + 3 <= w.size(); ++cut) {
            std::string l = w.substr(0, cut), r = w.substr(cut);
            if (ix.res.lex->is_lemma(l) && ix.res.lex->is_lemma(r)) {
              for (const auto& part : {l, r}) {
                auto pid = ix.intern(part);
                if (std::none_of(e.words.begin(), e.words.end(), [&](const index::lm_word& x) { return x.vocab == pid; }))
                  e.words.push_back({pid, 3});
              }
              break;
            }
          }
      }
    };
    for (const auto& n : e.names) add_words(n, 0);
    add_words(d.type, 1);
    bool osm = false;
    for (const auto& [k, v] : l.attributes) osm |= in(k_osm_markers, k);
    for (const auto& [k, v] : l.attributes) {
      if (osm && !in(k_osm_descriptive, k)) continue;
      if (v == "yes" || v == "no" || v == "none") {
        if (k == "bus" && v == "yes") add_words("bus", 2);
        continue;
      }
      std::string value = v;
      std::replace(value.begin(), value.end(), '_', ' ');
      std::replace(value.begin(), value.end(), ';', ' ');
      add_words(value, 2);
      if (!osm && k != "color" && k != "colour" && k != "material" && k != "location" &&
          k != "brand")
        add_words(k, 2);
      for (const auto& w : words_of(value)) {
        if (in(k_colors, w)) e.colours.push_back(canonical_colour(w));
        if (in(k_materials, w)) e.materials.push_back(w);
        if (k == "addr:street") {
          if (!in(k_stop, w)) e.street_words.push_back(ix.intern(w));
          auto ns = normalized(v);
          if (std::find(ix.streets.begin(), ix.streets.end(), ns) == ix.streets.end()) ix.streets.push_back(ns);
        }
        if (k == "cuisine") {
          e.cuisines.push_back(w);
          if (std::find(ix.cuisine_words.begin(), ix.cuisine_words.end(), w) == ix.cuisine_words.end())
            ix.cuisine_words.push_back(w);
        }
      }
    }
    (void)li++;
    ix.entries.push_back(std::move(e));
  }
  // A word that names a kind of place on this map is no cuisine word, though a cuisine value
  // has it ("coffee_shop" and a florist's shop: "the florist shop" must not cost the florist).
  std::unordered_set<std::string_view> kinds;
  for (const auto& x : ix.entries)
    for (const auto& lw : x.words)
      if (lw.field == 1) kinds.insert(ix.vocab[lw.vocab].text);
  std::erase_if(ix.cuisine_words, [&](const std::string& w) { return kinds.contains(w); });
  // what `knows` looks words up in
  for (const auto& v : ix.vocab) {
    ix.known.forms.insert(v.text);
    ix.known.forms.insert(v.forms.begin(), v.forms.end());
    if (v.kind == colour) ix.known.forms.insert(std::string(canonical_colour(v.text)));
    ix.known.senses.insert(v.senses.begin(), v.senses.end());
    ix.known.primary.insert(v.primary.begin(), v.primary.end());
    ix.known.lemmas.insert(v.lemmas.begin(), v.lemmas.end());
    ix.known.derived.insert(v.derived.begin(), v.derived.end());
  }
}

grounder::~grounder() = default;
grounder::grounder(grounder&&) noexcept = default;
grounder& grounder::operator=(grounder&&) noexcept = default;

std::size_t grounder::num_landmarks() const noexcept { return index_->entries.size(); }

const std::vector<std::string>& grounder::names(std::uint32_t landmark) const {
  return index_->entries.at(landmark).names;
}

bool grounder::is_street(std::string_view text) const {
  auto n = normalized(text);
  return std::find(index_->streets.begin(), index_->streets.end(), n) != index_->streets.end();
}

const std::vector<std::vector<std::string>>& grounder::name_tokens(std::uint32_t landmark) const {
  return index_->entries.at(landmark).name_tokens;
}

const std::vector<std::string>& grounder::warnings() const noexcept { return index_->warnings; }

std::vector<candidate> grounder::rank(std::string_view expression) const {
  const index& ix = *index_;
  const auto words = ix.content(expression);
  const std::string norm = normalized(expression);
  const std::size_t n = ix.entries.size();
  std::vector<candidate> out(n);
  // sims[w][v]: word w of the expression against vocabulary word v (computed lazily per entry).
  const std::size_t nv = ix.vocab.size();
  std::vector<float> sims(words.size() * nv, -1.f);
  auto sim = [&](std::size_t w, std::uint32_t v) {
    float& s = sims[w * nv + v];
    if (s < 0) s = static_cast<float>(ix.sim(words[w], ix.vocab[v]));
    return s;
  };
  // Per landmark: best match of each expression word.
  std::vector<float> match(words.size() * n, 0.f);
  std::vector<float> weight(words.size(), 1.f);
  for (std::size_t l = 0; l < n; ++l)
    for (std::size_t w = 0; w < words.size(); ++w) {
      float best = 0;
      if (words[w].on_street) {  // a street's word matches the landmark's street only
        for (const auto id : ix.entries[l].street_words) best = std::max(best, sim(w, id));
      } else {
        for (const auto& lw : ix.entries[l].words)
          best = std::max(best, lw.field == 3 ? (sim(w, lw.vocab) >= 0.85f ? 0.7f * sim(w, lw.vocab) : 0.f)
                                              : sim(w, lw.vocab));
      }
      match[w * n + l] = best;
    }
  // Words that fit many landmarks ("street", "restaurant") say less.
  for (std::size_t w = 0; w < words.size(); ++w) {
    std::size_t df = 0;
    for (std::size_t l = 0; l < n; ++l) df += match[w * n + l] >= 0.7f;
    // Words that fit nothing lower every score alike; they count a little less.
    weight[w] = df == 0 ? 0.6f : static_cast<float>(1.0 / (1.0 + std::log1p(static_cast<double>(df))));
    if (words[w].negated) weight[w] = 0;  // counts against, below
  }
  double total = 0;
  for (float x : weight) total += x;
  for (std::size_t l = 0; l < n; ++l) {
    const auto& e = ix.entries[l];
    candidate& c = out[l];
    c.landmark = static_cast<std::uint32_t>(l);
    c.key = e.key;
    c.proposition = e.proposition;
    double cover = 0;
    for (std::size_t w = 0; w < words.size(); ++w) cover += weight[w] * match[w * n + l];
    cover = total > 0 ? cover / total : 0;
    // How much of the landmark's name the expression covers.
    double name_cover = 0;
    std::size_t name_words = 0;
    for (const auto& lw : e.words) {
      if (lw.field != 0) continue;
      ++name_words;
      float best = 0;
      for (std::size_t w = 0; w < words.size(); ++w)
        if (!words[w].negated && !words[w].on_street) best = std::max(best, sim(w, lw.vocab));
      name_cover += best;
    }
    name_cover = name_words ? name_cover / static_cast<double>(name_words) : 0;
    double s = 0.8 * cover + 0.2 * name_cover;
    // An expression word naming the landmark's type ("the park") beats the same word in
    // another landmark's name ("Topiary Park" bike station).
    double type_bonus = 0;
    for (std::size_t w = 0; w < words.size(); ++w)
      for (const auto& lw : e.words)
        if (!words[w].negated && lw.field == 1 && sim(w, lw.vocab) >= 0.85f) {
          type_bonus += 0.04;
          break;
        }
    s += std::min(type_bonus, 0.08);
    // A negated word the landmark has ("the hallway without paintings" and a hallway decorated
    // with a painting) speaks against it.
    for (std::size_t w = 0; w < words.size(); ++w)
      if (words[w].negated && match[w * n + l] >= 0.7f) s -= 0.3;
    // Attribute agreement: a colour, material or cuisine the landmark does not have.
    for (const auto& x : words) {
      if (x.negated) continue;
      if (x.kind == colour) {
        auto cc = canonical_colour(x.text);
        if (std::find(e.colours.begin(), e.colours.end(), cc) == e.colours.end())
          s -= e.colours.empty() ? 0.1 : 0.25;
      } else if (x.kind == material) {
        bool ok = false;
        for (const auto& m : e.materials)
          if (auto it = ix.vocab_ids.find(m); it != ix.vocab_ids.end())
            ok |= ix.sim(x, ix.vocab[it->second]) > 0.8;
        if (!ok) s -= e.materials.empty() ? 0.1 : 0.25;
      } else if (std::find(ix.cuisine_words.begin(), ix.cuisine_words.end(), x.text) !=
                 ix.cuisine_words.end()) {
        if (std::find(e.cuisines.begin(), e.cuisines.end(), x.text) == e.cuisines.end()) s -= 0.2;
      }
    }
    for (const auto& nn : e.normalized_names)
      if (!nn.empty() && nn == norm) s = std::max(s, 1.0) + 0.05;
    c.score = s;
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const candidate& a, const candidate& b) { return a.score > b.score; });
  return out;
}

grounding grounder::ground(std::string_view expression) const {
  grounding g;
  auto ranked = rank(expression);
  if (ranked.empty()) return g;
  g.best = ranked[0];
  if (ranked.size() > 1) g.runner_up = ranked[1];
  g.margin = g.best.score - g.runner_up.score;
  const auto& o = index_->options;
  // An exact name needs no anchor; otherwise some word of the expression must name the best
  // landmark (its name, type or an attribute) by more than vector relatedness: "the stairs"
  // on a map without stairs is unknown, not the door (stairs ~ door 0.57 in the vectors).
  const bool exact = g.best.score > 1.0;  // rank gives an exact name 1.05 and more
  if (g.best.score < o.min_score ||
      (g.best.score < o.confident_score && g.margin < o.clear_margin) ||
      (!exact && index_->anchor(expression, g.best.landmark) < k_min_anchor)) {
    g.result = outcome::unknown;
  } else if (ranked.size() > 1 && g.margin < o.ambiguity_margin) {
    g.result = outcome::ambiguous;
    for (const auto& c : ranked)
      if (g.best.score - c.score < o.ambiguity_margin) g.ambiguous.push_back(c);
  } else {
    g.result = outcome::grounded;
  }
  return g;
}

double grounder::support(std::string_view expression) const {
  const index& ix = *index_;
  auto words = ix.content(expression);
  if (words.empty()) return 0;
  double got = 0;
  for (const auto& w : words) {
    double best = 0;
    for (const auto& v : ix.vocab) best = std::max(best, ix.sim(w, v));
    got += best >= 0.5 ? 1 : 0;
  }
  return got / static_cast<double>(words.size());
}

bool grounder::names_type(std::string_view word, std::uint32_t landmark) const {
  const index& ix = *index_;
  for (const auto& w : ix.content(word))
    for (const auto& lw : ix.entries.at(landmark).words)
      if (lw.field == 1 && ix.sim(w, ix.vocab[lw.vocab]) >= 0.85) return true;
  return false;
}

bool grounder::knows(std::string_view word) const {
  // `sim` of 0.85 and more without the vectors and spellings: the same word or base form, a
  // colour's canonical name, a synonym through a frequent sense, a derivation
  const auto& k = index_->known;
  auto any_in = [](const auto& xs, const auto& set) {
    return std::any_of(xs.begin(), xs.end(), [&](const auto& x) { return set.count(x) > 0; });
  };
  for (const auto& w : index_->content(word)) {
    if (k.forms.count(w.text) || any_in(w.forms, k.forms)) return true;
    if (w.kind == colour && k.forms.count(std::string(canonical_colour(w.text)))) return true;
    if (w.kind == colour) continue;  // colours match only colours
    if (any_in(w.primary, k.senses) || any_in(w.senses, k.primary)) return true;
    if (any_in(w.derived, k.lemmas) || any_in(w.lemmas, k.derived)) return true;
  }
  return false;
}

resources load_resources(const std::string& dir, std::vector<std::string>* warnings) {
  resources r;
  const std::string lex = dir + "/lexicon.txt", vec = dir + "/vectors.bin";
  if (std::filesystem::exists(lex)) {
    r.lex = std::make_shared<const lexicon>(load_lexicon(lex));
  } else if (warnings) {
    warnings->push_back("no lexicon at '" + lex + "' (run scripts/setup-lexicon.sh)");
  }
  if (std::filesystem::exists(vec)) {
    r.vectors = std::make_shared<const embeddings>(load_embeddings(vec));
  } else if (warnings) {
    warnings->push_back("no word vectors at '" + vec + "' (run scripts/setup-lexicon.sh)");
  }
  return r;
}

namespace {

/// The RER tokens of `command` that lie inside [begin, end).
std::vector<rer::token> tokens_in(const std::vector<rer::token>& toks, std::size_t begin, std::size_t end) {
  std::vector<rer::token> out;
  for (const auto& t : toks)
    if (t.begin >= begin && t.end <= end) out.push_back(t);
  return out;
}

/// A token's text, lower-cased.
std::string lower_token(std::string_view command, const rer::token& t) {
  return lower_copy(command.substr(t.begin, t.end - t.begin));
}

bool is_article(std::string_view w) { return w == "the" || w == "a" || w == "an"; }

/// True when the map does not know `word` (grounder::knows) and it is neither a stop word nor
/// an article.
bool unknown_to_map(const grounder& g, const std::string& word) {
  return !in(k_stop, word) && !is_article(word) && !g.knows(word);
}

void set_bounds(rer::span& s, std::string_view command, std::size_t begin, std::size_t end) {
  s.begin = begin;
  s.end = end;
  s.text = std::string(command.substr(begin, end - begin));
}

/// Words in front of an expression that the map does not know ("the response to" a building
/// called CPCC Library; "Find" at the command's start): cut off when what is left grounds to
/// the same landmark. A cut ends in a linking word ("to", "of") or is the command's first word,
/// so that a modifier the map lacks ("the tall tower") stays.
void trim_unknown_lead(std::string_view command, const std::vector<rer::token>& toks,
                       rer::span& s, const grounder& g) {
  const auto ts = tokens_in(toks, s.begin, s.end);
  std::optional<grounding> whole;  // grounded only when a cut is possible
  std::size_t cut = 0;
  bool unknown_seen = false;  // a word of the prefix that is neither a stop word nor the map's
  for (std::size_t k = 1; k < ts.size(); ++k) {
    const std::string w = lower_token(command, ts[k - 1]);
    const bool stop = in(k_stop, w) || is_article(w);  // k_stop has no "a"
    if (!stop && !unknown_to_map(g, w)) break;  // a word of the map: keep it
    if (!stop) unknown_seen = true;
    const bool first_of_command = k == 1 && !stop && s.begin == toks.front().begin;
    const bool links = w == "to" || w == "of" || w == "for" || w == "from";
    // A cut after an unknown word (it may stand before an exact name: "make sure office
    // depot" tagged from "sure"), or after a link that follows one.
    if (stop && !(links && unknown_seen)) continue;
    const std::string next = lower_token(command, ts[k]);
    if (in(k_stop, next) && !is_article(next)) continue;
    if (!whole) {
      whole = g.ground(s.text);
      if (whole->best.score > 1.0) return;  // an exact name
    }
    const auto rest = g.ground(command.substr(ts[k].begin, s.end - ts[k].begin));
    if (rest.result != outcome::grounded) continue;
    if ((links && unknown_seen) || first_of_command) {
      if (whole->result != outcome::grounded || rest.best.key == whole->best.key) cut = k;
    } else if (whole->result != outcome::grounded && rest.best.score > 1.0) {
      cut = k;  // an exact name after unknown words, where the whole grounds nowhere
    }
  }
  if (cut == 0) return;
  set_bounds(s, command, ts[cut].begin, s.end);
  s.note = "trimmed: words the map does not know";
}

/// A last word the map does not know ("... and Dumb consecutively") or a linking word ("... and
/// Dumb with"), cut off when the rest grounds to the same landmark.
void trim_unknown_tail(std::string_view command, const std::vector<rer::token>& toks,
                       rer::span& s, const grounder& g) {
  const auto ts = tokens_in(toks, s.begin, s.end);
  if (ts.size() < 2) return;
  const auto& last = ts.back();
  const std::string w(command.substr(last.begin, last.end - last.begin));
  const std::string lw = lower_copy(w);
  const bool linking = in(k_joint_words, lw) || lw == "and" || lw == "or";
  if (!linking && (std::isupper(static_cast<unsigned char>(w[0])) || !unknown_to_map(g, lw))) return;
  // the object of a description ("the printer by the window"): the description stays whole
  const auto& before = ts[ts.size() - 2];
  const std::string bw = lower_token(command, before);
  if (!linking && (in(k_stop, bw) || is_article(bw))) return;
  const auto whole = g.ground(s.text);
  if (!linking && whole.best.score > 1.0) return;  // an exact name
  const auto end = ts[ts.size() - 2].end;
  const auto rest = g.ground(command.substr(s.begin, end - s.begin));
  if (rest.result != outcome::grounded || (whole.result == outcome::grounded && rest.best.key != whole.best.key))
    return;
  set_bounds(s, command, s.begin, end);
  s.note = "trimmed: a last word the map does not know";
}

/// "<expression> on|at|along <street of the map>", the street untagged or tagged only in part
/// ("christian spiritualist temple" on south sixth street): the expression takes the street.
/// Returns the new end (s.end when nothing follows).
std::size_t street_end(std::string_view command, const std::vector<rer::token>& toks,
                       const rer::span& s, const grounder& g) {
  std::size_t t = 0;
  while (t < toks.size() && toks[t].begin < s.end) ++t;
  if (t + 1 >= toks.size()) return s.end;
  const std::string link = lower_token(command, toks[t]);
  if (link != "on" && link != "at" && link != "along") return s.end;
  for (std::size_t n = std::min<std::size_t>(6, toks.size() - t - 1); n >= 1; --n) {
    const auto from = toks[t + 1].begin;
    auto to = toks[t + n].end;
    while (to > from && !is_word_char(static_cast<unsigned char>(command[to - 1]))) --to;  // "street,"
    if (g.is_street(command.substr(from, to - from))) return to;
  }
  return s.end;
}

/// Up to two words right after an expression that name its landmark's type ("NRG Park"
/// locality: its place type): the expression takes them. Returns the new end.
std::size_t described_end(std::string_view command, const std::vector<rer::token>& toks,
                          const rer::span& s, std::size_t limit, const grounder& g) {
  std::optional<grounding> here;  // grounded only when a word may come in
  std::size_t t = 0;
  while (t < toks.size() && toks[t].begin < s.end) ++t;
  std::size_t end = s.end;
  for (std::size_t n = 0; n < 2 && t < toks.size() && toks[t].end <= limit; ++n, ++t) {
    const auto gap = command.substr(end, toks[t].begin - end);
    if (gap.find_first_not_of(' ') != std::string_view::npos) break;  // punctuation between
    const std::string w = lower_token(command, toks[t]);
    if (in(k_stop, w) || in(k_task_words, w) || in(k_joint_words, w) || !g.knows(w)) break;
    if (!here) {
      here = g.ground(s.text);
      if (here->result != outcome::grounded) return s.end;
    }
    if (!g.names_type(w, here->best.landmark)) break;
    const auto wider = g.ground(command.substr(s.begin, toks[t].end - s.begin));
    if (wider.result != outcome::grounded || wider.best.key != here->best.key) break;
    end = toks[t].end;
  }
  return end;
}

/// Two landmarks tagged as one ("Fiesta supermarket and Office Depot", "Five Guys Burgers and
/// Fries to Office Depot stationery shop"): split at the linking word where both sides ground,
/// to different landmarks, better than the whole. Landmark names with "and" stay whole.
std::vector<rer::span> split_joined(std::string_view command, const std::vector<rer::token>& toks,
                                    const rer::span& s, const grounder& g) {
  const auto ts = tokens_in(toks, s.begin, s.end);
  auto links_at = [&](std::size_t k) {
    const std::string w = lower_token(command, ts[k]);
    return w == "and" || w == "or" || w == "to" || w == "then";
  };
  bool any = false;
  for (std::size_t k = 1; k + 1 < ts.size(); ++k) any = any || links_at(k);
  if (!any) return {s};
  const auto whole = g.ground(s.text);
  if (whole.best.score > 1.0) return {s};
  double best = whole.result == outcome::grounded ? whole.best.score : 0;
  std::size_t at = 0;
  for (std::size_t k = 1; k + 1 < ts.size(); ++k) {
    if (!links_at(k)) continue;
    const auto a = g.ground(command.substr(s.begin, ts[k - 1].end - s.begin));
    const auto b = g.ground(command.substr(ts[k + 1].begin, s.end - ts[k + 1].begin));
    if (a.result != outcome::grounded || b.result != outcome::grounded || a.best.key == b.best.key) continue;
    const double worse = std::min(a.best.score, b.best.score);
    if (worse > best) {
      best = worse;
      at = k;
    }
  }
  if (at == 0) return {s};
  rer::span a = s, b = s;
  set_bounds(a, command, s.begin, ts[at - 1].end);
  set_bounds(b, command, ts[at + 1].begin, s.end);
  a.note = b.note = "split: two landmarks";
  auto rest = split_joined(command, toks, b, g);
  std::vector<rer::span> out{a};
  out.insert(out.end(), rest.begin(), rest.end());
  return out;
}

}  // namespace

void cross_check(std::string_view command, std::vector<rer::span>& spans, const grounder& g,
                 const cross_check_options& options) {
  using rer::span;
  using rer::span_kind;
  if (options.use_names) {
    auto toks = rer::tokenize(command);
    std::vector<std::string> low(toks.size());
    for (std::size_t t = 0; t < toks.size(); ++t) {
      std::string w(command.substr(toks[t].begin, toks[t].end - toks[t].begin));
      for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      low[t] = std::move(w);
    }
    struct occurrence {
      std::size_t first, last;  ///< token range, inclusive
    };
    std::vector<occurrence> occ;
    for (std::uint32_t l = 0; l < g.num_landmarks(); ++l)
      for (const auto& seq : g.name_tokens(l)) {
        if (seq.empty()) continue;
        for (std::size_t s = 0; s + seq.size() <= low.size(); ++s) {
          bool ok = true;
          for (std::size_t k = 0; k < seq.size() && ok; ++k) ok = low[s + k] == seq[k];
          if (ok) occ.push_back({s, s + seq.size() - 1});
        }
      }
    std::stable_sort(occ.begin(), occ.end(), [](const occurrence& a, const occurrence& b) {
      return a.last - a.first > b.last - b.first;
    });
    std::vector<occurrence> kept;
    for (const auto& o : occ) {
      bool clash = std::any_of(kept.begin(), kept.end(), [&](const occurrence& k) {
        return !(o.last < k.first || k.last < o.first);
      });
      if (!clash) kept.push_back(o);
    }
    auto word_before = [&](std::size_t at) -> std::string {
      for (std::size_t t = toks.size(); t-- > 0;)
        if (toks[t].end <= at) return low[t];
      return {};
    };
    for (const auto& o : kept) {
      std::size_t b = toks[o.first].begin, e = toks[o.last].end;
      // A name inside an existing expression is already covered.
      bool inside = std::any_of(spans.begin(), spans.end(), [&](const span& s) {
        return s.kind == span_kind::expression && s.begin <= b && e <= s.end;
      });
      if (inside) continue;
      std::size_t nb = b, ne = e;
      bool overlaps = false;
      for (const auto& s : spans) {
        if (s.kind != span_kind::expression) continue;
        bool touches = s.begin < e && b < s.end;
        // "the restaurant named" + "Five Guys": a span that ends in named/called right before.
        if (!touches && s.end <= b &&
            command.substr(s.end, b - s.end).find_first_not_of(' ') == std::string_view::npos) {
          std::string last = word_before(s.end);
          touches = last == "named" || last == "called";
        }
        if (touches) {
          overlaps = true;
          nb = std::min(nb, s.begin);
          ne = std::max(ne, s.end);
        }
      }
      if (!overlaps && o.first > 0) {
        // Keep a determiner in front of the name ("the Extended Stay America ...").
        const std::string& before = low[o.first - 1];
        bool free = std::none_of(spans.begin(), spans.end(), [&](const span& s) {
          return s.begin <= toks[o.first - 1].begin && toks[o.first - 1].end <= s.end;
        });
        if (free && (before == "the" || before == "a" || before == "an")) nb = toks[o.first - 1].begin;
      }
      std::vector<span> rest;
      for (auto& s : spans)
        if (!(s.begin < ne && nb < s.end)) rest.push_back(std::move(s));
      span m;
      m.begin = nb;
      m.end = ne;
      m.text = std::string(command.substr(nb, ne - nb));
      m.confidence = 0;
      m.note = overlaps ? "widened to a landmark name" : "added: a landmark name the tagger missed";
      rest.push_back(std::move(m));
      std::sort(rest.begin(), rest.end(), [](const span& x, const span& y) { return x.begin < y.begin; });
      spans = std::move(rest);
    }
  }
  if (options.use_names) {
    // "<landmark> on <street of the map>" is one expression ("... (Main) on South Grant Avenue").
    std::vector<span> merged;
    for (auto& s : spans) {
      if (s.kind == span_kind::expression && !merged.empty() &&
          merged.back().kind == span_kind::expression && g.is_street(s.text)) {
        std::string_view gap = command.substr(merged.back().end, s.begin - merged.back().end);
        std::string lg(gap);
        for (char& c : lg) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (lg == " on " || lg == " at " || lg == " along ") {
          merged.back().end = s.end;
          merged.back().text = std::string(command.substr(merged.back().begin, s.end - merged.back().begin));
          continue;
        }
      }
      merged.push_back(std::move(s));
    }
    spans = std::move(merged);
  }
  {
    // An expression that fits several landmarks or none, followed by a description the tagger
    // left out ("the chair" + " that is not blue"), is widened over it when the whole grounds.
    const auto toks = rer::tokenize(command);
    for (std::size_t i = 0; i < spans.size(); ++i) {
      span& s = spans[i];
      if (s.kind != span_kind::expression) continue;
      const std::size_t limit = i + 1 < spans.size() ? spans[i + 1].begin : command.size();
      std::size_t t = 0;
      while (t < toks.size() && toks[t].begin < s.end) ++t;
      std::size_t joints = 0, words = 0, end = s.end;
      for (; t < toks.size() && toks[t].end <= limit; ++t) {
        const std::string w = lower_token(command, toks[t]);
        if (words == 0 && in(k_joint_words, w)) {
          ++joints;
          continue;
        }
        if (joints == 0) break;
        if (w == "the" || w == "a" || w == "an") continue;
        if (!std::all_of(w.begin(), w.end(), [](char c) { return is_word_char(static_cast<unsigned char>(c)); }) ||
            in(k_stop, w) || in(k_task_words, w) || g.support(w) < 1.0 || words == 3)
          break;
        ++words;
        end = toks[t].end;
      }
      if (words == 0 || g.ground(s.text).result == outcome::grounded) continue;
      const std::string wider(command.substr(s.begin, end - s.begin));
      if (g.ground(wider).result != outcome::grounded) continue;
      s.end = end;
      s.text = wider;
      s.note = "widened over its description";
    }
  }
  {
    // "<expression> in/with/without/that is not ... <expression>" describing one landmark is one
    // expression ("the coffee machine" + "the kitchenette" of a machine located in the
    // kitchenette; "the desk" + "wooden" in "the desk that is not wooden"; side by side, "Tribal
    // Home (interiors)" + "furniture store"): the whole grounds to a landmark that neither part
    // grounds elsewhere.
    auto is_joint = [&](std::string_view gap) {
      if (gap == " ") return true;  // "Tribal Home (interiors)" + "furniture store"
      if (gap.empty() || gap.front() != ' ' || gap.back() != ' ') return false;
      const auto ws = words_of(gap);
      if (ws.empty()) return false;
      for (std::size_t i = 0; i < gap.size(); ++i)
        if (!is_word_char(static_cast<unsigned char>(gap[i])) && gap[i] != ' ') return false;
      return std::all_of(ws.begin(), ws.end(), [&](const std::string& w) { return in(k_joint_words, w); });
    };
    std::vector<span> merged;
    for (auto& s : spans) {
      if (s.kind == span_kind::expression && !merged.empty() &&
          merged.back().kind == span_kind::expression && merged.back().end <= s.begin) {
        const std::string gap = lower_copy(command.substr(merged.back().end, s.begin - merged.back().end));
        if (is_joint(gap)) {
          const std::string whole(command.substr(merged.back().begin, s.end - merged.back().begin));
          const auto gw = g.ground(whole);
          const auto ga = g.ground(merged.back().text), gb = g.ground(s.text);
          // A part fits when it grounds nowhere, grounds to the whole's landmark, or fits that
          // landmark nearly as well as its own best: "fast food restaurant" of "five guys fast
          // food restaurant" is any fast-food place, a little more Chipotle than Five Guys.
          auto fits = [&](const grounding& part, const std::string& text) {
            if (part.result != outcome::grounded || part.best.key == gw.best.key) return true;
            for (const auto& c : g.rank(text))
              if (c.landmark == gw.best.landmark) return c.score >= part.best.score - k_part_slack;
            return false;
          };
          if (gw.result == outcome::grounded && fits(ga, merged.back().text) && fits(gb, s.text)) {
            merged.back().end = s.end;
            merged.back().text = whole;
            merged.back().note = "joined: both parts describe one landmark";
            continue;
          }
        }
      }
      merged.push_back(std::move(s));
    }
    spans = std::move(merged);
  }
  if (options.use_names) {
    // Span edges the map speaks against: unknown words in front or at the end (also of spans
    // joined above: "the response" + "to a building called X"), a street or the landmark's own
    // type words left outside, two landmarks in one span.
    const auto toks = rer::tokenize(command);
    std::vector<span> refined;
    for (auto& s : spans) {
      if (s.kind != span_kind::expression) {
        refined.push_back(std::move(s));
        continue;
      }
      trim_unknown_lead(command, toks, s, g);
      trim_unknown_tail(command, toks, s, g);
      for (auto& part : split_joined(command, toks, s, g)) refined.push_back(std::move(part));
    }
    spans.clear();
    for (std::size_t i = 0; i < refined.size(); ++i) {
      span s = std::move(refined[i]);
      if (s.kind == span_kind::expression) {
        std::size_t end = street_end(command, toks, s, g);
        if (end == s.end) {
          const std::size_t limit = i + 1 < refined.size() ? refined[i + 1].begin : command.size();
          end = described_end(command, toks, s, limit, g);
        }
        if (end != s.end) {
          set_bounds(s, command, s.begin, end);
          s.note = "widened over its street or type";
          // spans the wider one now covers (a street tagged on its own) go
          while (i + 1 < refined.size() && refined[i + 1].begin < end) ++i;
        }
      }
      spans.push_back(std::move(s));
    }
    // "the locality": an article and a word naming the type of one landmark, which the tagger
    // did not take for a place (a type has no capital letters to go by).
    std::vector<span> added;
    for (std::size_t t = 0; t + 1 < toks.size(); ++t) {
      const std::string art = lower_token(command, toks[t]);
      if (!is_article(art)) continue;
      rer::token word = toks[t + 1];
      while (word.end > word.begin && !is_word_char(static_cast<unsigned char>(command[word.end - 1])))
        --word.end;  // "the locality."
      const std::string w = lower_token(command, word);
      if (w.empty()) continue;
      if (!std::all_of(w.begin(), w.end(), [](char c) { return std::isalpha(static_cast<unsigned char>(c)); }) ||
          in(k_stop, w) || in(k_task_words, w) || in(k_joint_words, w))
        continue;
      const bool covered = std::any_of(spans.begin(), spans.end(), [&](const span& x) {
        return x.begin < word.end && toks[t].begin < x.end;
      });
      if (covered) continue;
      if (t + 2 < toks.size() && word.end == toks[t + 1].end && word.end == toks[t + 2].begin - 1) {
        // the phrase goes on with a word of the map ("the parking lot"): not this rule's case
        const std::string after = lower_token(command, toks[t + 2]);
        if (!in(k_stop, after) && g.knows(after)) continue;
      }
      if (!g.knows(w)) continue;
      const std::string text(command.substr(toks[t].begin, word.end - toks[t].begin));
      const auto gr = g.ground(text);
      if (gr.result != outcome::grounded || !g.names_type(w, gr.best.landmark)) continue;
      span x;
      set_bounds(x, command, toks[t].begin, word.end);
      x.note = "added: a landmark type the tagger missed";
      added.push_back(std::move(x));
    }
    if (!added.empty()) {
      for (auto& x : added) spans.push_back(std::move(x));
      std::sort(spans.begin(), spans.end(), [](const span& x, const span& y) { return x.begin < y.begin; });
    }
  }
  std::vector<span> out;
  for (auto& s : spans) {
    if (s.kind != span_kind::expression) continue;
    // An article alone ("a" in "visit a later one") refers to nothing, unless a landmark has
    // that name.
    if (const auto ws = words_of(s.text);
        ws.size() == 1 && (ws[0] == "a" || ws[0] == "an" || ws[0] == "the")) {
      bool is_name = false;
      for (std::uint32_t l = 0; l < g.num_landmarks() && !is_name; ++l)
        for (const auto& n : g.names(l)) is_name |= normalized(n) == ws[0] || lower_copy(n) == ws[0];
      if (!is_name) continue;
    }
    auto gr = g.ground(s.text);
    if (gr.result == outcome::unknown) {
      // Dropped: a phrase of the task, not a place ("along the way", "in the following order").
      // Kept as unknown: anything else that nothing matches ("the library" on an office map),
      // so that the pipeline says so instead of translating the command without it.
      if (options.drop_unsupported && gr.best.score < options.drop_below && is_task_phrase(s.text))
        continue;
      s.unsure = true;
      s.note = "no landmark of the map matches";
    }
    out.push_back(std::move(s));
  }
  spans = std::move(out);
  rer::resolve_pronouns(command, spans);
}

}  // namespace lang2ltl::nlp::reg
