// SPDX-License-Identifier: MIT
#include "lang2ltl/data/grounded.hh"

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>

namespace lang2ltl::data {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string upper_first(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

std::string underscores_to_spaces(std::string_view s) {
  std::string out(s);
  std::replace(out.begin(), out.end(), '_', ' ');
  return out;
}

const std::string* find_attr(const maps::landmark& l, std::string_view name) {
  for (const auto& [k, v] : l.attributes)
    if (k == name) return &v;
  return nullptr;
}

struct type_entry {
  std::string_view tag, value, noun;
};

// OpenStreetMap tag values -> English type nouns. Values not listed read as their own words.
constexpr type_entry k_types[] = {
    {"amenity", "fast_food", "fast food restaurant"}, {"amenity", "cafe", "cafe"},
    {"amenity", "place_of_worship", "place of worship"}, {"amenity", "parking", "parking lot"},
    {"amenity", "fuel", "gas station"}, {"amenity", "police", "police station"},
    {"amenity", "post_office", "post office"}, {"amenity", "ice_cream", "ice cream shop"},
    {"amenity", "bicycle_rental", "bike rental station"}, {"amenity", "theatre", "theater"},
    {"amenity", "arts_centre", "arts center"}, {"amenity", "community_centre", "community center"},
    {"amenity", "fire_station", "fire station"}, {"amenity", "car_rental", "car rental"},
    {"amenity", "doctors", "doctor's office"}, {"amenity", "dentist", "dentist's office"},
    {"amenity", "townhall", "town hall"}, {"amenity", "nightclub", "night club"},
    {"shop", "supermarket", "supermarket"}, {"shop", "convenience", "convenience store"},
    {"shop", "clothes", "clothing store"}, {"shop", "bakery", "bakery"},
    {"shop", "hairdresser", "hair salon"}, {"shop", "beauty", "beauty salon"},
    {"shop", "alcohol", "liquor store"}, {"shop", "department_store", "department store"},
    {"shop", "mobile_phone", "phone store"}, {"shop", "books", "bookstore"},
    {"shop", "shoes", "shoe store"}, {"shop", "jewelry", "jewelry store"},
    {"shop", "gift", "gift shop"}, {"shop", "furniture", "furniture store"},
    {"shop", "car_repair", "car repair shop"}, {"shop", "dry_cleaning", "dry cleaner"},
    {"shop", "laundry", "laundromat"}, {"shop", "optician", "optician"},
    {"shop", "variety_store", "variety store"}, {"shop", "hardware", "hardware store"},
    {"tourism", "attraction", "tourist attraction"}, {"tourism", "artwork", "artwork"},
    {"leisure", "fitness_centre", "gym"}, {"leisure", "sports_centre", "sports center"},
    {"highway", "bus_stop", "bus stop"}, {"highway", "traffic_signals", "traffic light"},
    {"railway", "station", "train station"}, {"railway", "subway_entrance", "subway entrance"},
    {"public_transport", "station", "station"}, {"building", "apartments", "apartment building"},
    {"building", "residential", "residential building"}, {"building", "yes", "building"},
    {"building", "commercial", "commercial building"}, {"building", "office", "office building"},
    {"building", "retail", "retail building"}, {"building", "university", "university building"},
    {"building", "house", "house"}, {"building", "hotel", "hotel"},
    {"building", "church", "church"}, {"building", "school", "school building"},
    {"building", "theatre", "theater"}, {"building", "parking", "parking garage"},
    {"office", "company", "company office"}, {"place", "neighbourhood", "neighborhood"},
};

constexpr std::string_view k_type_tags[] = {"amenity", "shop", "tourism", "leisure", "railway",
                                            "highway", "public_transport", "historic", "office",
                                            "craft", "place", "building"};

std::string type_from_tags(const maps::landmark& l) {
  for (auto tag : k_type_tags) {
    const std::string* v = find_attr(l, tag);
    if (!v || v->empty() || *v == "no") continue;
    if (tag == "public_transport" && (*v == "stop_position" || *v == "platform")) continue;
    const bool word_value = std::all_of(v->begin(), v->end(), [](char ch) {
      return std::islower(static_cast<unsigned char>(ch)) || ch == '_';
    });
    if (!word_value) continue;  // "*", "Q123", numbers: not a kind of place
    if (*v == "yes" && tag != "building") {
      if (tag == "office" || tag == "shop") return std::string(tag);
      continue;
    }
    for (const auto& e : k_types)
      if (e.tag == tag && e.value == *v) return std::string(e.noun);
    if (tag == "building") continue;  // unusual building values say little
    if (tag == "shop") return underscores_to_spaces(*v) + " shop";
    if (tag == "office") return underscores_to_spaces(*v) + " office";
    return underscores_to_spaces(*v);
  }
  return {};
}

// Cuisine values that name a food rather than a style of cooking.
constexpr std::string_view k_foods[] = {
    "pizza", "sandwich", "burger", "donut", "coffee_shop", "ice_cream", "sushi", "chicken",
    "seafood", "bagel", "noodle", "ramen", "dessert", "tea", "bubble_tea", "juice", "salad",
    "hot_dog", "steak_house", "barbecue", "bbq", "breakfast", "kebab", "dumpling", "tapas",
    "coffee", "frozen_yogurt", "crepe", "waffle", "taco", "burrito", "wings", "soup", "bakery"};

// Indoor nouns and the other words people use for them (the generator's paraphrases).
struct noun_synonyms {
  std::string_view noun;
  std::string_view others[3];
};
constexpr noun_synonyms k_indoor_synonyms[] = {
    {"couch", {"sofa", "", ""}},
    {"sofa", {"couch", "", ""}},
    {"staircase", {"stairs", "stairway", ""}},
    {"stairs", {"staircase", "", ""}},
    {"bookshelf", {"bookcase", "bookrack", "book shelf"}},
    {"elevator", {"lift", "", ""}},
    {"doorway", {"entryway", "", ""}},
    {"hallway", {"corridor", "hall", ""}},
    {"kitchen counter", {"counter", "kitchen countertop", ""}},
    {"front desk", {"reception desk", "reception", ""}},
    {"classroom", {"class room", "lecture room", ""}},
    {"table", {"", "", ""}},
    {"desk", {"", "", ""}},
    {"trash can", {"garbage can", "bin", ""}},
    {"restroom", {"bathroom", "toilet", ""}},
    {"refrigerator", {"fridge", "", ""}},
    {"tv", {"television", "", ""}},
    {"armchair", {"chair", "", ""}},
};

bool is_designator(std::string_view w) {
  if (w.empty() || w.size() > 3) return false;
  if (w.size() == 1 && std::isalpha(static_cast<unsigned char>(w[0]))) return true;
  return std::all_of(w.begin(), w.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

std::string material_adjective(std::string_view m) {
  if (m == "wood") return "wooden";
  if (m == "wool") return "woolen";
  if (m == "gold") return "golden";
  if (m == "metal") return "metal";
  return std::string(m);
}

bool starts_with_the(std::string_view s) {
  return s.size() > 4 && (s.substr(0, 4) == "The " || s.substr(0, 4) == "the ");
}

/// A description: its words and the facets it relies on (for the uniqueness check).
struct candidate {
  std::string text;
  bool use_type = false, use_cuisine = false, use_street = false, use_color = false,
       use_material = false, use_location = false, use_door = false, use_decoration = false;
};

bool contains_word(std::string_view haystack, std::string_view word);

/// Whether `other` (key `other_key`) also fits description `c` of `self`. A landmark whose name
/// holds the type noun fits it too ("Topiary Park" bike station fits "the park").
bool fits(const landmark_description& other, std::string_view other_key,
          const landmark_description& self, const candidate& c) {
  if (c.use_type && other.type != self.type && !contains_word(other_key, self.type)) return false;
  if (c.use_cuisine && lower(other.cuisine) != lower(self.cuisine)) return false;
  if (c.use_street && other.street != self.street) return false;
  if (c.use_color && other.color != self.color) return false;
  if (c.use_material && other.material != self.material) return false;
  if (c.use_location && other.location != self.location) return false;
  if (c.use_door && other.door != self.door) return false;
  if (c.use_decoration && other.decoration != self.decoration) return false;
  return true;
}

std::string first_of_list(std::string_view v) {
  auto cut = v.find_first_of(";,");
  std::string s(v.substr(0, cut));
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

bool contains_word(std::string_view haystack, std::string_view word) {
  std::string h = " " + lower(haystack) + " ", w = " " + lower(word) + " ";
  return h.find(w) != std::string::npos;
}

bool is_placeholder_token(std::string_view w, const std::vector<std::string>& props) {
  return std::find(props.begin(), props.end(), w) != props.end();
}

}  // namespace

landmark_description describe_landmark(const maps::landmark& l) {
  landmark_description d;
  d.type = type_from_tags(l);
  auto get = [&](std::string_view name) -> std::string {
    const std::string* v = find_attr(l, name);
    return v ? *v : std::string();
  };
  std::string c = first_of_list(get("cuisine"));
  if (!c.empty()) {
    d.cuisine_is_food = std::find(std::begin(k_foods), std::end(k_foods), c) != std::end(k_foods);
    d.cuisine = d.cuisine_is_food ? underscores_to_spaces(c) : upper_first(underscores_to_spaces(c));
    if (d.cuisine == "coffee shop") d.cuisine = "coffee";
  }
  d.street = get("addr:street");
  d.color = get("color");
  if (d.color.empty()) d.color = get("colour");
  d.material = get("material");
  d.location = get("location");
  d.door = get("door");
  d.decoration = get("decoration");
  if (d.decoration == "none") d.decoration.clear();
  for (auto tag : {"brand", "short_name", "name:en", "official_name", "alt_name"}) {
    std::string v = first_of_list(get(tag));
    if (!v.empty() && v != l.key &&
        std::find(d.alt_names.begin(), d.alt_names.end(), v) == d.alt_names.end())
      d.alt_names.push_back(v);
  }
  if (d.type.empty()) {
    // Indoor objects: the key is the type, minus a trailing designator ("desk A").
    std::string key = l.key;
    auto sp = key.rfind(' ');
    if (sp != std::string::npos && is_designator(std::string_view(key).substr(sp + 1))) {
      d.has_designator = true;
      key.resize(sp);
    }
    bool osm_like = false;
    for (auto tag : k_type_tags) osm_like |= find_attr(l, tag) != nullptr;
    if (!osm_like && !key.empty() &&
        std::all_of(key.begin(), key.end(), [](char ch) { return !std::isupper(static_cast<unsigned char>(ch)) || ch == ' '; }))
      d.type = key;
    else if (!osm_like && d.has_designator)
      d.type = lower(key);
  }
  for (const auto& e : k_indoor_synonyms)
    if (e.noun == d.type)
      for (auto o : e.others)
        if (!o.empty()) d.type_synonyms.emplace_back(o);
  return d;
}

std::vector<referring_expression> referring_expressions(std::span<const maps::landmark> landmarks,
                                                        std::size_t index) {
  const maps::landmark& l = landmarks[index];
  std::vector<landmark_description> descs;
  descs.reserve(landmarks.size());
  for (const auto& x : landmarks) descs.push_back(describe_landmark(x));
  const landmark_description& d = descs[index];
  std::vector<referring_expression> out;
  auto add_name = [&](std::string s) {
    for (const auto& e : out)
      if (e.text == s) return;
    out.push_back({std::move(s), true});
  };
  // Name forms. Keys that are plain indoor types ("couch") read better with an article.
  const bool plain_type_key = !d.type.empty() && d.type == l.key;
  if (d.has_designator) {
    add_name(l.key);
  } else if (plain_type_key) {
    add_name("the " + l.key);
  } else {
    add_name(l.key);
    if (!starts_with_the(l.key) && !d.type.empty()) add_name("the " + l.key);
  }
  for (const auto& a : d.alt_names) {
    // An alternative name must not also be another landmark's name or alternative name.
    bool clash = false;
    for (std::size_t j = 0; j < landmarks.size(); ++j) {
      if (j == index) continue;
      if (lower(landmarks[j].key) == lower(a)) clash = true;
      for (const auto& b : descs[j].alt_names) clash |= lower(b) == lower(a);
    }
    if (!clash) add_name(a);
  }

  // Descriptions (each kept only when unique in the database).
  std::vector<candidate> cands;
  const std::string& t = d.type;
  if (!t.empty()) {
    bool name_has_type = contains_word(l.key, t);
    std::vector<std::string> nouns{t};
    for (const auto& s : d.type_synonyms) nouns.push_back(s);
    for (const auto& n : nouns) {
      cands.push_back({"the " + n, true});
      if (!d.cuisine.empty()) {
        candidate c{d.cuisine_is_food ? "the " + n + " serving " + d.cuisine
                                      : "the " + d.cuisine + " " + n,
                    true, true};
        cands.push_back(c);
        if (!d.street.empty()) {
          c.text = (d.cuisine_is_food ? d.cuisine + " " + n : d.cuisine + " " + n) + " on " + d.street;
          c.use_street = true;
          cands.push_back(c);
        }
      }
      if (!d.street.empty()) cands.push_back({"the " + n + " on " + d.street, true, false, true});
      if (!d.color.empty() && !d.material.empty())
        cands.push_back({"the " + d.color + " " + material_adjective(d.material) + " " + n, true,
                         false, false, true, true});
      if (!d.color.empty()) cands.push_back({"the " + d.color + " " + n, true, false, false, true});
      if (!d.material.empty())
        cands.push_back({"the " + material_adjective(d.material) + " " + n, true, false, false,
                         false, true});
      if (!d.material.empty())
        cands.push_back({"the " + n + " made of " + d.material, true, false, false, false, true});
      if (!d.location.empty()) {
        candidate c{"the " + n + " in the " + d.location, true};
        c.use_location = true;
        cands.push_back(c);
      }
      if (!d.door.empty()) {
        std::string door = d.door;
        auto comma = door.find(", ");
        std::string door_words = comma == std::string::npos
                                     ? door
                                     : door.substr(comma + 2) + " " + door.substr(0, comma);
        candidate c{"the " + n + " with the " + door_words + " door", true};
        c.use_door = true;
        cands.push_back(c);
        c.text = "the " + n + " with the " + door.substr(0, door.find(',')) + " door";
        cands.push_back(c);  // uniqueness is checked on the whole door value: still sound
      }
      if (!d.decoration.empty()) {
        candidate c{"the " + n + " decorated with " + d.decoration + "s", true};
        c.use_decoration = true;
        cands.push_back(c);
        c.text = "the " + n + " with the " + d.decoration + "s";
        cands.push_back(c);
      }
    }
    // Name-bearing descriptions: always unique because the name is.
    if (!plain_type_key && !d.has_designator) {
      if (!name_has_type) {
        out.push_back({l.key + " " + t, false});
        out.push_back({"the " + t + " named " + l.key, false});
        out.push_back({"a " + t + " called " + l.key, false});
      }
      if (!d.street.empty()) out.push_back({l.key + " on " + d.street, false});
      if (!d.cuisine.empty() && d.cuisine_is_food)
        out.push_back({"a " + t + " selling " + d.cuisine + " named " + l.key, false});
      if (!d.cuisine.empty() && !d.cuisine_is_food && !name_has_type)
        out.push_back({"the " + d.cuisine + " " + t + " " + l.key, false});
    }
  } else if (!d.cuisine.empty()) {
    out.push_back({l.key + " serving " + (d.cuisine_is_food ? d.cuisine : d.cuisine + " food"), false});
  }
  for (const auto& c : cands) {
    bool unique = true;
    for (std::size_t j = 0; j < landmarks.size() && unique; ++j)
      if (j != index && fits(descs[j], landmarks[j].key, d, c)) unique = false;
    if (unique && std::none_of(out.begin(), out.end(), [&](const auto& e) { return e.text == c.text; }))
      out.push_back({c.text, false});
  }
  return out;
}

grounded_generator::grounded_generator(std::span<const maps::landmark> landmarks,
                                       grounded_options options)
    : landmarks_(landmarks.begin(), landmarks.end()), options_(options),
      state_(options.seed * 0x9E3779B97F4A7C15ULL + 0x2545F4914F6CDD1DULL) {
  if (landmarks_.empty()) throw std::invalid_argument("grounded_generator: no landmarks");
  expressions_.reserve(landmarks_.size());
  for (std::size_t i = 0; i < landmarks_.size(); ++i)
    expressions_.push_back(referring_expressions(landmarks_, i));
}

std::uint64_t grounded_generator::next() {
  // splitmix64: the same stream on every platform.
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double grounded_generator::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

std::size_t grounded_generator::below(std::size_t n) { return n ? next() % n : 0; }

std::optional<grounded_command> grounded_generator::ground(const lifted_example& lifted,
                                                           std::string_view source) {
  // Split into whitespace words; a word is a placeholder when, stripped of surrounding
  // punctuation, it is one of the props.
  struct word {
    std::string lead, core, trail;
    bool placeholder = false;
  };
  std::vector<word> words;
  std::string_view u = lifted.utterance;
  std::size_t i = 0;
  while (i < u.size()) {
    while (i < u.size() && std::isspace(static_cast<unsigned char>(u[i]))) ++i;
    std::size_t j = i;
    while (j < u.size() && !std::isspace(static_cast<unsigned char>(u[j]))) ++j;
    if (j == i) break;
    std::string_view w = u.substr(i, j - i);
    std::size_t a = 0, b = w.size();
    while (a < b && (w[a] == '(' || w[a] == '"' || w[a] == '\'')) ++a;
    while (b > a && std::string_view(",.;:!?)\"'").find(w[b - 1]) != std::string_view::npos) --b;
    word x{std::string(w.substr(0, a)), std::string(w.substr(a, b - a)), std::string(w.substr(b))};
    x.placeholder = is_placeholder_token(x.core, lifted.props);
    words.push_back(std::move(x));
    i = j;
  }
  std::vector<std::string> distinct;
  for (const auto& w : words)
    if (w.placeholder && std::find(distinct.begin(), distinct.end(), w.core) == distinct.end())
      distinct.push_back(w.core);
  if (distinct.empty() || distinct.size() > landmarks_.size()) return std::nullopt;

  // Distinct landmarks: a partial Fisher-Yates shuffle of the indices.
  std::vector<std::size_t> idx(landmarks_.size());
  for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
  for (std::size_t k = 0; k < distinct.size(); ++k) std::swap(idx[k], idx[k + below(idx.size() - k)]);

  grounded_command out;
  record& rec = out.rec;
  rec.lifted_text = lifted.utterance;
  rec.lifted_ltl = lifted.ltl;
  rec.pattern_type = lifted.pattern_type;
  rec.props = lifted.props;
  rec.csv_row = lifted.csv_row;
  rec.source = std::string(source);
  std::vector<std::string> chosen_text(distinct.size());
  for (std::size_t k = 0; k < distinct.size(); ++k) {
    const auto& lm = landmarks_[idx[k]];
    rec.groundings[distinct[k]] = lm.key;
    const auto& res = expressions_[idx[k]];
    std::vector<std::size_t> names, descs;
    for (std::size_t r = 0; r < res.size(); ++r) (res[r].is_name ? names : descs).push_back(r);
    const bool use_name = descs.empty() || (!names.empty() && uniform() < options_.name_probability);
    const auto& pool = use_name ? names : descs;
    std::string text = pool.empty() ? lm.key : res[pool[below(pool.size())]].text;
    if (uniform() < options_.lowercase_probability) text = lower(text);
    chosen_text[k] = std::move(text);
  }

  const std::set<std::string_view> no_pronoun_after = {"and", "or", "nor", "then", "but", "either",
                                                        "neither", "than", "from", "between"};
  std::string& text = rec.text;
  std::string last_mention;
  std::size_t words_since_mention = 0;
  for (std::size_t w = 0; w < words.size(); ++w) {
    const word& x = words[w];
    if (!text.empty()) text += ' ';
    text += x.lead;
    if (!x.placeholder) {
      text += x.core;
      text += x.trail;
      ++words_since_mention;
      continue;
    }
    std::size_t k = std::find(distinct.begin(), distinct.end(), x.core) - distinct.begin();
    const bool repeated = last_mention == x.core;
    const bool after_ok = w > 0 && words[w - 1].trail.empty() &&
                          !no_pronoun_after.count(words[w - 1].core);
    const bool pronoun = repeated && after_ok && words_since_mention >= 2 &&
                         uniform() < options_.pronoun_probability;
    std::string re = pronoun ? std::string("it") : chosen_text[k];
    rec.spans.push_back({text.size(), text.size() + re.size(), x.core});
    out.pronoun.push_back(pronoun);
    text += re;
    text += x.trail;
    last_mention = x.core;
    words_since_mention = 0;
  }
  if (!text.empty() && (rec.spans.empty() || rec.spans.front().begin > 0) &&
      uniform() < options_.capitalize_probability)
    text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  rec.ltl = ground_formula(lifted.ltl, rec.groundings);
  return out;
}

std::string ground_formula(std::string_view lifted_ltl,
                           const std::map<std::string, std::string>& groundings) {
  std::string out;
  std::size_t i = 0;
  while (i < lifted_ltl.size()) {
    while (i < lifted_ltl.size() && lifted_ltl[i] == ' ') ++i;
    std::size_t j = i;
    while (j < lifted_ltl.size() && lifted_ltl[j] != ' ') ++j;
    if (j == i) break;
    std::string tok(lifted_ltl.substr(i, j - i));
    auto it = groundings.find(tok);
    if (!out.empty()) out += ' ';
    if (it == groundings.end()) {
      out += tok;
    } else {
      const std::string& key = it->second;
      bool plain = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
      });
      if (plain && key != "t" && key != "f" && key != "i" && key != "e") {
        out += key;
      } else {
        out += '"';
        for (char c : key) out += c == '"' ? '\'' : c;
        out += '"';
      }
    }
    i = j;
  }
  return out;
}

}  // namespace lang2ltl::data
