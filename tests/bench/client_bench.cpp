// bench_client: decode + world-model update of a real 360-degree keepaway see (classic players' game), a full cycle,
// and the skills (intercept, pass kick, hold) on a warmed-up world model.
#include <benchmark/benchmark.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rcss_client/protocol/decoder.hpp"
#include "rcss_client/skills/skills.hpp"
#include "rcss_client/world/world_model.hpp"

namespace {

using namespace rcss;

const std::string kProxy =
    std::string(KA_TEST_DATA_DIR) + "/transcripts/rcssserver15/ground_truth_ut/ut_keeper1_proxy.txt";

/// The server lines of the classic players' game, from the start up to (and including) the first see of cycle `t`.
struct Game {
  std::vector<std::string> lines;
  std::string see, sense_body;
};

Game load(int t) {
  std::ifstream in(kProxy);
  if (!in) throw std::runtime_error("cannot open " + kProxy);
  Game g;
  const std::string see_prefix = "(see " + std::to_string(t) + " ";
  const std::string sb_prefix = "(sense_body " + std::to_string(t) + " ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("< ", 0) != 0) continue;
    const auto sp = line.find(' ', 2);
    std::string body = line.substr(sp + 1);
    if (body.rfind(sb_prefix, 0) == 0) g.sense_body = body;
    g.lines.push_back(body);
    if (body.rfind(see_prefix, 0) == 0) {
      g.see = body;
      return g;
    }
  }
  throw std::runtime_error("no see found");
}

client::WorldModel warmed(const Game& g) {
  client::WorldModel wm("keepers");
  protocol::MessageDecoder dec;
  protocol::Message msg;
  for (const auto& l : g.lines)
    if (!dec.decode(l, msg)) wm.on_message(msg);
  return wm;
}

const Game& game() {
  static const Game g = load(200);
  return g;
}

void BM_DecodeSee360(benchmark::State& state) {
  protocol::MessageDecoder dec;
  protocol::Message msg;
  for (auto _ : state) {
    auto err = dec.decode(game().see, msg);
    benchmark::DoNotOptimize(err);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * game().see.size()));
}
BENCHMARK(BM_DecodeSee360);

void BM_DecodeAndApplySee360(benchmark::State& state) {
  client::WorldModel wm = warmed(game());
  protocol::MessageDecoder dec;
  protocol::Message msg;
  for (auto _ : state) {
    if (!dec.decode(game().see, msg)) wm.on_message(msg);
    benchmark::DoNotOptimize(wm.self().pos);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecodeAndApplySee360);

void BM_ApplySee360(benchmark::State& state) {
  client::WorldModel wm = warmed(game());
  protocol::MessageDecoder dec;
  protocol::Message msg;
  dec.decode(game().see, msg);
  const auto& see = std::get<protocol::See>(msg);
  for (auto _ : state) {
    wm.on_see(see);
    benchmark::DoNotOptimize(wm.self().pos);
  }
}
BENCHMARK(BM_ApplySee360);

void BM_DecodeAndApplyCycle(benchmark::State& state) {
  client::WorldModel wm = warmed(game());
  protocol::MessageDecoder dec;
  protocol::Message msg;
  for (auto _ : state) {
    if (!dec.decode(game().sense_body, msg)) wm.on_message(msg);
    if (!dec.decode(game().see, msg)) wm.on_message(msg);
    benchmark::DoNotOptimize(wm.ball().pos);
  }
}
BENCHMARK(BM_DecodeAndApplyCycle);

client::WorldModel skill_world(protocol::Vec2 ball, protocol::Vec2 ball_vel) {
  client::WorldModel wm = warmed(game());
  client::BallState b = wm.ball();
  b.pos = wm.self().pos + ball;
  b.vel = ball_vel;
  b.pos_conf = 1.0;
  wm.set_ball(b);
  return wm;
}

void BM_Intercept(benchmark::State& state) {
  const auto wm = skill_world({8.0, 4.0}, {-0.5, 0.6});
  for (auto _ : state) benchmark::DoNotOptimize(client::skills::intercept(wm, 6.0));
}
BENCHMARK(BM_Intercept);

void BM_KickToPoint(benchmark::State& state) {
  const auto wm = skill_world({-0.9, 0.3}, {});
  const protocol::Vec2 target = wm.self().pos + protocol::Vec2{20.0, 5.0};
  for (auto _ : state) benchmark::DoNotOptimize(client::skills::kick_to_point(wm, target, 1.2));
}
BENCHMARK(BM_KickToPoint);

void BM_HoldBall(benchmark::State& state) {
  const auto wm = skill_world({0.6, 0.3}, {0.1, 0.0});
  const std::vector<protocol::Vec2> opponents{wm.self().pos + protocol::Vec2{2.0, 0.5}};
  for (auto _ : state) benchmark::DoNotOptimize(client::skills::hold_ball(wm, opponents, {10.0, 10.0}));
}
BENCHMARK(BM_HoldBall);

}  // namespace
