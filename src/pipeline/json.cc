// SPDX-License-Identifier: MIT
#include "lang2ltl/pipeline/json.hh"

#include <nlohmann/json.hpp>

#include "lang2ltl/ltl/print.hh"

namespace lang2ltl::pipeline {

namespace {

using nlohmann::json;

/// Code points before byte offset `byte` of `s` (UTF-8 continuation bytes not counted).
std::size_t char_offset(const std::string& s, std::size_t byte) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < byte && i < s.size(); ++i)
    if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) ++n;
  return n;
}

json strings(const std::vector<std::string>& xs) {
  json j = json::array();
  for (const auto& x : xs) j.push_back(x);
  return j;
}

const char* grounding_status(const translation& t) {
  if (t.grounded()) return "grounded";
  if (t.places.empty()) return "no_places";
  for (const auto& p : t.places)
    if (p.status == place_status::ambiguous) return "ambiguous";
  for (const auto& p : t.places)
    if (p.status == place_status::unknown) return "unknown";
  return "failed";
}

// The lifted translation's other readings, best first.
json alternatives_json(const nlp::lifted_translation& t) {
  auto out = json::array();
  for (const auto& a : t.alternatives) out.push_back({{"ltl", a.ltl}, {"log_prob", a.log_prob}});
  return out;
}

json other_reading_json(const translation& t) {
  if (!t.other_reading) return nullptr;
  const auto& r = *t.other_reading;
  return {{"ltl", ltl::to_lbt(r.formula)},
          {"infix", ltl::to_infix(r.formula)},
          {"explanation", r.explanation},
          {"margin", r.margin}};
}

json translation_object(const translation& t) {
  json spans = json::array();
  for (const auto& p : t.places) {
    json s{{"text", p.span.text},
           {"start", p.span.begin},
           {"end", p.span.end},
           {"char_start", char_offset(t.command, p.span.begin)},
           {"char_end", char_offset(t.command, p.span.end)},
           {"kind", p.span.kind == nlp::rer::span_kind::pronoun ? "pronoun" : "expression"},
           {"placeholder", p.placeholder},
           {"status", to_string(p.status)},
           {"landmark", p.landmark.empty() ? json(nullptr) : json(p.landmark)},
           {"proposition", p.proposition.empty() ? json(nullptr) : json(p.proposition)},
           {"score", p.score},
           {"margin", p.margin},
           {"confidence", p.span.confidence},
           {"unsure", p.span.unsure}};
    s["runner_up"] = p.runner_up ? json{{"landmark", p.runner_up->key},
                                        {"proposition", p.runner_up->proposition},
                                        {"score", p.runner_up->score}}
                                 : json(nullptr);
    if (p.span.kind == nlp::rer::span_kind::pronoun) s["antecedent"] = p.span.antecedent;
    if (!p.candidates.empty()) s["candidates"] = strings(p.candidates);
    spans.push_back(std::move(s));
  }
  json props = json::object();
  for (const auto& [prop, key] : t.propositions) props[prop] = key;
  return json{{"command", t.command},
              {"grounding", grounding_status(t)},
              {"ltl", t.formula ? json(ltl::to_lbt(*t.formula)) : json(nullptr)},
              {"infix", t.formula ? json(ltl::to_infix(*t.formula)) : json(nullptr)},
              {"propositions", props},
              {"spans", spans},
              {"lifted",
               {{"command", t.lifted_command},
                {"ltl", t.lifted.ltl},
                {"program", strings(t.lifted.program)},
                {"log_prob", t.lifted.log_prob},
                {"alternatives", alternatives_json(t.lifted)},
                {"clauses", strings(t.lifted.clauses)},
                {"sentence_ltl", t.lifted.clauses.empty() ? json(nullptr) : json(t.lifted.sentence_ltl)},
                {"sentence_margin",
                 t.lifted.clauses.empty() ? json(nullptr) : json(t.lifted.sentence_margin)}}},
              {"patterns", strings(t.patterns)},
              {"pattern_shape", t.pattern_shape},
              {"explanation", t.explanation},
              {"other_reading", other_reading_json(t)},
              {"warnings", strings(t.warnings)}};
}

}  // namespace

