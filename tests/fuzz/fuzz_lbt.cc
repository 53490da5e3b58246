// SPDX-License-Identifier: MIT
// libFuzzer target for the LBT reader: any input must be answered without crashing, and an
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
  const auto r = parse_lbt(text);
  if (!r.ok()) {
    if (r.errors.front().where.begin > size)
      violation("error position out of range", text);
    return 0;
  }
  const formula f = r.value;
  const std::string lbt = to_lbt(f);
  const auto back = parse_lbt(lbt);
  if (!back.ok() || back.value != f)
    violation("to_lbt", lbt);
  const std::string inf = to_infix(f);
  const auto back2 = parse_infix(inf);
  if (!back2.ok() || back2.value != f)
    violation("to_infix", inf);
  // Spot's dispatch must also accept what the LBT reader accepted.
  if (!parse_formula(text).ok())
    violation("parse_formula", text);
  return 0;
}
