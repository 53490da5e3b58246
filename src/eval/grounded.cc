// SPDX-License-Identifier: MIT
#include "lang2ltl/eval/grounded.hh"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "lang2ltl/maps/semantic_map.hh"

namespace lang2ltl::eval {

namespace {

double ratio(std::size_t n, std::size_t of) {
  return of ? 100.0 * n / of : 0.0;
}

std::string pct(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

// Renames every proposition through base_proposition_name (memoized per call).
ltl::formula normalize(ltl::formula f, std::unordered_map<ltl::formula, ltl::formula>& memo) {
  if (auto it = memo.find(f); it != memo.end())
    return it->second;
  ltl::formula out = f;
  if (f.is_ap()) {
    auto name = maps::base_proposition_name(f.ap_name());
    out = ltl::formula::ap(name.empty() ? f.ap_name() : name);
  } else if (f.num_children() > 0) {
    std::vector<ltl::formula> kids;
    kids.reserve(f.num_children());
    for (auto c : f.children()) kids.push_back(normalize(c, memo));
    out = ltl::formula::make(f.kind(), std::move(kids));
  }
  memo.emplace(f, out);
  return out;
}

bool is_pronoun(std::string_view text) {
  std::string w(text);
  for (auto& ch : w) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return w == "it" || w == "them" || w == "there";
}

nlohmann::json counts_json(const grounded_counts& c) {
  return {{"commands", c.commands},
          {"rer_correct", c.rer_correct},
          {"rer_accuracy", c.rer_accuracy()},
          {"spans", c.spans},
          {"spans_found", c.spans_found},
          {"reg_correct", c.reg_correct},
          {"reg_accuracy", c.reg_accuracy()},
          {"reg_accuracy_given_rer", c.reg_accuracy_given_rer()},
          {"system_correct", c.system_correct},
          {"system_accuracy", c.system_accuracy()},
          {"syntax_errors", c.syntax_errors},
          {"abstained", c.abstained}};
}

template <class Map>
void table(std::ostream& os, std::string_view key, const Map& m) {
  os << "| " << key << " | commands | RER | REG (all gold spans) | REG (spans found) | system |\n";
  os << "|---|---:|---:|---:|---:|---:|\n";
  for (const auto& [k, c] : m) {
    os << "| " << k << " | " << c.commands << " | " << pct(c.rer_accuracy()) << " | "
       << pct(c.reg_accuracy()) << " | " << pct(c.reg_accuracy_given_rer()) << " | "
       << pct(c.system_accuracy()) << " |\n";
  }
  os << "\n";
}

}  // namespace

grounded_counts& grounded_counts::operator+=(const grounded_counts& o) {
  commands += o.commands;
  rer_correct += o.rer_correct;
  spans += o.spans;
  reg_correct += o.reg_correct;
  spans_found += o.spans_found;
  system_correct += o.system_correct;
  syntax_errors += o.syntax_errors;
  abstained += o.abstained;
  return *this;
}

double grounded_counts::rer_accuracy() const noexcept {
  return ratio(rer_correct, commands);
}

double grounded_counts::reg_accuracy() const noexcept {
  return ratio(reg_correct, spans);
}

double grounded_counts::reg_accuracy_given_rer() const noexcept {
  return ratio(reg_correct, spans_found);
}

double grounded_counts::system_accuracy() const noexcept {
  return ratio(system_correct, commands);
}

parsed<std::vector<system_output>> parse_system_outputs(std::string_view text) {
  parsed<std::vector<system_output>> out;
  std::size_t line_no = 0, pos = 0;
  while (pos <= text.size()) {
    auto nl = text.find('\n', pos);
    if (nl == std::string_view::npos)
      nl = text.size();
    auto line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) {
      if (nl == text.size())
        break;
      continue;
    }
    auto fail = [&](const std::string& m) { out.errors.push_back({{0, line.size(), line_no}, m}); };
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
      fail("not a JSON object");
      continue;
    }
    system_output o;
    if (j.contains("ltl") && j["ltl"].is_null()) {
      o.abstained = true;  // the system said it could not ground the command
    } else if (!j.contains("ltl") || !j["ltl"].is_string()) {
      fail("missing field \"ltl\" (a formula, or null when the system gives none)");
      continue;
    } else {
      o.ltl = j["ltl"].get<std::string>();
    }
    if (j.contains("command") && j["command"].is_string())
      o.command = j["command"];
    bool bad = false;
    if (j.contains("spans")) {
      if (!j["spans"].is_array()) {
        fail("\"spans\" is not an array");
        continue;
      }
      for (const auto& s : j["spans"]) {
        if (!s.is_object() || !s.contains("start") || !s.contains("end")
            || !s["start"].is_number_unsigned() || !s["end"].is_number_unsigned()) {
          fail("a span needs unsigned \"start\" and \"end\"");
          bad = true;
          break;
        }
        output_span sp;
        sp.begin = s["start"].get<std::size_t>();
        sp.end = s["end"].get<std::size_t>();
        if (s.contains("landmark") && s["landmark"].is_string())
          sp.landmark = s["landmark"];
        sp.pronoun = s.contains("kind") && s["kind"] == "pronoun";
        o.spans.push_back(std::move(sp));
      }
    }
    if (!bad)
      out.value.push_back(std::move(o));
    if (nl == text.size())
      break;
  }
  return out;
}

