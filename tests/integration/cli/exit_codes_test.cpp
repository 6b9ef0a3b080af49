// The README's exit-code table, one test per row: every executable exits 0 when done, 2 on bad input found before
// any side effect (nothing written, nothing played), 1 when something fails while it runs; the message names it.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "tests/support/process_support.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kBin = KA_BIN_DIR;
const fs::path kData = KA_TEST_DATA_DIR;

/// What a row runs in its scratch folder `dir`; `port` is a free UDP port triple's base.
struct Row {
  std::string name;  ///< the test's name: program_exitN_what
  int code;
  std::function<std::vector<std::string>(const fs::path& dir, int port)> args;  ///< argv[0] is a program in bin/
  std::string message;                                                          ///< text the output must hold
  std::string must_not_exist{};  ///< a path (relative to dir) a refused run must not create
  bool hold_port = false;        ///< bind `port` first, as another server would
};

void PrintTo(const Row& row, std::ostream* os) { *os << row.name; }

std::string corrupt_policy(const fs::path& dir) {
  std::ofstream(dir / "corrupt.json") << "{\"format\": \"keepaway-policy\", ";
  return (dir / "corrupt.json").string();
}

const std::vector<Row>& rows() {
  static const std::vector<Row> table{
      {"minisim_exit0_help", 0,
       [](auto&, int) {
         return std::vector<std::string>{"minisim", "--help"};
       },
       "Usage"},
      {"minisim_exit2_unknown_parameter", 2,
       [](auto&, int) {
         return std::vector<std::string>{"minisim", "server::bogus=1"};
       },
       "unknown parameter server::bogus", "incomplete.rcg"},
      {"minisim_exit1_port_in_use", 1,
       [](auto&, int port) {
         return std::vector<std::string>{"minisim", "server::port=" + std::to_string(port),
                                         "server::coach_port=" + std::to_string(port + 1),
                                         "server::olcoach_port=" + std::to_string(port + 2)};
       },
       "Address already in use", "", true},
      {"keepaway_player_exit0_help", 0,
       [](auto&, int) {
         return std::vector<std::string>{"keepaway_player", "--help"};
       },
       "--policy"},
      {"keepaway_player_exit2_corrupt_policy", 2,
       [](const fs::path& d, int) {
         return std::vector<std::string>{"keepaway_player", "--policy", "nn:" + corrupt_policy(d)};
       },
       "not valid JSON"},
      {"keepaway_player_exit1_no_server", 1,
       [](auto&, int port) {
         return std::vector<std::string>{"keepaway_player", "--port", std::to_string(port), "--policy", "hold"};
       },
       "no reply"},
      {"trainer_exit0_run_done", 0,
       [](auto&, int) {
         return std::vector<std::string>{"trainer", "--out",         "run", "--evaluator", "fake", "--generations",
                                         "1",       "--population",  "4",   "--nb",        "1",    "--nd",
                                         "1",       "--na",          "1",   "--best-list", "2",    "--final-episodes",
                                         "0",       "--plot-script", ""};
       },
       "policy run/best_policy.json"},
      {"trainer_exit2_bad_server_arg", 2,
       [](auto&, int) {
         return std::vector<std::string>{"trainer",      "--out",          "run", "--evaluator", "process",
                                         "--server-arg", "server::bogus=1"};
       },
       "--server-arg: unknown parameter server::bogus", "run"},
      {"trainer_exit2_corrupt_init_policy", 2,
       [](const fs::path& d, int) {
         return std::vector<std::string>{"trainer", "--out", "run", "--init-policy", corrupt_policy(d)};
       },
       "--init-policy", "run"},
      {"trainer_exit1_match_failed", 1,
       [](auto&, int) {
         return std::vector<std::string>{"trainer",    "--out",         "run", "--evaluator", "process", "--server-cmd",
                                         "/bin/false", "--population",  "2",   "--best-list", "1",       "--nb",
                                         "1",          "--plot-script", ""};
       },
       "failed twice"},
      {"evaluate_policy_exit0_table", 0,
       [](auto&, int) {
         return std::vector<std::string>{"evaluate_policy", "--policies", "hold", "--episodes", "2"};
       },
       "ci95_s"},
      {"evaluate_policy_exit2_corrupt_policy", 2,
       [](const fs::path& d, int) {
         return std::vector<std::string>{"evaluate_policy", "--policies", "nn:" + corrupt_policy(d), "--csv",
                                         "out.csv"};
       },
       "not valid JSON", "out.csv"},
      {"evaluate_policy_exit1_csv_write_fails", 1,
       [](auto&, int) {
         return std::vector<std::string>{"evaluate_policy", "--policies", "hold", "--episodes", "2",
                                         "--csv",           "/dev/full"};
       },
       "write error on /dev/full"},
      {"learn_sarsa_exit0_learned", 0,
       [](auto&, int) {
         return std::vector<std::string>{"learn_sarsa", "--weights", "w.json", "--hours", "0.001"};
       },
       "done"},
      {"learn_sarsa_exit2_weights_folder_missing", 2,
       [](auto&, int) {
         return std::vector<std::string>{"learn_sarsa", "--weights", "no_such_folder/w.json", "--curve", "c.csv"};
       },
       "--weights no_such_folder/w.json: no folder", "c.csv"},
      {"learn_sarsa_exit1_curve_write_fails", 1,
       [](auto&, int) {
         return std::vector<std::string>{"learn_sarsa", "--weights", "w.json",   "--hours",
                                         "0.001",       "--curve",   "/dev/full"};
       },
       "write error on /dev/full"},
      {"render_exit0_picture", 0,
       [](auto&, int) {
         return std::vector<std::string>{
             "render", "--game-log", (kData / "rcssserver15/our_agents/offset80.rcg").string(), "--cycle", "10",
             "--png",  "c.png"};
       },
       "-> c.png"},
      {"render_exit2_output_folder_missing", 2,
       [](auto&, int) {
         return std::vector<std::string>{"render",
                                         "--game-log",
                                         (kData / "rcssserver15/our_agents/offset80.rcg").string(),
                                         "--cycle",
                                         "10",
                                         "--png",
                                         "no_such_folder/c.png"};
       },
       "--png no_such_folder/c.png: no folder"},
      {"render_exit1_write_fails", 1,
       [](auto&, int) {
         return std::vector<std::string>{
             "render", "--game-log", (kData / "rcssserver15/our_agents/offset80.rcg").string(), "--cycle", "10",
             "--png",  "/dev/full"};
       },
       "cannot write /dev/full"},
      {"belief_errors_exit0_report", 0,
       [](auto&, int) {
         return std::vector<std::string>{"belief_errors", "--game-log",
                                         (kData / "rcssserver15/our_agents/offset80.rcg").string(),
                                         (kData / "rcssserver15/our_agents/offset80_keeper1_beliefs.txt").string()};
       },
       "median_m"},
      {"belief_errors_exit2_not_a_game_log", 2,
       [](auto&, int) {
         const std::string beliefs = (kData / "rcssserver15/our_agents/offset80_keeper1_beliefs.txt").string();
         return std::vector<std::string>{"belief_errors", "--game-log", beliefs, beliefs, "--csv", "r.csv"};
       },
       "game log", "r.csv"},
      {"belief_errors_exit1_write_fails", 1,
       [](auto&, int) {
         return std::vector<std::string>{
             "belief_errors", "--game-log", (kData / "rcssserver15/our_agents/offset80.rcg").string(),
             "--csv",         "/dev/full",  (kData / "rcssserver15/our_agents/offset80_keeper1_beliefs.txt").string()};
       },
       "failed"},
  };
  return table;
}

