// SPDX-License-Identifier: MIT
#include "lang2ltl/data/jsonl.hh"

#include <nlohmann/json.hpp>

namespace lang2ltl::data {

using nlohmann::json;

std::vector<std::string> pattern_labels(std::string_view t) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= t.size()) {
    std::size_t plus = t.find('+', start);
    if (plus == std::string_view::npos) plus = t.size();
    if (plus > start) out.emplace_back(t.substr(start, plus - start));
    start = plus + 1;
  }
  return out;
}

record to_record(const lifted_example& e, std::string_view source) {
  record r;
  r.text = e.utterance;
  r.ltl = e.ltl;
  r.lifted_text = e.utterance;
  r.lifted_ltl = e.ltl;
  r.pattern_type = e.pattern_type;
  r.props = e.props;
  r.source = std::string(source);
  r.csv_row = e.csv_row;
  return r;
}

lifted_example to_lifted_example(const record& r) {
  lifted_example e;
  e.pattern_type = r.pattern_type;
  e.props = r.props;
  e.utterance = r.lifted_text.empty() ? r.text : r.lifted_text;
  e.ltl = r.lifted_ltl.empty() ? r.ltl : r.lifted_ltl;
  e.csv_row = r.csv_row;
  return e;
}

std::string to_json_line(const record& r) {
  json j = json::object();
  j["text"] = r.text;
  j["ltl"] = r.ltl;
  if (!r.lifted_text.empty()) j["lifted_text"] = r.lifted_text;
  if (!r.lifted_ltl.empty()) j["lifted_ltl"] = r.lifted_ltl;
  if (!r.pattern_type.empty()) {
    j["pattern_type"] = r.pattern_type;
    j["patterns"] = pattern_labels(r.pattern_type);
  }
  if (!r.props.empty()) j["props"] = r.props;
  if (!r.spans.empty()) {
    json spans = json::array();
    for (const auto& s : r.spans) spans.push_back({{"begin", s.begin}, {"end", s.end}, {"prop", s.prop}});
    j["spans"] = std::move(spans);
  }
  if (!r.groundings.empty()) j["groundings"] = r.groundings;
  if (!r.source.empty()) j["source"] = r.source;
  if (r.csv_row >= 0) j["csv_row"] = r.csv_row;
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

namespace {

/// Reads field `key` of `j` into `out` if present; false (with a diagnostic) on a wrong type.
bool get_string(const json& j, const char* key, std::string& out, std::vector<diagnostic>& errs,
                const text_span& at, bool required) {
  auto it = j.find(key);
  if (it == j.end()) {
    if (required) errs.push_back({at, std::string("missing field \"") + key + "\""});
    return !required;
  }
  if (!it->is_string()) {
    errs.push_back({at, std::string("field \"") + key + "\" must be a string"});
    return false;
  }
  out = it->get<std::string>();
  return true;
}

}  // namespace

parsed<record> parse_json_line(std::string_view line, std::size_t line_no) {
  parsed<record> res;
  const text_span at{0, line.size(), line_no};
  json j;
  try {
    j = json::parse(line);
  } catch (const json::parse_error& e) {
    res.errors.push_back({{e.byte > 0 ? e.byte - 1 : 0, line.size(), line_no},
                          std::string("not valid JSON: ") + e.what()});
    return res;
  }
  if (!j.is_object()) {
    res.errors.push_back({at, "a record must be a JSON object"});
    return res;
  }
  record& r = res.value;
  auto& errs = res.errors;
  get_string(j, "text", r.text, errs, at, true);
  get_string(j, "ltl", r.ltl, errs, at, true);
  get_string(j, "lifted_text", r.lifted_text, errs, at, false);
  get_string(j, "lifted_ltl", r.lifted_ltl, errs, at, false);
  get_string(j, "pattern_type", r.pattern_type, errs, at, false);
  get_string(j, "source", r.source, errs, at, false);
  if (r.pattern_type.empty()) {
    if (auto it = j.find("patterns"); it != j.end() && it->is_array()) {
      for (const auto& p : *it) {
        if (!p.is_string()) continue;
        if (!r.pattern_type.empty()) r.pattern_type += '+';
        r.pattern_type += p.get<std::string>();
      }
    }
  }
  if (auto it = j.find("props"); it != j.end()) {
    if (!it->is_array()) {
      errs.push_back({at, "field \"props\" must be an array of strings"});
    } else {
      for (const auto& p : *it) {
        if (!p.is_string()) {
          errs.push_back({at, "field \"props\" must be an array of strings"});
          break;
        }
        r.props.push_back(p.get<std::string>());
      }
    }
  }
  if (auto it = j.find("spans"); it != j.end()) {
    if (!it->is_array()) {
      errs.push_back({at, "field \"spans\" must be an array"});
    } else {
      for (const auto& s : *it) {
        if (!s.is_object() || !s.contains("begin") || !s.contains("end") ||
            !s["begin"].is_number_unsigned() || !s["end"].is_number_unsigned() ||
            (s.contains("prop") && !s["prop"].is_string())) {
          errs.push_back({at, "a span must be {\"begin\": N, \"end\": N, \"prop\": \"x\"}"});
          break;
        }
        text_ref ref{s["begin"].get<std::size_t>(), s["end"].get<std::size_t>(),
                     s.value("prop", std::string())};
        if (ref.begin > ref.end || ref.end > r.text.size()) {
          errs.push_back({at, "span [" + std::to_string(ref.begin) + ", " +
                                  std::to_string(ref.end) + ") lies outside the text"});
          break;
        }
        r.spans.push_back(std::move(ref));
      }
    }
  }
  if (auto it = j.find("groundings"); it != j.end()) {
    if (!it->is_object()) {
      errs.push_back({at, "field \"groundings\" must be an object {prop: landmark}"});
    } else {
      for (const auto& [k, v] : it->items()) {
        if (!v.is_string()) {
          errs.push_back({at, "grounding of \"" + k + "\" must be a string"});
          break;
        }
        r.groundings[k] = v.get<std::string>();
      }
    }
  }
  if (auto it = j.find("csv_row"); it != j.end()) {
    if (!it->is_number_integer()) {
      errs.push_back({at, "field \"csv_row\" must be an integer"});
    } else {
      r.csv_row = it->get<int>();
    }
  }
  return res;
}

parsed<std::vector<record>> parse_jsonl(std::string_view text) {
  parsed<std::vector<record>> res;
  std::size_t pos = 0, line_no = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;
    auto one = parse_json_line(line, line_no);
    if (one.ok()) {
      res.value.push_back(std::move(one.value));
    } else {
      // Columns stay relative to the line, as to_string(diagnostic) prints them.
      for (auto& d : one.errors) res.errors.push_back(std::move(d));
    }
  }
  return res;
}

}  // namespace lang2ltl::data
