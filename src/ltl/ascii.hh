// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Private to the ltl stage: ASCII helpers shared by the parsers and the printers.

#include <cstddef>
#include <string_view>

namespace lang2ltl::ltl::detail {

/// ASCII case-insensitive equality (keywords such as `true`, `xor`).
inline bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z')
      x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z')
      y = static_cast<char>(y - 'A' + 'a');
    if (x != y)
      return false;
  }
  return true;
}

}  // namespace lang2ltl::ltl::detail
