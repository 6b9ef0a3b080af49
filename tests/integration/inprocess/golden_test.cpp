// Golden test: for fixed seeds, minisim + 5 keepaway_player processes over UDP (synchronous mode; a trainer holds
// the clock until all have joined, then starts play) and the in-process match write the same .kwy log, cycle for cycle.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tests/support/process_support.hpp"
#include "trainer/inprocess/in_process_match.hpp"

namespace trainer::inprocess {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ka::test::ChildProcess;
using ka::test::slurp;
using ka::test::wait_for_text;

/// The UDP match of `setup`: minisim; a trainer with (eye on), whose pending (done) holds the synchronous clock
/// while keepers then takers join one by one; then (start), (eye off), (done). Returns the .kwy text.
std::string udp_match(const MatchSetup& setup, int episodes, const fs::path& dir) {
  const std::string bin = KA_BIN_DIR;
  const int port = ka::test::free_port_triple();
  std::vector<std::string> server = {bin + "/minisim"};
  for (const auto& t : classic_server_tokens(setup)) {
    if (t != "server::keepaway_logging=false") server.push_back(t);
  }
  const std::uint64_t server_seed = match_stream_seed(setup.seed, "server");
  for (const std::string& t : std::vector<std::string>{
           "server::keepaway_logging=true", "server::keepaway_log_dir=" + dir.string(),
           std::string("server::keepaway_log_fixed=true"), std::string("server::keepaway_log_fixed_name=kwy"),
           "server::port=" + std::to_string(port), "server::coach_port=" + std::to_string(port + 1),
           "server::olcoach_port=" + std::to_string(port + 2), std::string("--max-episodes"), std::to_string(episodes),
           std::string("--seed"), std::to_string(server_seed), std::string("--synch-timeout-ms"),
           std::string("60000")}) {
    server.push_back(t);
  }
  ChildProcess srv(server, dir / "minisim.log");
  if (!wait_for_text(dir / "minisim.log", "listening", 5s)) return "minisim did not start";
  ka::test::UdpClient trainer;
  trainer.send("(init (version 15))", port + 1);
  const std::string hello = trainer.receive(3000).value_or("");
  if (hello.rfind("(init ok", 0) != 0) return "the trainer was not accepted: " + hello;
  // The server replies from a per-client port: the trainer talks to that one from now on.
  trainer.send("(eye on)");
  std::vector<std::unique_ptr<ChildProcess>> players;
  for (int i = 0; i < setup.keepers + setup.takers; ++i) {
    const bool keeper = i < setup.keepers;
    const fs::path log = dir / ("player" + std::to_string(i + 1) + ".log");
    players.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{
            bin + "/keepaway_player", "--role", keeper ? "keeper" : "taker", "--keepers", std::to_string(setup.keepers),
            "--takers", std::to_string(setup.takers), "--host", "127.0.0.1", "--port", std::to_string(port), "--team",
            keeper ? "keepers" : "takers", "--policy", "hand", "--seed",
            std::to_string(match_stream_seed(setup.seed, agent_stream_name(setup, i))), "--server-timeout-ms", "20000"},
        log));
    if (!wait_for_text(log, "connected as", 10s)) return "player " + std::to_string(i + 1) + " did not connect";
  }
  trainer.send("(start)");
  trainer.send("(eye off)");
  trainer.send("(done)");
  const auto status = srv.wait_for(60s);
  if (!status) return "minisim did not finish:\n" + slurp(dir / "minisim.log");
  return slurp(dir / "kwy.kwy");
}

TEST(InProcessGolden, UdpAndInProcessMatchesWriteTheSameEpisodeLog) {
  const fs::path dir = fs::temp_directory_path() / ("ka_inproc_golden_" + std::to_string(::getpid()));
  constexpr int kEpisodes = 10;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    MatchSetup setup;
    setup.seed = seed;
    const std::string udp = udp_match(setup, kEpisodes, dir);
    MatchOptions o;
    o.setup = setup;
    InProcessMatch m(std::move(o));
    m.run(kEpisodes);
    std::vector<EpisodeRecord> udp_eps;
    ASSERT_NO_THROW(udp_eps = parse_kwy_text(udp)) << udp;
    ASSERT_GE(udp_eps.size(), static_cast<std::size_t>(kEpisodes)) << udp;
    udp_eps.resize(kEpisodes);
    std::vector<EpisodeRecord> in_eps(m.episodes().begin(), m.episodes().begin() + kEpisodes);
    for (int e = 0; e < kEpisodes; ++e) {
      EXPECT_EQ(udp_eps[e].start, in_eps[e].start) << "seed " << seed << " episode " << e + 1;
      EXPECT_EQ(udp_eps[e].end, in_eps[e].end) << "seed " << seed << " episode " << e + 1;
      EXPECT_EQ(udp_eps[e].reason, in_eps[e].reason) << "seed " << seed << " episode " << e + 1;
    }
    // byte for byte: header and every episode line
    EXPECT_EQ(udp, m.kwy_text()) << "seed " << seed;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace trainer::inprocess
