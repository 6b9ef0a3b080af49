// The trainer under mpirun (Open MPI, --oversubscribe): the same generations.csv with 1, 2 and 3 ranks as with
// --evaluator inprocess; a killed worker rank stops the run with a message naming it and --resume finishes it with
// the uninterrupted result; a hung rank is named and stops the run; a non-MPI evaluator under mpirun is refused.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "tests/support/process_support.hpp"

namespace {

namespace fs = std::filesystem;
using ka::test::ChildProcess;
using ka::test::deterministic_columns;
using ka::test::slurp;

const std::string kTrainer = std::string(KA_BIN_DIR) + "/trainer";

/// Pid of the live process whose environment says Open MPI rank `rank` and whose command line mentions `text`.
pid_t rank_pid(int rank, const std::string& text) {
  const std::string want = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || !std::isdigit(static_cast<unsigned char>(name[0]))) continue;
    if (slurp(entry.path() / "cmdline").find(text) == std::string::npos) continue;
    const std::string env = slurp(entry.path() / "environ");
    std::size_t at = 0;
    for (std::size_t end; (end = env.find('\0', at)) != std::string::npos; at = end + 1) {
      if (env.compare(at, end - at, want) == 0) return static_cast<pid_t>(std::stol(name));
    }
  }
  return -1;
}

