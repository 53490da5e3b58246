# Writes the file IN as a C++ header OUT: `inline constexpr std::string_view serve_page`, in
# namespace lang2ltl::apps. Bytes are written as hex so any content embeds unchanged.
# Usage: cmake -DIN=page.html -DOUT=page.hh -P embed.cmake
file(READ "${IN}" _hex HEX)
string(LENGTH "${_hex}" _n)
math(EXPR _bytes "${_n} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," _chars "${_hex}")
file(WRITE "${OUT}.tmp"
"// Generated from ${IN} by apps/serve/embed.cmake; do not edit.
#pragma once
#include <string_view>
namespace lang2ltl::apps {
inline constexpr char serve_page_bytes[] = {
  ${_chars}'\\0'};
inline constexpr std::string_view serve_page{serve_page_bytes, ${_bytes}};
}  // namespace lang2ltl::apps
")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
