// SPDX-License-Identifier: MIT
// Semantic-map JSON reader: nlohmann's SAX parser builds a small ordered document (keeping key
// order, duplicate keys and approximate source positions), which is then validated field by
// field with paths such as `graph.edges[3][1]`.
#include "lang2ltl/maps/parse.hh"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "lang2ltl/core/utf8.hh"

namespace lang2ltl::maps {
namespace {

constexpr std::size_t max_depth = 256;

enum class jkind : std::uint8_t { null, boolean, number, string, array, object };

struct jval {
  jkind kind = jkind::null;
  std::string text;                  // scalar text
  std::string key;                   // member name when the parent is an object
  std::vector<std::uint32_t> kids;   // array elements / object members, in order
  std::size_t pos = 0;               // byte offset where the value starts (approximate)
  std::size_t key_pos = 0;           // byte offset of the member name
};

// An input iterator that publishes how far nlohmann's lexer has read.
struct tracking_iterator {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  const char* p = nullptr;
  const char** cell = nullptr;

  reference operator*() const { return *p; }
  tracking_iterator& operator++() {
    ++p;
    *cell = p;
    return *this;
  }
  tracking_iterator operator++(int) {
    auto old = *this;
    ++*this;
    return old;
  }
  friend bool operator==(const tracking_iterator& a, const tracking_iterator& b) {
    return a.p == b.p;
  }
};

class dom_builder {
 public:
  using json = nlohmann::json;

  dom_builder(std::string_view text, const char** cell) : text_(text), cell_(cell) {}

  std::vector<jval> arena;
  bool failed = false;
  std::size_t error_offset = 0;
  std::string error_message;

  bool null() { return add(jkind::null, "", literal_begin(4)); }
  bool boolean(bool b) { return add(jkind::boolean, b ? "true" : "false", literal_begin(b ? 4 : 5)); }
  bool number_integer(json::number_integer_t v) {
    return add(jkind::number, std::to_string(v), number_begin());
  }
  bool number_unsigned(json::number_unsigned_t v) {
    return add(jkind::number, std::to_string(v), number_begin());
  }
  bool number_float(json::number_float_t, const json::string_t& raw) {
    return add(jkind::number, raw, number_begin());
  }
  bool string(json::string_t& s) { return add(jkind::string, std::move(s), string_begin()); }
  bool binary(json::binary_t&) { return fail_here("binary values are not JSON"); }
  bool start_object(std::size_t) { return open(jkind::object); }
  bool start_array(std::size_t) { return open(jkind::array); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    key_ = std::move(k);
    key_pos_ = string_begin();
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    failed = true;
    error_offset = position > 0 ? position - 1 : 0;
    std::string what = ex.what();
    // nlohmann: "[json.exception.parse_error.101] parse error at line 1, column 5: syntax ..."
    if (auto at = what.find(": ", what.find("column")); at != std::string::npos) {
      what = what.substr(at + 2);
    }
    error_message = "JSON syntax error: " + what;
    return false;
  }

 private:
  std::size_t cur() const { return static_cast<std::size_t>(*cell_ - text_.data()); }

  std::size_t literal_begin(std::size_t len) const { return cur() >= len ? cur() - len : 0; }
  std::size_t number_begin() const {
    auto is_num = [](char c) {
      return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
    };
    std::size_t e = std::min(cur(), text_.size());
    while (e > 0 && !is_num(text_[e - 1])) --e;
    while (e > 0 && is_num(text_[e - 1])) --e;
    return e;
  }
  std::size_t string_begin() const {
    // cur()-1 is the closing quote; find the opening quote (one not escaped).
    std::size_t i = cur() >= 2 ? cur() - 2 : 0;
    while (i > 0) {
      if (text_[i] == '"') {
        std::size_t bs = 0;
        while (i >= bs + 1 && text_[i - bs - 1] == '\\') ++bs;
        if (bs % 2 == 0) break;
      }
      --i;
    }
    return i;
  }

  bool fail_here(std::string message) {
    failed = true;
    error_offset = cur();
    error_message = std::move(message);
    return false;
  }