/// Lines of a generations.csv (header included).
std::size_t csv_lines(const fs::path& csv) {
  const std::string s = slurp(csv);
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

class MpiTraining : public ::testing::Test {
 protected:
  /// Under the sanitizers: no leak check in the ranks. Open MPI unloads its components (mca_*.so) in MPI_Finalize,
  /// so LeakSanitizer sees their lifetime tables as leaks of unknown modules that no suppression can name. Memory
  /// errors are still caught there, and leaks in every test that runs the trainer without MPI.
  static void SetUpTestSuite() {
    const char* old = std::getenv("LSAN_OPTIONS");
    const std::string options =
        old != nullptr && *old != '\0' ? std::string(old) + ":detect_leaks=0" : "detect_leaks=0";
    ::setenv("LSAN_OPTIONS", options.c_str(), 1);
  }
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("mpi_training_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  /// mpirun -np N, as root too, more ranks than cores allowed.
  static std::vector<std::string> mpirun(int ranks) {
    std::vector<std::string> argv{KA_MPIEXEC, "--oversubscribe", "-np", std::to_string(ranks)};
    if (::geteuid() == 0) argv.insert(argv.begin() + 1, "--allow-run-as-root");
    argv.push_back(kTrainer);
    return argv;
  }
  /// A small run: population 6, `generations` generations, short evaluations, one thread per rank.
  static std::vector<std::string> small_run(const fs::path& out, const std::string& evaluator, int generations) {
    return {"--out",
            out.string(),
            "--evaluator",
            evaluator,
            "--seed",
            "4",
            "--population",
            "6",
            "--generations",
            std::to_string(generations),
            "--nb",
            "3",
            "--nd",
            "2",
            "--na",
            "3",
            "--best-list",
            "2",
            "--jobs",
            "1",
            "--final-episodes",
            "0",
            "--plot-script",
            ""};
  }
  int run(std::vector<std::string> argv, const std::string& name,
          std::chrono::seconds limit = std::chrono::seconds(180)) {
    ChildProcess p(argv, root_ / (name + ".out"), root_);
    if (!p.wait_for(limit)) ADD_FAILURE() << name << " still running after " << limit.count() << " s";
    return p.stop();
  }
  std::string output(const std::string& name) const { return slurp(root_ / (name + ".out")); }
  fs::path root_;
};

TEST_F(MpiTraining, OneTwoAndThreeRanksGiveTheInProcessGenerations) {
  std::vector<std::string> in{kTrainer};
  for (const auto& a : small_run(root_ / "inprocess", "inprocess", 3)) in.push_back(a);
  ASSERT_EQ(run(in, "inprocess"), 0) << output("inprocess");
  const std::string expected = deterministic_columns(root_ / "inprocess" / "generations.csv");
  ASSERT_GT(csv_lines(root_ / "inprocess" / "generations.csv"), 3u);
  for (const int ranks : {1, 2, 3}) {
    const std::string name = "mpi" + std::to_string(ranks);
    auto argv = mpirun(ranks);
    for (const auto& a : small_run(root_ / name, "mpi", 3)) argv.push_back(a);
    ASSERT_EQ(run(argv, name), 0) << output(name);
    EXPECT_EQ(deterministic_columns(root_ / name / "generations.csv"), expected) << ranks << " ranks";
    EXPECT_EQ(slurp(root_ / name / "policy.json"), slurp(root_ / "inprocess" / "policy.json")) << ranks << " ranks";
    EXPECT_NE(output(name).find("mpi shares: rank 0"), std::string::npos) << output(name);
    if (ranks > 1) {
      EXPECT_NE(output(name).find("rank " + std::to_string(ranks - 1) + " ("), std::string::npos);
    }
  }
}

TEST_F(MpiTraining, AKilledWorkerStopsTheRunNamingItAndResumeGivesTheUninterruptedResult) {
  std::vector<std::string> full{kTrainer};
  for (const auto& a : small_run(root_ / "full", "inprocess", 12)) full.push_back(a);
  ASSERT_EQ(run(full, "full"), 0) << output("full");

  const fs::path killed = root_ / "killed";
  auto argv = mpirun(3);
  for (const auto& a : small_run(killed, "mpi", 12)) argv.push_back(a);
  {
    ChildProcess p(argv, root_ / "killed.out", root_);
    // Once two generations are checkpointed, SIGKILL rank 2.
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (csv_lines(killed / "generations.csv") < 3 && std::chrono::steady_clock::now() < end &&
           !p.wait_for(std::chrono::milliseconds(0)))
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const pid_t victim = rank_pid(2, killed.string());
    ASSERT_GT(victim, 0) << "rank 2 not found; " << slurp(root_ / "killed.out");
    ::kill(victim, SIGKILL);
    const auto code = p.wait_for(std::chrono::seconds(60));
    ASSERT_TRUE(code.has_value()) << "mpirun still running 60 s after its rank 2 was killed";
    EXPECT_NE(*code, 0);
  }
  const std::string said = output("killed");
  EXPECT_NE(said.find("rank 2"), std::string::npos) << said;
  EXPECT_LT(csv_lines(killed / "generations.csv"), csv_lines(root_ / "full" / "generations.csv")) << "finished anyway";

  auto resume = mpirun(2);
  resume.push_back("--resume");
  resume.push_back(killed.string());
  ASSERT_EQ(run(resume, "resume"), 0) << output("resume");
  EXPECT_EQ(deterministic_columns(killed / "generations.csv"),
            deterministic_columns(root_ / "full" / "generations.csv"));
  EXPECT_EQ(slurp(killed / "policy.json"), slurp(root_ / "full" / "policy.json"));
}

TEST_F(MpiTraining, AHungWorkerIsNamedAndStopsTheRun) {
  const fs::path hung = root_ / "hung";
  auto argv = mpirun(2);
  for (const auto& a : small_run(hung, "mpi", 50)) argv.push_back(a);
  argv.push_back("--mpi-timeout");
  argv.push_back("2");
  ChildProcess p(argv, root_ / "hung.out", root_);
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (csv_lines(hung / "generations.csv") < 2 && std::chrono::steady_clock::now() < end &&
         !p.wait_for(std::chrono::milliseconds(0)))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const pid_t victim = rank_pid(1, hung.string());
  ASSERT_GT(victim, 0) << slurp(root_ / "hung.out");
  ::kill(victim, SIGSTOP);
  const auto code = p.wait_for(std::chrono::seconds(60));
  ::kill(victim, SIGKILL);  // if MPI_Abort left it
  ASSERT_TRUE(code.has_value()) << "mpirun still running 60 s after its rank 1 stopped";
  EXPECT_NE(*code, 0);
  const std::string said = slurp(root_ / "hung.out");
  EXPECT_NE(said.find("rank 1 on"), std::string::npos) << said;
  EXPECT_NE(said.find("has not answered for 2 s"), std::string::npos) << said;
}

TEST_F(MpiTraining, AnEvaluatorThatCannotUseTheRanksIsRefused) {
  auto argv = mpirun(2);
  for (const auto& a : small_run(root_ / "refused", "inprocess", 1)) argv.push_back(a);
  EXPECT_EQ(run(argv, "refused"), 2);  // mpirun passes on rank 0's exit code: a command-line error
  EXPECT_NE(output("refused").find("ranks 1.. would idle (use --evaluator mpi)"), std::string::npos)
      << output("refused");
  EXPECT_FALSE(fs::exists(root_ / "refused")) << "a run folder before the command line was known good";
}

}  // namespace
