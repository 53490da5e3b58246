// SPDX-License-Identifier: MIT
// libFuzzer target for the infix reader (and Spot's dispatch): no crash on any input, and an
// accepted formula must survive both printers exactly (abort otherwise).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/print.hh"

namespace {

[[noreturn]] void violation(const char* what, std::string_view text) {
  std::fprintf(stderr, "round-trip violation (%s) on: %.*s\n", what, static_cast<int>(text.size()),
               text.data());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lang2ltl::ltl;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto any = parse_any(text);
  const auto r = parse_infix(text);
  if (r.ok() != (any.result.ok() && any.used == syntax::infix)) {
    violation("dispatch does not try infix first", text);
  }
  if (!any.result.ok()) {
    if (any.result.errors.front().where.begin > size)
      violation("error position", text);
    return 0;
  }
  const formula f = any.result.value;
  const std::string inf = to_infix(f);
  const auto back = parse_infix(inf);
  if (!back.ok() || back.value != f)
    violation("to_infix", inf);
  const std::string lbt = to_lbt(f);
  const auto back2 = parse_lbt(lbt);
  if (!back2.ok() || back2.value != f)
    violation("to_lbt", lbt);
  return 0;
}