  bool add(jkind kind, std::string text, std::size_t pos) {
    const auto idx = static_cast<std::uint32_t>(arena.size());
    arena.push_back(jval{kind, std::move(text), {}, {}, pos, 0});
    if (!stack_.empty()) {
      jval& parent = arena[stack_.back()];
      if (parent.kind == jkind::object) {
        arena[idx].key = std::move(key_);
        arena[idx].key_pos = key_pos_;
        key_.clear();
      }
      arena[stack_.back()].kids.push_back(idx);
    }
    return true;
  }
  bool open(jkind kind) {
    if (stack_.size() >= max_depth) {
      return fail_here("JSON nesting deeper than " + std::to_string(max_depth) + " levels");
    }
    const auto idx = static_cast<std::uint32_t>(arena.size());
    add(kind, "", cur() > 0 ? cur() - 1 : 0);
    stack_.push_back(idx);
    return true;
  }
  bool close() {
    if (!stack_.empty()) stack_.pop_back();
    return true;
  }

  std::string_view text_;
  const char** cell_;
  std::vector<std::uint32_t> stack_;
  std::string key_;
  std::size_t key_pos_ = 0;
};

const char* kind_name(jkind k) {
  switch (k) {
    case jkind::null: return "null";
    case jkind::boolean: return "a boolean";
    case jkind::number: return "a number";
    case jkind::string: return "a string";
    case jkind::array: return "an array";
    case jkind::object: return "an object";
  }
  return "?";
}

std::string member_path(const std::string& parent, const std::string& key) {
  bool simple = !key.empty() && !(key[0] >= '0' && key[0] <= '9');
  for (char c : key) {
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) {
      simple = false;
      break;
    }
  }
  if (simple) return parent.empty() ? key : parent + "." + key;
  return parent + "[" + nlohmann::json(key).dump() + "]";
}

std::string index_path(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

// 1-based line and byte column within the line of a byte offset.
diagnostic locate(std::string_view text, std::size_t offset, std::string message) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  const std::size_t col = offset - line_start;
  return diagnostic{text_span{col, col + 1, line}, std::move(message)};
}

class validator {
 public:
  validator(std::string_view text, const std::vector<jval>& arena, const map_parse_options& opt)
      : text_(text), a_(arena), opt_(opt) {}

  parsed<semantic_map> run() {
    parsed<semantic_map> out;
    const jval& root = a_[0];
    if (root.kind != jkind::object) {
      error(root.pos, "", std::string("a map must be a JSON object, got ") + kind_name(root.kind));
      return finish(out);
    }
    const jval* landmarks = member(root, "landmarks");
    const bool design = landmarks != nullptr &&
                        (member(root, "name") || member(root, "graph") || root.kids.size() == 1);
    if (!design) {
      read_landmarks(root, "");  // reports duplicate keys itself
      return finish(out);
    }
    check_duplicates(root, "");
    if (const jval* name = member(root, "name")) {
      if (name->kind != jkind::string) {
        type_error(*name, "name", "a string");
      } else {
        map_.set_name(name->text);
      }
    }
    if (landmarks->kind != jkind::object) {
      type_error(*landmarks, "landmarks", "an object");
    } else {
      check_duplicates(*landmarks, "landmarks");
      read_landmarks(*landmarks, "landmarks");
    }
    if (const jval* graph = member(root, "graph")) {
      if (graph->kind != jkind::object) {
        type_error(*graph, "graph", "an object");
      } else {
        read_graph(*graph);
      }
    }
    return finish(out);
  }

 private:
  parsed<semantic_map> finish(parsed<semantic_map>& out) {
    if (errors_.empty()) {
      out.value = std::move(map_);
    } else {
      out.errors = std::move(errors_);
    }
    return std::move(out);
  }

  const jval* member(const jval& obj, std::string_view key) const {
    for (auto k : obj.kids) {
      if (a_[k].key == key) return &a_[k];
    }
    return nullptr;
  }

