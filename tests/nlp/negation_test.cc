// SPDX-License-Identifier: MIT
// Words of negation and avoidance: what counts, in which inflection, and what does not.
#include "lang2ltl/nlp/negation.hh"

#include <gtest/gtest.h>

namespace lang2ltl::nlp {
namespace {

TEST(Negation, NegationsAvoidancesProhibitionsAndExceptionsCount) {
  for (const char* c : {"never go to a",
                        "do not visit a",
                        "don't go to a",
                        "you can't go to a",
                        "you cannot go to a",
                        "you won\u2019t enter a",
                        "avoid a",
                        "keep avoiding a and b",
                        "stay away from a",
                        "steer clear of a",
                        "keep out of a",
                        "a is off limits",
                        "visiting a is forbidden",
                        "a is prohibited",
                        "a is barred",
                        "skip a",
                        "bypass a",
                        "go anywhere but a",
                        "go anywhere except a",
                        "go anywhere other than a",
                        "go to b without passing a",
                        "a must be evaded",
                        "NEVER go to a",
                        "Avoidance of a"}) {
    EXPECT_TRUE(says_negation(c)) << c;
  }
}

TEST(Negation, PermissionsAndVisitsDoNot) {
  for (const char* c :
       {"you can go to a or b", "visit a", "go to a and stay there", "you may enter a", "stop by a",
        "go to a , then b", "", "tonight", "nothingness aside , go to a"}) {
    EXPECT_FALSE(says_negation(c)) << c;
  }
}

}  // namespace
}  // namespace lang2ltl::nlp
