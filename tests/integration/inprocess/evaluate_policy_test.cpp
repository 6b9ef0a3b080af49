// Tests of build/bin/evaluate_policy: its table and CSV, results independent of --jobs, the policy ordering it
// measures (hold far below hand-coded), and clear errors for bad specs and corrupt policy files.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/process_support.hpp"

namespace {

namespace fs = std::filesystem;
using ka::test::ChildProcess;
using ka::test::slurp;
using ka::test::TempDir;

const std::string kEvaluate = std::string(KA_BIN_DIR) + "/evaluate_policy";

struct Outcome {
  int code = -1;
  std::string output;
};

Outcome run_evaluate(const TempDir& dir, std::vector<std::string> args) {
  args.insert(args.begin(), kEvaluate);
  const fs::path out = dir.path() / "out.txt";
  ChildProcess p(args, out);
  p.wait_for(std::chrono::seconds(300));
  Outcome r;
  r.code = p.stop();
  r.output = slurp(out);
  return r;
}

/// The mean column of the table row of `spec`, or -1 when there is none.
double mean_of(const std::string& table, const std::string& spec) {
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);) {
    std::istringstream row(line);
    std::string name;
    std::size_t episodes = 0;
    double mean = 0;
    if (row >> name >> episodes >> mean && name == spec) return mean;
  }
  return -1;
}

TEST(EvaluatePolicy, PrintsOneRowPerPolicyAndTheSameFiguresForAnyJobs) {
  TempDir dir("evaluate_policy");
  const fs::path csv = dir.path() / "d.csv";
  const Outcome two = run_evaluate(
      dir, {"--policies", "hold,hand", "--episodes", "12", "--jobs", "2", "--seed", "5", "--csv", csv.string()});
  ASSERT_EQ(two.code, 0) << two.output;
  const double hold = mean_of(two.output, "hold");
  const double hand = mean_of(two.output, "hand");
  ASSERT_GT(hold, 0) << two.output;
  EXPECT_LT(hold, hand) << "always-hold must lose the ball much sooner than hand-coded\n" << two.output;
  std::istringstream rows(slurp(csv));
  int lines = 0;
  for (std::string line; std::getline(rows, line);) ++lines;
  EXPECT_EQ(lines, 1 + 2 * 12);

  const Outcome one = run_evaluate(dir, {"--policies", "hold,hand", "--episodes", "12", "--jobs", "1", "--seed", "5"});
  ASSERT_EQ(one.code, 0) << one.output;
  EXPECT_EQ(one.output, two.output);
  const Outcome other =
      run_evaluate(dir, {"--policies", "hold,hand", "--episodes", "12", "--jobs", "1", "--seed", "6"});
  EXPECT_NE(other.output, two.output) << "another seed plays other episodes";
  const Outcome held = run_evaluate(
      dir, {"--policies", "hold,hand", "--episodes", "12", "--jobs", "1", "--seed", "5", "--join-cycles", "0"});
  ASSERT_EQ(held.code, 0) << held.output;
  EXPECT_NE(held.output, two.output) << "joining before the first cycle changes when the players see";
}

TEST(EvaluatePolicy, BadSpecsAndCorruptFilesAreNamedAndExitWith2) {
  TempDir dir("evaluate_policy");
  const Outcome unknown = run_evaluate(dir, {"--policies", "hand,sometimes", "--episodes", "3"});
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.output.find("sometimes"), std::string::npos) << unknown.output;

  const fs::path corrupt = dir.path() / "corrupt.json";
  std::ofstream(corrupt) << "{\"format\": \"keepaway-policy\", \"layer_sizes\": [13,";
  const Outcome bad = run_evaluate(dir, {"--policies", "nn:" + corrupt.string(), "--episodes", "3"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("corrupt.json"), std::string::npos) << bad.output;

  EXPECT_EQ(run_evaluate(dir, {"--episodes", "0"}).code, 2);
  const Outcome help = run_evaluate(dir, {"--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("--policies"), std::string::npos);
}

}  // namespace
