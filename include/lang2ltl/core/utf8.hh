// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// UTF-8 validation (core stage): every text that enters the library is checked here first, so
/// later stages can assume well-formed UTF-8.

#include <cstddef>
#include <optional>
#include <string_view>

namespace lang2ltl {

/// Returns the byte offset of the first invalid UTF-8 sequence, or nullopt when `text` is valid
/// (overlong forms, surrogates and code points above U+10FFFF are invalid).
std::optional<std::size_t> find_invalid_utf8(std::string_view text) noexcept;

}  // namespace lang2ltl
