// belief_errors' command line: 0 with a report, 2 for a wrong command line or a named input that is missing or not
// what it should be, 1 when the report cannot be written (the README's exit-code table).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/process_support.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(KA_TEST_DATA_DIR) / "rcssserver15" / "our_agents";

using CliRun = ka::test::ProgramRun;

CliRun belief_errors(const std::vector<std::string>& args) {
  std::vector<std::string> argv{std::string(KA_BIN_DIR) + "/belief_errors"};
  argv.insert(argv.end(), args.begin(), args.end());
  return ka::test::run_program(argv, std::chrono::seconds(60));
}

TEST(BeliefErrorsCli, ReportsARecordedMatch) {
  const CliRun r = belief_errors(
      {"--game-log", (kData / "offset80.rcg").string(), (kData / "offset80_keeper1_beliefs.txt").string()});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("median_m"), std::string::npos) << r.output;
}

TEST(BeliefErrorsCli, WrongCommandLinesAndBadInputsExitTwo) {
  const std::string log = (kData / "offset80.rcg").string();
  const std::string beliefs = (kData / "offset80_keeper1_beliefs.txt").string();
  ka::test::TempDir dir("ka_belief_cli_bad");
  const fs::path empty = dir.path() / "empty.txt";
  std::ofstream(empty) << "no belief lines here\n";
  const std::vector<std::pair<std::vector<std::string>, std::string>> table = {
      {{"--no-such-flag", "--game-log", log, beliefs}, "no-such-flag"},
      {{beliefs}, "--game-log"},
      {{"--game-log", "/nonexistent.rcg", beliefs}, "nonexistent"},
      {{"--game-log", log, "/nonexistent_beliefs.txt"}, "nonexistent_beliefs"},
      {{"--game-log", log, empty.string()}, "no belief lines"},
      {{"--game-log", beliefs, beliefs}, "game log"},
  };
  for (const auto& [args, expected] : table) {
    const CliRun r = belief_errors(args);
    EXPECT_EQ(r.status, 2) << args.back() << "\n" << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
  }
}

TEST(BeliefErrorsCli, AnOutputPathThatCannotBeWrittenExitsTwoAWriteThatFailsOne) {
  const std::string log = (kData / "offset80.rcg").string();
  const std::string beliefs = (kData / "offset80_keeper1_beliefs.txt").string();
  const CliRun bad = belief_errors({"--game-log", log, "--csv", "/nonexistent_dir/x.csv", beliefs});
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--csv /nonexistent_dir/x.csv: no folder"), std::string::npos) << bad.output;
  EXPECT_EQ(bad.output.find("self"), std::string::npos) << "nothing is reported before the check: " << bad.output;
  const CliRun full = belief_errors({"--game-log", log, "--csv", "/dev/full", beliefs});
  EXPECT_EQ(full.status, 1) << full.output;
  EXPECT_NE(full.output.find("write to '/dev/full' failed"), std::string::npos) << full.output;
}

}  // namespace
