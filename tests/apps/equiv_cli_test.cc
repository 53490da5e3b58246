// SPDX-License-Identifier: MIT
// `lang2ltl equiv`: exit codes, the distinguishing word, batch mode and its errors.
#include "apps/cli_runner.hh"
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace {

// Runs the CLI with `args` (shell words) and optional stdin text.
lang2ltl::test::cli_result run_cli(const std::string& args, const std::string& input = "") {
  char tmpl[] = "/tmp/l2l_equiv_cli_XXXXXX";
  const int fd = mkstemp(tmpl);
  {
    std::ofstream f(tmpl);
    f << input;
  }
  auto r = lang2ltl::test::run_lang2ltl(args + " < " + tmpl + " 2>&1");
  ::close(fd);
  std::remove(tmpl);
  return r;
}

TEST(EquivCli, EquivalentPair) {
  auto r = run_cli("equiv 'F a & F b' '& F b F a'");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "equivalent\n");
  r = run_cli("equiv 'G(a -> F b)' '!F(a & G !b)'");
  EXPECT_EQ(r.status, 0) << r.out;
}

TEST(EquivCli, DifferentPairPrintsWord) {
  auto r = run_cli("equiv 'F a' 'G a'");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(r.out.rfind("not equivalent\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("cycle{"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("first formula only"), std::string::npos) << r.out;
  r = run_cli("equiv --lbt 'U a b' 'F b'");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("second formula only"), std::string::npos) << r.out;
}

TEST(EquivCli, Errors) {
  EXPECT_EQ(run_cli("equiv 'F (' 'a'").status, 2);
  EXPECT_EQ(run_cli("equiv a").status, 2);
  EXPECT_EQ(run_cli("equiv --lbt --infix a a").status, 2);
}

TEST(EquivCli, BatchFromStdin) {
  const std::string input =
      "& F a F b\tF b & F a\n"
      "F a\tG a\n"
      "U ! a b\t!a U b\n"
      "G i a X b\tG(a -> X b)\n"
      "GF a\tG F a & F a\n"
      "a U b\tF b\n";
  auto r = run_cli("equiv --batch -", input);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "1\n0\n1\n1\n1\n0\n");
}

TEST(EquivCli, BatchMalformedLineNamesIt) {
  auto r = run_cli("equiv --batch -", "F a\tF a\nF a G a\nG a\tG a\n");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(":2:"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("1\n"), std::string::npos) << r.out;  // nothing printed before
  r = run_cli("equiv --batch -", "F a\tF a\nF a\t& a\n");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(":2:"), std::string::npos) << r.out;
  EXPECT_EQ(run_cli("equiv --batch /nonexistent/file").status, 2);
}

}  // namespace
