// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Tokenization of lifted commands (nlp stage) for the lifted translator: lower-casing,
/// contractions, punctuation, placeholder letters -> slot tokens `@0..@15` in order of first
/// mention, and counts (digits, number words, "twice") -> count tokens `#1..#8` in order.
/// Entry points: `tokenize_lifted` and `vocabulary`.

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace lang2ltl::nlp {

/// The placeholder letters of the Lang2LTL convention: a b c d h j k l n o p q r s y z.
std::string_view placeholder_letters() noexcept;

/// True when `word` is one of the placeholder letters.
bool is_placeholder(std::string_view word) noexcept;

/// The most slots (distinct placeholders) and counts a command may carry.
inline constexpr int max_slots = 16;
inline constexpr int max_counts = 8;

/// A command in model tokens, with what the slot and count tokens stand for.
struct tokenized_command {
  std::vector<std::string> tokens;   ///< normalized words, "@i" slots, "#i" counts
  std::vector<std::string> letters;  ///< letters[i]: the placeholder letter slot @i stands for
  std::vector<int> counts;           ///< counts[i]: the number count token #(i+1) stands for
};

/// The value of a number word ("six", "twelve", "twenty one" is two words: only single words),
/// or of a digit string; -1 if `word` is not a number.
int number_value(std::string_view word) noexcept;

/// Tokenizes a lifted command. Never fails: unknown words stay as they are (the vocabulary maps
/// them to `<unk>`), placeholders beyond the 16th and counts beyond the 8th become `<unk>`.
tokenized_command tokenize_lifted(std::string_view command);

/// Token <-> id table with an `<unk>` fallback that first tries light suffix stripping
/// (plural, -ing, -ed), so inflections of known words are not lost.
class vocabulary {
 public:
  static constexpr std::int32_t pad_id = 0;
  static constexpr std::int32_t unk_id = 1;

  vocabulary();  ///< holds <pad> and <unk>
  explicit vocabulary(std::vector<std::string> tokens);  ///< tokens[0..1] must be <pad>, <unk>

  std::int32_t add(std::string_view token);  ///< id of token, added if new
  std::int32_t id(std::string_view token) const;  ///< with the fallback described above
  std::int32_t exact_id(std::string_view token) const;  ///< -1 when absent
  const std::string& token(std::int32_t id) const { return tokens_.at(id); }
  std::size_t size() const noexcept { return tokens_.size(); }
  const std::vector<std::string>& tokens() const noexcept { return tokens_; }

 private:
  std::vector<std::string> tokens_;
  std::unordered_map<std::string, std::int32_t> ids_;
};

}  // namespace lang2ltl::nlp
