// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/model_summary.hh"

#include <algorithm>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/nlp/channel.hh"
#include "lang2ltl/nlp/pattern_classifier.hh"

namespace lang2ltl::nlp {

namespace {

// Metadata values longer than this, or holding a line break, are tables: counted, not shown.
constexpr std::size_t longest_shown_value = 80;

std::string storage_of(const model::weights& w) {
  bool f16 = false, f32 = false;
  for (const auto& [name, t] : w.tensors)
    (t.stored_as == model::tensor_storage::float16 ? f16 : f32) = true;
  return f16 && f32 ? "mixed" : f16 ? "float16" : "float32";
}

// The number of `metadata_lines` of a value, without making them.
std::size_t line_count(const std::string& value) {
  const auto breaks = static_cast<std::size_t>(std::count(value.begin(), value.end(), '\n'));
  return breaks + (!value.empty() && value.back() != '\n' ? 1 : 0);
}

member_summary describe_member(const model::weights& w) {
  member_summary m;
  if (is_pattern_classifier(w)) {
    m.role = member_summary::kind::pattern_classifier;
  } else if (is_channel_model(w)) {
    m.role = member_summary::kind::channel;
  } else {
    const auto it = w.meta.find("model");
    if (it == w.meta.end() || it->second != "lifted_translator")
      throw error(error::kind::model,
                  "weights: a member that is neither a lifted-translator network, a channel "
                  "network nor a pattern classifier (metadata \"model\" = \"" +
                      (it == w.meta.end() ? std::string() : it->second) + "\")");
  }
  m.parameters = w.num_parameters();
  m.storage = storage_of(w);
  for (const auto& [key, value] : w.meta) {
    if (value.size() > longest_shown_value || value.find('\n') != std::string::npos)
      m.tables[key] = line_count(value);
    else
      m.metadata[key] = value;
  }
  return m;
}

}  // namespace

const char* to_string(member_summary::kind k) noexcept {
  switch (k) {
    case member_summary::kind::translator: return "translator";
    case member_summary::kind::channel: return "channel";
    case member_summary::kind::pattern_classifier: return "pattern_classifier";
  }
  return "translator";
}

model_summary describe_model(const model::weights& w) {
  model_summary s;
  const auto split = w.meta.find("split");
  s.split = split == w.meta.end() ? "" : split->second;
  // the file's metadata and its tensors' shapes and storage, without their values (a copy of
  // those would double a 15 MB file in memory while it loads)
  model::weights outline;
  outline.meta = w.meta;
  for (const auto& [name, t] : w.tensors)
    outline.tensors.emplace(name, model::tensor{t.shape, {}, t.stored_as});
  for (auto& m : model::ensemble_members(std::move(outline))) {
    s.members.push_back(describe_member(m));
    const auto& last = s.members.back();
    s.parameters += last.parameters;
    switch (last.role) {
      case member_summary::kind::translator: ++s.translators; break;
      case member_summary::kind::channel: ++s.channels; break;
      case member_summary::kind::pattern_classifier: s.pattern_classifier = true; break;
    }
  }
  if (s.translators == 0)
    throw error(error::kind::model, "weights: no lifted-translator network in the file");
  return s;
}

}  // namespace lang2ltl::nlp
