// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The lifted translator's output language (nlp stage): a prefix program over pattern macros
/// (`visit @0 @1 ;`, `upper_restricted_avoidance @0 #1`), raw LTL operators (`& | ! X F G U W M
/// R i e`), slot tokens and count tokens. `program_grammar` is the automaton that constrains
/// decoding to complete programs; `expand_program` turns one into dataset-exact LBT.
/// docs/training.md describes the language.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/nlp/tokenizer.hh"

namespace lang2ltl::nlp {

/// The fixed output vocabulary, in id order: <pad> <s> </s>, the operators, @0..@15, #1..#8,
/// =1..=5 (literal counts), ";" (end of a macro's place list), the 15 macro names, then
/// `reversed_token`. A model trained before that last token was added knows every token but it
/// and still loads (its program vocabulary is a prefix of this one).
std::span<const std::string_view> program_tokens() noexcept;

/// Opens a macro's place list that is written in mention order but means the reverse order:
/// `ordered_visit reversed @0 @1 @2 ;` is `ordered_visit @2 @1 @0 ;` ("go to @0, but only after
/// @1, and that only after @2"). A reversed list has at least two places.
inline constexpr std::string_view reversed_token = "reversed";

/// Id of a program token; -1 if it is not one.
std::int32_t program_token_id(std::string_view token) noexcept;

inline constexpr std::int32_t program_pad = 0;
inline constexpr std::int32_t program_bos = 1;
inline constexpr std::int32_t program_eos = 2;

/// The 15 pattern names of the dataset (also the macro tokens).
std::span<const std::string_view> pattern_names() noexcept;

/// The LBT formula of one pattern instance, exactly as the dataset writes it. `props` are the
/// places (one for restricted avoidances), `count` the visit count of restricted avoidances.
/// Throws std::invalid_argument on an unknown pattern or a wrong number of places.
std::string expand_pattern(std::string_view pattern, std::span<const std::string> props,
                           int count = 0);

/// The type-constraining automaton: which program token may come next so that the program can
/// still be completed within `max_length` tokens (which also bounds its depth). With
/// `cover_slots`, a program must also use every slot the command offers: every placeholder a
/// command mentions names a place its formula constrains (true of every row of the human
/// dataset), so a token after which some offered slot could no longer fit is not allowed
/// (unless `max_length` cannot hold them all, when only types are constrained).
class program_grammar {
 public:
  /// `n_slots` / `n_counts`: the slot and count tokens the command offers (a command without
  /// placeholders still offers @0).
  program_grammar(int n_slots, int n_counts, int max_length = 96, bool cover_slots = false);

  bool allows(std::int32_t token) const;
  /// Appends an allowed token; throws std::invalid_argument for a token `allows` rejects.
  void push(std::int32_t token);
  /// True when the program is complete (then only </s> is allowed).
  bool complete() const noexcept { return stack_.empty(); }
  int length() const noexcept { return length_; }

 private:
  enum class need : std::uint8_t { expr, slot, count, list };
  struct frame {
    need what;
    int have = 0;  // places so far (list)
    int min = 0;   // least places (list)
    bool reversed = false;  // the list opened with `reversed_token`
  };
  int min_completion(const std::vector<frame>& st) const;
  bool allowed_by_types(std::int32_t token) const;
  void advance(std::int32_t token);
  bool can_cover_unused_slots() const;

  std::vector<frame> stack_;
  int n_slots_, n_counts_, max_length_, length_ = 0;
  bool finished_ = false;
  bool cover_slots_ = false;
  std::uint32_t used_slots_ = 0;  ///< bit i: @i occurs in the program so far
};

/// Expands a complete program (token strings, without <s> / </s>) to LBT, slot @i becoming
/// `cmd.letters[i]` and count #i `cmd.counts[i-1]`. Diagnostics for incomplete or ill-typed
/// programs (never produced by constrained decoding).
parsed<std::string> expand_program(std::span<const std::string> program,
                                   const tokenized_command& cmd);

/// How training targets are written.
enum class target_style : std::uint8_t {
  macro,  ///< a macro wherever a subformula is a pattern instance, raw operators elsewhere
  raw,    ///< raw operators only (counts cannot be lifted)
};

/// The program for a gold LBT formula over the command's letters, or nothing when the formula
/// uses a letter the command does not mention or a count it cannot express. `hint` (a pattern
/// name) is tried first when several macros fit a subformula (e.g. `F a`). A restricted
/// avoidance whose count the command does not name but whose count plus or minus one it does
/// keeps that number's token: "you can not visit a 8 or more times" (at most 7) is
/// `! lower_restricted_avoidance @0 #1`, "visit a more than 9 times" (at least 10) is one more
/// visit, `F & @0 U @0 & ! @0 U ! @0`, before `lower_restricted_avoidance @0 #1`, so that the
/// translation holds for any number, not only those a literal (`=1` .. `=5`) can write.
std::optional<std::vector<std::string>> program_for_formula(std::string_view ltl,
                                                            const tokenized_command& cmd,
                                                            target_style style,
                                                            std::string_view hint = {});

/// The same program with every macro place list of two or more places whose slots fall
/// strictly (`@3 @2 @0`) written in rising order behind `reversed_token`; it expands to the same
/// formula. A target style for chains told against their order: the network then writes a list
/// the same way at every length and in either direction, and only decides the direction.
std::vector<std::string> mark_reversed_lists(std::span<const std::string> program);

}  // namespace lang2ltl::nlp
