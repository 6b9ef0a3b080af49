// Benchmark: in-process keepaway steps per second (3 keepers, 2 takers, body every cycle, see when due, hear).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "minisim/core/simulation.hpp"

namespace {

using namespace minisim;

/// The classic keepaway set-up (visible_angle 360, stamina_inc_max 3500) or rcssserver's default view cone.
MatchParams keepaway_params(double visible_angle_deg = 360.0) {
  ServerParams sp;
  sp.keepaway = true;
  sp.drop_ball_time = 0;
  sp.half_time = -1;
  sp.visible_angle = visible_angle_deg;
  sp.stamina_inc_max = 3500.0;
  return MatchParams::build(sp, PlayerParams{}, 1);
}

/// Trivial scripted players: chase the ball, keepers kick it on, everybody says a few characters.
void script(const WorldState& w, std::vector<PlayerCommands>& cmds, int cycle) {
  for (std::size_t i = 0; i < w.players.size(); ++i) {
    const PlayerState& p = w.players[i];
    auto& c = cmds[i].commands;
    c.clear();
    const Vec2 to_ball = w.ball.pos - p.pos;
    const double rel = rcss::protocol::normalize_deg(to_ball.dir_deg() - p.body_deg);
    if (p.side == Side::kLeft && to_ball.norm() < 1.0)
      c.emplace_back(cmd::Kick{60.0, 120.0 * p.unum});
    else if (std::fabs(rel) > 20.0)
      c.emplace_back(cmd::Turn{rel});
    else
      c.emplace_back(cmd::Dash{p.side == Side::kLeft ? 40.0 : 100.0, 0.0});
    c.emplace_back(cmd::TurnNeck{cycle % 2 ? 10.0 : -10.0});
    char msg[8];
    std::snprintf(msg, sizeof msg, "b%d", cycle % 100);
    c.emplace_back(cmd::Say{msg});
  }
}

void BM_KeepawayStepWithSensors(benchmark::State& state) {
  const MatchParams mp = keepaway_params(static_cast<double>(state.range(0)));
  Simulation sim(mp, 7);
  for (int i = 0; i < 3; ++i) sim.add_player(Side::kLeft, "Keepers");
  for (int i = 0; i < 2; ++i) sim.add_player(Side::kRight, "Takers");
  if (!sim.apply_trainer(trainer_cmd::Start{})) state.SkipWithError("cannot start");
  std::vector<PlayerCommands> cmds(5);
  for (std::size_t i = 0; i < cmds.size(); ++i) cmds[i].player = static_cast<PlayerId>(i);
  VisualSensation vis;
  int cycle = 0;
  std::size_t sink = 0;
  for (auto _ : state) {
    script(sim.state(), cmds, cycle++);
    const StepEvents e = sim.step(cmds);
    sink += e.episode_end ? 1 : 0;
    for (PlayerId id = 0; id < 5; ++id) {
      const BodySensation b = sim.body_sensation(id);
      sink += static_cast<std::size_t>(b.dash_count);
      for (int s = 0; s < sim.sees_due(id); ++s) {
        sim.visual_sensation(id, vis);
        sink += vis.landmarks.size() + vis.players.size();
      }
      sink += sim.aural_sensations(id).size();
    }
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["episodes"] = static_cast<double>(sim.episodes_ended());
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_KeepawayStepWithSensors)->ArgName("visible_angle")->Arg(360)->Arg(90);

void BM_KeepawayStepOnly(benchmark::State& state) {
  const MatchParams mp = keepaway_params();
  Simulation sim(mp, 7);
  for (int i = 0; i < 3; ++i) sim.add_player(Side::kLeft, "Keepers");
  for (int i = 0; i < 2; ++i) sim.add_player(Side::kRight, "Takers");
  if (!sim.apply_trainer(trainer_cmd::Start{})) state.SkipWithError("cannot start");
  std::vector<PlayerCommands> cmds(5);
  for (std::size_t i = 0; i < cmds.size(); ++i) cmds[i].player = static_cast<PlayerId>(i);
  int cycle = 0;
  for (auto _ : state) {
    script(sim.state(), cmds, cycle++);
    benchmark::DoNotOptimize(sim.step(cmds));
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_KeepawayStepOnly);

}  // namespace