/// Holds UDP port `port` on 127.0.0.1 while it lives.
class HeldPort {
 public:
  explicit HeldPort(int port) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bound_ = fd_ >= 0 && ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~HeldPort() {
    if (fd_ >= 0) ::close(fd_);
  }
  HeldPort(const HeldPort&) = delete;
  HeldPort& operator=(const HeldPort&) = delete;
  bool bound() const { return bound_; }

 private:
  int fd_;
  bool bound_ = false;
};

class ExitCodes : public testing::TestWithParam<Row> {};

TEST_P(ExitCodes, Row) {
  const Row& row = GetParam();
  ka::test::TempDir dir("ka_exit");
  const int port = ka::test::free_port_triple();
  std::optional<HeldPort> held;
  if (row.hold_port) {
    held.emplace(port);
    ASSERT_TRUE(held->bound());
  }
  std::vector<std::string> argv = row.args(dir.path(), port);
  argv.front() = (kBin / argv.front()).string();
  // run_program runs in a scratch folder of its own; relative paths are made relative to this row's folder.
  std::vector<std::string> sh{"/bin/sh", "-c", "cd \"$0\" && exec \"$@\"", dir.path().string()};
  sh.insert(sh.end(), argv.begin(), argv.end());
  const ka::test::ProgramRun r = ka::test::run_program(sh, std::chrono::seconds(120));
  EXPECT_EQ(r.status, row.code) << r.output;
  EXPECT_NE(r.output.find(row.message), std::string::npos) << "expected \"" << row.message << "\" in:\n" << r.output;
  if (!row.must_not_exist.empty()) {
    EXPECT_FALSE(fs::exists(dir.path() / row.must_not_exist)) << row.must_not_exist << " was made by a refused run";
  }
}

INSTANTIATE_TEST_SUITE_P(Table, ExitCodes, testing::ValuesIn(rows()),
                         [](const testing::TestParamInfo<Row>& info) { return info.param.name; });

}  // namespace