  void check_duplicates(const jval& obj, const std::string& path) {
    std::unordered_set<std::string_view> seen;
    for (auto k : obj.kids) {
      if (!seen.insert(a_[k].key).second) {
        error(a_[k].key_pos, member_path(path, a_[k].key), "duplicate key");
      }
    }
  }

  std::string value_text(const jval& v) const {
    switch (v.kind) {
      case jkind::null: return "";
      case jkind::boolean:
      case jkind::number:
      case jkind::string: return v.text;
      case jkind::array: {
        bool scalars = std::all_of(v.kids.begin(), v.kids.end(), [&](std::uint32_t k) {
          return a_[k].kind != jkind::array && a_[k].kind != jkind::object;
        });
        if (scalars) {
          std::string out;
          for (auto k : v.kids) {
            if (!out.empty()) out += ", ";
            out += a_[k].text;
          }
          return out;
        }
        return compact(v);
      }
      case jkind::object: return compact(v);
    }
    return "";
  }

  // Compact JSON text; depth is bounded by max_depth.
  std::string compact(const jval& v) const {
    switch (v.kind) {
      case jkind::null: return "null";
      case jkind::boolean:
      case jkind::number: return v.text;
      case jkind::string: return quoted(v.text);
      case jkind::array: {
        std::string out = "[";
        for (std::size_t i = 0; i < v.kids.size(); ++i) {
          if (i) out += ',';
          out += compact(a_[v.kids[i]]);
        }
        return out + "]";
      }
      case jkind::object: {
        std::string out = "{";
        for (std::size_t i = 0; i < v.kids.size(); ++i) {
          if (i) out += ',';
          out += quoted(a_[v.kids[i]].key) + ":" + compact(a_[v.kids[i]]);
        }
        return out + "}";
      }
    }
    return "";
  }

  void read_landmarks(const jval& obj, const std::string& path) {
    std::unordered_set<std::string_view> seen;
    for (auto k : obj.kids) {
      const jval& lm = a_[k];
      const std::string p = path.empty() ? "[" + quoted(lm.key) + "]" : member_path(path, lm.key);
      if (!seen.insert(lm.key).second) {
        if (path.empty()) error(lm.key_pos, p, "duplicate landmark key");
        continue;  // the "landmarks" object already reported it
      }
      if (lm.key.find_first_not_of(" \t\r\n") == std::string::npos) {
        error(lm.key_pos, p, "a landmark key must not be empty");
        continue;
      }
      if (lm.kind != jkind::object) {
        error(lm.pos, p, std::string("landmark attributes must be an object, got ") +
                             kind_name(lm.kind));
        continue;
      }
      check_duplicates(lm, p);
      attribute_list attrs;
      attrs.reserve(lm.kids.size());
      for (auto c : lm.kids) attrs.emplace_back(a_[c].key, value_text(a_[c]));
      map_.add_landmark(lm.key, std::move(attrs));
    }
  }

  const jval* required(const jval& obj, std::string_view key, const std::string& path) {
    const jval* v = member(obj, key);
    if (!v) error(obj.pos, path, "missing field \"" + std::string(key) + "\"");
    return v;
  }

  std::string landmark_hint(const std::string& ref) const {
    const std::string base = base_proposition_name(ref);
    for (const auto& lm : map_.landmarks()) {
      if (lm.proposition == base || base_proposition_name(lm.key) == base) {
        return " (did you mean " + quoted(lm.key) + "?)";
      }
    }
    return "";
  }

  void read_node_landmark(const jval& ref, const std::string& path, node& n,
                          std::vector<bool>& placed) {
    if (ref.kind != jkind::string) {
      type_error(ref, path, "a landmark key (string)");
      return;
    }
    auto id = map_.find_landmark(ref.text);
    if (!id) {
      error(ref.pos, path, "unknown landmark " + quoted(ref.text) + landmark_hint(ref.text));
      return;
    }
    if (std::find(n.landmarks.begin(), n.landmarks.end(), *id) == n.landmarks.end()) {
      n.landmarks.push_back(*id);
    }
    placed[*id] = true;
  }