grounded_result evaluate_grounded(std::span<const data::record> gold,
                                  std::span<const system_output> outputs, scorer& s) {
  if (gold.size() != outputs.size()) {
    throw std::invalid_argument("evaluate_grounded: " + std::to_string(outputs.size())
                                + " outputs for " + std::to_string(gold.size()) + " commands");
  }
  for (std::size_t i = 0; i < gold.size(); ++i) {
    if (!outputs[i].command.empty() && outputs[i].command != gold[i].text) {
      report_input_error("output " + std::to_string(i + 1) + " is for \"" + outputs[i].command
                         + "\", but gold command " + std::to_string(i + 1) + " is \"" + gold[i].text
                         + "\"");
    }
  }
  // Both formulas get their propositions renamed, then go through the scorer's memo.
  std::unordered_map<ltl::formula, ltl::formula> memo;
  grounded_result res;
  for (std::size_t i = 0; i < gold.size(); ++i) {
    const auto& g = gold[i];
    const auto& o = outputs[i];
    grounded_counts c;
    c.commands = 1;
    // RER compares referring expressions: pronouns (gold "it" spans, spans the system marks
    // as pronouns) are left out of the span sets, but still count for REG.
    std::set<std::pair<std::size_t, std::size_t>> gs, ps;
    for (const auto& sp : g.spans)
      if (!is_pronoun(std::string_view(g.text).substr(sp.begin, sp.end - sp.begin)))
        gs.insert({sp.begin, sp.end});
    std::map<std::pair<std::size_t, std::size_t>, std::string> found;
    for (const auto& sp : o.spans) {
      if (!sp.pronoun) ps.insert({sp.begin, sp.end});
      found.emplace(std::pair{sp.begin, sp.end}, sp.landmark);
    }
    c.rer_correct = gs == ps ? 1 : 0;
    for (const auto& sp : g.spans) {
      ++c.spans;
      auto it = found.find({sp.begin, sp.end});
      if (it == found.end())
        continue;
      ++c.spans_found;
      auto key = g.groundings.find(sp.prop);
      if (key != g.groundings.end() && key->second == it->second)
        ++c.reg_correct;
    }
    auto gf = s.read(g.ltl);
    if (!gf)
      report_input_error("gold formula of command " + std::to_string(i + 1)
                         + " does not parse: " + g.ltl);
    std::optional<ltl::formula> pf;
    if (!o.abstained) pf = s.read(o.ltl);
    if (o.abstained) {
      c.abstained = 1;
    } else if (!pf) {
      c.syntax_errors = 1;
    } else {
      const auto a = normalize(*pf, memo);
      const auto b = normalize(*gf, memo);
      c.system_correct = s.equivalent(a, b) ? 1 : 0;
    }
    res.total += c;
    res.by_num_spans[g.spans.size()] += c;
    res.by_pattern[g.pattern_type.empty() ? std::string("(none)") : g.pattern_type] += c;
    res.by_source[g.source.empty() ? std::string("(none)") : g.source] += c;
  }
  return res;
}

void print_markdown(std::ostream& os, const grounded_result& r) {
  const auto& t = r.total;
  os << "# Grounded evaluation\n\n";
  os << "| commands | RER accuracy | REG accuracy (all gold spans) | REG accuracy (spans found) "
        "| whole-system accuracy | syntax errors | no formula given |\n"
        "|---:|---:|---:|---:|---:|---:|---:|\n";
  os << "| " << t.commands << " | " << pct(t.rer_accuracy()) << " | " << pct(t.reg_accuracy())
     << " | " << pct(t.reg_accuracy_given_rer()) << " | " << pct(t.system_accuracy()) << " | "
     << t.syntax_errors << " | " << t.abstained << " |\n\n";
  os << "## By number of referring expressions\n\n";
  table(os, "spans", r.by_num_spans);
  os << "## By pattern\n\n";
  table(os, "pattern", r.by_pattern);
  os << "## By source\n\n";
  table(os, "source", r.by_source);
  if (!r.command.empty())
    os << "command: `" << r.command << "`\n";
}

std::string to_json(const grounded_result& r) {
  nlohmann::json j;
  j["format"] = "lang2ltl-eval-grounded";
  j["format_version"] = 1;
  j["command"] = r.command;
  j["total"] = counts_json(r.total);
  nlohmann::json a = nlohmann::json::object(), b = nlohmann::json::object(),
                 c = nlohmann::json::object();
  for (const auto& [k, v] : r.by_num_spans) a[std::to_string(k)] = counts_json(v);
  for (const auto& [k, v] : r.by_pattern) b[k] = counts_json(v);
  for (const auto& [k, v] : r.by_source) c[k] = counts_json(v);
  j["by_num_spans"] = a;
  j["by_pattern"] = b;
  j["by_source"] = c;
  return j.dump(2) + "\n";
}

}  // namespace lang2ltl::eval
