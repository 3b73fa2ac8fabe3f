// The CLI's contract common to all subcommands: help, version, exit statuses.
#include "cli_runner.hpp"
#include <gtest/gtest.h>

namespace mcid::test {

TEST(Cli, HelpListsEveryCommand) {
  const auto r = runMcid("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* c : {"inspect", "dynamics", "qp", "bench", "cfr", "run"})
    EXPECT_NE(r.out.find(c), std::string::npos) << c;
}

TEST(Cli, VersionPrintsSemver) {
  const auto r = runMcid("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("mcid 0."), std::string::npos);
}

TEST(Cli, UnknownCommandExitsTwoAndSaysSo) {
  const auto r = runMcid("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos);
}

TEST(Cli, NoArgumentsExitsTwo) { EXPECT_EQ(runMcid("").exit_code, 2); }

}  // namespace mcid::test