  void read_graph(const jval& g) {
    check_duplicates(g, "graph");
    const jval* start = required(g, "start", "graph");
    const jval* nodes = required(g, "nodes", "graph");
    const jval* edges = required(g, "edges", "graph");
    bool all_directed = false;
    if (const jval* d = member(g, "directed")) {
      if (d->kind != jkind::boolean) {
        type_error(*d, "graph.directed", "a boolean");
      } else {
        all_directed = d->text == "true";
      }
    }
    std::vector<node> out_nodes;
    std::unordered_map<std::string, std::uint32_t> index;
    std::unordered_map<std::string, std::size_t> first_at;
    std::vector<bool> placed(map_.num_landmarks(), false);
    if (nodes && nodes->kind != jkind::array) {
      type_error(*nodes, "graph.nodes", "an array");
    } else if (nodes) {
      for (std::size_t i = 0; i < nodes->kids.size(); ++i) {
        const jval& nv = a_[nodes->kids[i]];
        const std::string p = index_path("graph.nodes", i);
        if (nv.kind != jkind::object) {
          type_error(nv, p, "an object");
          continue;
        }
        check_duplicates(nv, p);
        const jval* id = required(nv, "id", p);
        if (!id) continue;
        if (id->kind != jkind::string || id->text.empty()) {
          type_error(*id, p + ".id", "a non-empty string");
          continue;
        }
        if (auto [it, fresh] = first_at.emplace(id->text, i); !fresh) {
          error(id->pos, p + ".id",
                "duplicate node id " + quoted(id->text) + " (first at " +
                    index_path("graph.nodes", it->second) + ")");
          continue;
        }
        node n;
        n.id = id->text;
        if (const jval* lm = member(nv, "landmark")) {
          if (lm->kind != jkind::null) read_node_landmark(*lm, p + ".landmark", n, placed);
        }
        if (const jval* lms = member(nv, "landmarks")) {
          if (lms->kind != jkind::array) {
            type_error(*lms, p + ".landmarks", "an array of landmark keys");
          } else {
            for (std::size_t j = 0; j < lms->kids.size(); ++j) {
              read_node_landmark(a_[lms->kids[j]], index_path(p + ".landmarks", j), n, placed);
            }
          }
        }
        if (const jval* xy = member(nv, "xy")) {
          if (xy->kind != jkind::array || xy->kids.size() != 2 ||
              a_[xy->kids[0]].kind != jkind::number || a_[xy->kids[1]].kind != jkind::number) {
            type_error(*xy, p + ".xy", "two numbers [x, y]");
          } else {
            n.xy = std::array<double, 2>{std::strtod(a_[xy->kids[0]].text.c_str(), nullptr),
                                         std::strtod(a_[xy->kids[1]].text.c_str(), nullptr)};
          }
        }
        index.emplace(n.id, static_cast<std::uint32_t>(out_nodes.size()));
        out_nodes.push_back(std::move(n));
      }
    }
    auto lookup = [&](const jval* v, const std::string& path) -> std::optional<std::uint32_t> {
      if (!v) return std::nullopt;
      if (v->kind != jkind::string) {
        type_error(*v, path, "a node id (string)");
        return std::nullopt;
      }
      auto it = index.find(v->text);
      if (it == index.end()) {
        error(v->pos, path, "unknown node " + quoted(v->text));
        return std::nullopt;
      }
      return it->second;
    };
    std::vector<graph_edge> out_edges;
    if (edges && edges->kind != jkind::array) {
      type_error(*edges, "graph.edges", "an array");
    } else if (edges) {
      for (std::size_t i = 0; i < edges->kids.size(); ++i) {
        const jval& ev = a_[edges->kids[i]];
        const std::string p = index_path("graph.edges", i);
        std::optional<std::uint32_t> from, to;
        bool directed = all_directed;
        if (ev.kind == jkind::array) {
          if (ev.kids.size() != 2) {
            error(ev.pos, p, "an edge must be [from, to], got " + std::to_string(ev.kids.size()) +
                                 " elements");
            continue;
          }
          from = lookup(&a_[ev.kids[0]], index_path(p, 0));
          to = lookup(&a_[ev.kids[1]], index_path(p, 1));
        } else if (ev.kind == jkind::object) {
          check_duplicates(ev, p);
          from = lookup(required(ev, "from", p), p + ".from");
          to = lookup(required(ev, "to", p), p + ".to");
          if (const jval* d = member(ev, "directed")) {
            if (d->kind != jkind::boolean) {
              type_error(*d, p + ".directed", "a boolean");
            } else {
              directed = d->text == "true";
            }
          }
        } else {
          type_error(ev, p, "[from, to] or {\"from\", \"to\"}");
          continue;
        }
        if (from && to) {
          out_edges.push_back(graph_edge{*from, *to, directed});
        }
      }
    }
    std::optional<std::uint32_t> start_node;
    if (start) start_node = lookup(start, "graph.start");
    if (nodes && nodes->kind == jkind::array && out_nodes.empty() && nodes->kids.empty()) {
      error(nodes->pos, "graph.nodes", "a graph needs at least one node");
    }
    // Landmarks that no node carries.
    const jval* lmobj = member(a_[0], "landmarks");
    for (std::uint32_t l = 0; l < map_.num_landmarks(); ++l) {
      if (placed[l]) continue;
      const auto& key = map_.landmarks()[l].key;
      std::size_t pos = lmobj ? lmobj->pos : 0;
      if (lmobj) {
        for (auto k : lmobj->kids) {
          if (a_[k].key == key) pos = a_[k].key_pos;
        }
      }
      const std::string p = member_path("landmarks", key);
      const std::string msg = "landmark " + quoted(key) + " is on no graph node";
      if (opt_.unplaced_landmark_is_error) {
        error(pos, p, msg);
      } else {
        map_.add_warning(located(pos, p + ": " + msg));
      }
    }
    if (!errors_.empty() || !start_node) return;
    map_.set_graph(map_graph::make(std::move(out_nodes), *start_node, out_edges));
  }

