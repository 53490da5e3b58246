// SPDX-License-Identifier: MIT
#include "macro_factors.hh"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <string_view>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/ltl/formula.hh"
#include "lang2ltl/ltl/patterns.hh"
#include "lang2ltl/nlp/program.hh"

namespace lang2ltl::training {

namespace {

// The operator of a node as a factor word; propositions are all "ap".
std::string op_word(const ltl::formula& f) {
  return f.is_ap() ? std::string("ap") : std::string(ltl::op_name(f.kind()));
}

void collect_operators(const ltl::formula& f, std::set<std::string>& out) {
  if (!f.is_ap()) out.insert("has:" + op_word(f));
  for (const auto& child : f.children()) {
    out.insert(op_word(f) + ">" + op_word(child));
    collect_operators(child, out);
  }
}

std::set<std::string> pattern_factor_names(ltl::pattern p) {
  const auto a = ltl::arity(p);
  std::vector<ltl::formula> props;
  const std::size_t n = a.kind == ltl::arity_kind::list ? 3 : a.kind == ltl::arity_kind::pair ? 2 : 1;
  for (std::size_t i = 0; i < n; ++i) props.push_back(ltl::formula::ap(ltl::placeholder(i)));
  const auto f = ltl::instantiate_formula(p, props, a.kind == ltl::arity_kind::counted ? 2 : 0);
  std::set<std::string> out{"root:" + op_word(f)};
  collect_operators(f, out);
  return out;
}

}  // namespace

program_factors macro_factors(bool operators_as_tokens) {
  program_factors pf;
  std::map<std::string, int> id;
  auto factor = [&](const std::string& name) {
    auto [it, fresh] = id.emplace(name, static_cast<int>(pf.names.size()));
    if (fresh) pf.names.push_back(name);
    return it->second;
  };
  for (auto token : nlp::program_tokens()) {
    std::vector<int> ids;
    if (auto p = ltl::pattern_from_name(token)) {
      for (const auto& name : pattern_factor_names(*p)) {
        if (operators_as_tokens && name.rfind("has:", 0) == 0) {
          std::string op = name.substr(4);
          if (op == "->") op = "i";
          if (op == "<->") op = "e";
          ids.push_back(factor("token:" + op));
        } else {
          ids.push_back(factor("macro:" + name));
        }
      }
    } else {
      ids.push_back(factor("token:" + std::string(token)));
    }
    pf.of_token.push_back(std::move(ids));
  }
  return pf;
}

void add_open_bias(model::weights& w, float delta, const std::vector<std::string>& tokens) {
  const bool ensemble = w.meta.count("ensemble") > 0;
  auto members = model::ensemble_members(model::weights(w));  // w stays as it was on an error
  std::ostringstream record;
  record << delta;
  for (const auto& t : tokens) record << ' ' << t;
  for (auto& m : members) {
    if (m.meta.count("open_bias"))
      throw error(error::kind::input, "open bias: the model already has one (" + m.meta.at("open_bias") + ")");
    std::vector<std::string> vocab;
    std::istringstream in(m.meta_at("program_vocab"));
    for (std::string l; std::getline(in, l);) vocab.push_back(l);
    auto bias = m.tensors.find("out.bias");
    if (bias == m.tensors.end() || bias->second.numel() != static_cast<std::int64_t>(vocab.size()))
      throw error(error::kind::model, "open bias: no out.bias of the program vocabulary's size");
    for (const auto& t : tokens) {
      auto it = std::find(vocab.begin(), vocab.end(), t);
      if (it == vocab.end()) throw error(error::kind::input, "open bias: '" + t + "' is not a program token");
      bias->second.data[static_cast<std::size_t>(it - vocab.begin())] += delta;
    }
    m.meta["open_bias"] = record.str();
  }
  w = ensemble ? model::make_ensemble(std::move(members)) : std::move(members.front());
}

}  // namespace lang2ltl::training