std::string translation_json(const translation& t) { return translation_object(t).dump(); }

std::string plan_json(const maps::semantic_map& map, ltl::formula f,
                      const planning::plan_result& r, const std::string& steps,
                      const translation* t) {
  json j = t ? translation_object(*t) : json::object();
  if (!t) {
    json props = json::object();
    for (auto ap : f.atomic_propositions()) {
      auto l = map.find_proposition(ap.ap_name());
      props[ap.ap_name()] = l ? json(map.landmarks()[*l].key) : json(nullptr);
    }
    j["ltl"] = ltl::to_lbt(f);
    j["infix"] = ltl::to_infix(f);
    j["propositions"] = props;
  }
  json visits = json::array();
  for (const auto& v : r.visits) {
    visits.push_back({{"landmark", v.landmark}, {"proposition", v.proposition}, {"node", v.node},
                      {"position", v.position}, {"in_cycle", v.in_cycle}});
  }
  json conflict = json::array(), conflict_infix = json::array();
  for (auto c : r.conflict) {
    conflict.push_back(ltl::to_lbt(c));
    conflict_infix.push_back(ltl::to_infix(c));
  }
  j["status"] = planning::to_string(r.outcome);
  j["map"] = map.name();
  j["steps_semantics"] = steps;
  j["prefix"] = strings(r.prefix);
  j["cycle"] = strings(r.cycle);
  j["visits"] = visits;
  j["reason"] = r.reason;
  j["cause"] = planning::to_string(r.why);
  j["conflict"] = conflict;
  j["conflict_infix"] = conflict_infix;
  j["conflict_minimal"] = r.conflict_minimal;
  j["obstacles"] = strings(r.obstacles);
  j["missing_propositions"] = strings(r.missing_propositions);
  json warnings = j.contains("warnings") ? j["warnings"] : json::array();
  for (const auto& w : r.warnings) warnings.push_back(w);
  j["warnings"] = warnings;
  if (r.ok()) {
    j["length"] = r.steps();
    j["optimal"] = r.optimal;
    if (map.has_graph()) {
      json xy = json::array();
      const auto& g = map.graph();
      auto add = [&](const std::vector<std::uint32_t>& nodes) {
        for (auto v : nodes) {
          const auto& n = g.at(v);
          xy.push_back(n.xy ? json::array({(*n.xy)[0], (*n.xy)[1]}) : json(nullptr));
        }
      };
      add(r.prefix_nodes);
      add(r.cycle_nodes);
      j["xy"] = xy;
    }
  }
  return j.dump();
}

std::string ungrounded_plan_json(const translation& t) {
  json j = translation_object(t);
  j["status"] = "ungrounded";
  j["reason"] = t.places.empty() ? "the command names no place to plan for"
                                 : "not every place of the command could be grounded on this map "
                                   "(see \"spans\": ambiguous or unknown)";
  return j.dump();
}

std::string model_json(const nlp::model_summary& s) {
  json members = json::array();
  for (const auto& m : s.members)
    members.push_back({{"kind", nlp::to_string(m.role)},
                       {"parameters", m.parameters},
                       {"storage", m.storage},
                       {"metadata", m.metadata},
                       {"tables", m.tables}});
  return json{{"split", s.split},
              {"parameters", s.parameters},
              {"translators", s.translators},
              {"channels", s.channels},
              {"pattern_classifier", s.pattern_classifier},
              {"members", members}}
      .dump();
}

std::string error_json(const std::string& message, const std::string& kind) {
  return json{{"error", message}, {"kind", kind}}.dump();
}

}  // namespace lang2ltl::pipeline
