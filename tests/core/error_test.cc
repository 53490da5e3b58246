// SPDX-License-Identifier: MIT
#include "lang2ltl/core/error.hh"

#include <gtest/gtest.h>

#include "lang2ltl/core/utf8.hh"

namespace lang2ltl {
namespace {

TEST(Diagnostic, RendersOneBasedColumnAndLine) {
  EXPECT_EQ(to_string(diagnostic{{4, 5, 0}, "unexpected ')'"}), "col 5: unexpected ')'");
  EXPECT_EQ(to_string(diagnostic{{0, 1, 3}, "bad"}), "line 3, col 1: bad");
}

TEST(Parsed, OkOnlyWithoutErrors) {
  parsed<int> p{7, {}};
  EXPECT_TRUE(p.ok());
  p.errors.push_back({{1, 2, 0}, "x"});
  p.errors.push_back({{2, 3, 0}, "y"});
  EXPECT_FALSE(p.ok());
  EXPECT_EQ(p.message(), "col 2: x; col 3: y");
}

TEST(Error, CarriesKind) {
  try {
    report_limit_error("too big");
    FAIL();
  } catch (const error& e) {
    EXPECT_EQ(e.which(), error::kind::limit);
    EXPECT_STREQ(e.what(), "too big");
  }
}

TEST(Utf8, AcceptsValidRejectsInvalid) {
  EXPECT_FALSE(find_invalid_utf8("go to the caf\xc3\xa9").has_value());
  EXPECT_FALSE(find_invalid_utf8("\xf0\x9f\x98\x80").has_value());
  EXPECT_EQ(find_invalid_utf8("ab\xff"), 2u);
  EXPECT_EQ(find_invalid_utf8("a\xc0\xaf"), 1u);       // overlong '/'
  EXPECT_EQ(find_invalid_utf8("\xed\xa0\x80"), 0u);    // surrogate
  EXPECT_EQ(find_invalid_utf8("x\xe2\x82"), 1u);       // truncated
  EXPECT_EQ(find_invalid_utf8("\xf4\x90\x80\x80"), 0u);  // > U+10FFFF
}

}  // namespace
}  // namespace lang2ltl