  diagnostic located(std::size_t offset, std::string message) const {
    return locate(text_, offset, std::move(message));
  }

  void error(std::size_t offset, const std::string& path, const std::string& message) {
    if (errors_.size() >= opt_.max_errors) return;
    errors_.push_back(located(offset, path.empty() ? message : path + ": " + message));
  }

  void type_error(const jval& v, const std::string& path, const std::string& expected) {
    error(v.pos, path, "expected " + expected + ", got " + kind_name(v.kind));
  }

  std::string_view text_;
  const std::vector<jval>& a_;
  const map_parse_options& opt_;
  semantic_map map_;
  std::vector<diagnostic> errors_;
};

}  // namespace

parsed<semantic_map> parse_semantic_map(std::string_view json_text,
                                        const map_parse_options& options) {
  parsed<semantic_map> out;
  if (auto bad = find_invalid_utf8(json_text)) {
    out.errors.push_back(locate(json_text, *bad, "invalid UTF-8 (byte offset " +
                                                     std::to_string(*bad) + ")"));
    return out;
  }
  const char* cell = json_text.data();
  dom_builder builder(json_text, &cell);
  tracking_iterator first{json_text.data(), &cell};
  tracking_iterator last{json_text.data() + json_text.size(), &cell};
  bool ok = false;
  try {
    ok = nlohmann::json::sax_parse(first, last, &builder);
  } catch (const nlohmann::json::exception& e) {
    builder.failed = true;
    builder.error_offset = static_cast<std::size_t>(cell - json_text.data());
    builder.error_message = std::string("JSON error: ") + e.what();
  }
  if (!ok || builder.failed || builder.arena.empty()) {
    out.errors.push_back(locate(json_text, builder.error_offset,
                                builder.error_message.empty() ? "JSON syntax error"
                                                              : builder.error_message));
    return out;
  }
  return validator(json_text, builder.arena, options).run();
}

}  // namespace lang2ltl::maps
