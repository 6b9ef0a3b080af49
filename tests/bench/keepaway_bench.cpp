// Benchmarks of the keepaway agent: a whole cycle replayed from a classic keeper's transcript, features, policies.
#include <benchmark/benchmark.h>
#include <spdlog/logger.h>

#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "keepaway_agent/agent.hpp"
#include "keepaway_agent/policy.hpp"
#include "keepaway_agent/state_features.hpp"

namespace {

// The datagrams keeper 1 of the classic players received (360-degree vision, 5 players seen every cycle).
std::vector<std::string> load_received() {
  std::ifstream in(std::string(KA_TEST_DATA_DIR) + "/transcripts/rcssserver15/ground_truth_ut/ut_keeper1_proxy.txt");
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 3 || line[0] != '<') continue;
    const auto sp = line.find(' ', 2);
    if (sp != std::string::npos) out.push_back(line.substr(sp + 1));
  }
  return out;
}

/// Sends nowhere: the benchmark measures the player's cycle, not a transport.
class DiscardChannel final : public rcss::client::DatagramChannel {
 public:
  void send(std::string_view payload) override { bytes += payload.size(); }
  bool try_receive(std::string&) override { return false; }
  bool receive(std::string&, std::chrono::milliseconds) override { return false; }
  bool is_open() const override { return true; }
  void close() override {}
  std::size_t bytes = 0;
};

void BM_AgentCycle(benchmark::State& state) {
  const auto msgs = load_received();
  if (msgs.empty()) {
    state.SkipWithError("transcript not found");
    return;
  }
  keepaway::AgentConfig cfg;
  cfg.role = keepaway::Role::kKeeper;
  cfg.version = 12;
  auto log = std::make_shared<spdlog::logger>("bench");  // no sinks
  DiscardChannel channel;
  keepaway::KeepawayPlayer player(channel, cfg, keepaway::make_policy("hand", 3, 2, 1), std::mt19937_64(1), log);
  // Set-up: everything up to the first (think).
  std::size_t i = 0;
  while (i < msgs.size() && msgs[i] != "(think)") player.client.handle(msgs[i++]);
  const std::size_t first_cycle = i + 1;
  i = first_cycle;
  long datagrams = 0;
  for (auto _ : state) {
    // One cycle: sense_body, see, hears, then (think) -> decide and encode.
    while (true) {
      player.client.handle(msgs[i]);
      ++datagrams;
      const bool think = msgs[i] == "(think)";
      if (++i == msgs.size()) i = first_cycle;
      if (think) break;
    }
    benchmark::DoNotOptimize(channel.bytes);
  }
  state.counters["datagrams/cycle"] =
      benchmark::Counter(static_cast<double>(datagrams) / static_cast<double>(state.iterations()));
  state.counters["decode_errors"] = static_cast<double>(player.client.stats().decode_errors);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AgentCycle);

keepaway::StatePositions sample_positions() {
  keepaway::StatePositions pos;
  pos.keepers = {{-6, 0}, {2, 0}, {2, 6}};
  pos.k1 = 1;
  pos.takers = {{6, 3}, {2, -3}};
  return pos;
}

void BM_StateFeatures3v2(benchmark::State& state) {
  const auto pos = sample_positions();
  keepaway::StateFeatures f;
  for (auto _ : state) {
    keepaway::compute_state_features(pos, f);
    benchmark::DoNotOptimize(f.values.data());
  }
}
BENCHMARK(BM_StateFeatures3v2);

void BM_HandCodedDecision(benchmark::State& state) {
  const auto f = keepaway::compute_state_features(sample_positions());
  keepaway::HandCodedPolicy p(3, 2);
  std::mt19937_64 rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(p.choose(f.values, rng));
}
BENCHMARK(BM_HandCodedDecision);

void BM_NetworkForward(benchmark::State& state) {
  const int hidden = static_cast<int>(state.range(0));
  auto file = keepaway::make_zero_policy(3, 2, hidden > 0 ? std::vector<int>{hidden} : std::vector<int>{});
  std::mt19937_64 g(3);
  std::normal_distribution<double> n(0.0, 0.3);
  for (auto& b : file.blocks)
    for (auto& l : b.layers) {
      for (double& w : l.weights) w = n(g);
      for (double& w : l.biases) w = n(g);
    }
  keepaway::NeuralPolicy p(file, 1, "nn:bench");
  const auto f = keepaway::compute_state_features(sample_positions());
  std::mt19937_64 rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(p.choose(f.values, rng));
}
BENCHMARK(BM_NetworkForward)->Arg(0)->Arg(10)->Arg(64);

}  // namespace
