// The referees that matter with keepaway settings: time, stuck ball (drop_ball_time) and rcssserver's KeepawayRef.
#include <cmath>

#include <spdlog/spdlog.h>

#include "minisim/core/episode_log.hpp"
#include "minisim/core/physics.hpp"
#include "minisim/core/simulation.hpp"

namespace minisim {
namespace {
/// |v| as rcssserver computes it (sqrt of the squared length).
inline double len(Vec2 v) { return std::sqrt(v.norm2()); }
}  // namespace
namespace {

constexpr int kTurnoverTime = 4;  // rcssserver TURNOVER_TIME
constexpr const char* kTrainingMsg = "training Keepaway 1";

}  // namespace

void Simulation::referee_step(StepEvents& events) {
  const ServerParams& sp = params_.server;
  // Time: with half_time > 0 the match ends after nr_normal_halfs halves (cycles = half_time s / simulator_step ms).
  if (sp.half_time > 0 && state_.play_mode != PlayMode::kTimeOver && state_.play_mode != PlayMode::kBeforeKickOff) {
    const long half_cycles = static_cast<long>(sp.half_time) * 1000L / std::max(1, sp.simulator_step);
    if (half_cycles > 0 && sp.nr_normal_halfs > 0 && state_.time >= half_cycles * sp.nr_normal_halfs && !sp.keepaway) {
      change_play_mode(PlayMode::kTimeOver, &events);
      return;
    }
  }
  drop_ball_rule();
  if (sp.keepaway && !sp.coach) keepaway_step(events);
}

void Simulation::drop_ball_rule() {
  const ServerParams& sp = params_.server;
  if (sp.drop_ball_time <= 0) return;
  if (state_.play_mode != PlayMode::kPlayOn) {
    state_.ball_stuck_cycles = 0;
    state_.ball_stuck_anchor = state_.ball.pos;
    return;
  }
  if (len(state_.ball.pos - state_.ball_stuck_anchor) < sp.ball_stuck_area) {
    if (++state_.ball_stuck_cycles >= sp.drop_ball_time) {
      state_.ball.vel = {};
      state_.ball.accel = {};
      state_.ball_stuck_cycles = 0;
      state_.ball_stuck_anchor = state_.ball.pos;
      change_play_mode(PlayMode::kDropBall, nullptr);
      change_play_mode(PlayMode::kPlayOn, nullptr);
    }
  } else {
    state_.ball_stuck_cycles = 0;
    state_.ball_stuck_anchor = state_.ball.pos;
  }
}

void Simulation::keepaway_count() {
  KeepawayState& k = state_.keepaway;
  k.counted = true;
  k.episode = 1;
  k.episode_start = state_.time;
  k.keepers = k.takers = 0;
  for (const auto& p : state_.players) {
    if (!p.enabled) continue;
    if (p.side == Side::kLeft)
      ++k.keepers;
    else if (p.side == Side::kRight)
      ++k.takers;
  }
  if (episode_log_)
    episode_log_->write_header(k.keepers, k.takers, params_.server.keepaway_length, params_.server.keepaway_width);
  if (logger_) logger_->info("keepaway: {} keepers, {} takers", k.keepers, k.takers);
}

void Simulation::keepaway_reset() {
  const ServerParams& sp = params_.server;
  KeepawayState& k = state_.keepaway;
  if (episode_reseed_)
    streams_ = RandomStreams(*episode_reseed_ + 0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(k.episode));
  auto& rng = streams_.referee;
  const double hl = sp.keepaway_length * 0.5, hw = sp.keepaway_width * 0.5;
  int slot = k.keepers > 0 ? std::uniform_int_distribution<int>(0, k.keepers - 1)(rng) : 0;
  for (std::uint8_t id : order_) {
    PlayerState& p = state_.players[id];
    if (!p.enabled) continue;
    double x = 0.0, y = 0.0;
    if (p.side == Side::kLeft) {
      switch (slot) {
        case 0:
          x = -hl + physics::drand(rng, 0, 3);
          y = -hw + physics::drand(rng, 0, 3);
          break;
        case 1:
          x = hl - physics::drand(rng, 0, 3);
          y = -hw + physics::drand(rng, 0, 3);
          break;
        case 2:
          x = hl - physics::drand(rng, 0, 3);
          y = hw - physics::drand(rng, 0, 3);
          break;
        default:
          x = physics::drand(rng, -1, 1);
          y = physics::drand(rng, -1, 1);
          break;
      }
      slot = k.keepers > 0 ? (slot + 1) % k.keepers : 0;
    } else {
      x = -hl + physics::drand(rng, 0, 3);
      y = hw - physics::drand(rng, 0, 3);
    }
    p.pos = {x, y};
    p.vel = {};
    p.accel = {};
  }
  state_.ball.pos = {-hl + 4.0, -hw + 4.0};
  state_.ball.vel = {};
  state_.ball.accel = {};
  for (auto& p : state_.players)
    if (p.enabled) physics::recover_all(p, params_.types[static_cast<std::size_t>(p.type)], sp);
  k.takeover_count = 0;
}

void Simulation::keepaway_step(StepEvents& events) {
  if (state_.play_mode != PlayMode::kPlayOn || !state_.keepaway.counted) return;
  const ServerParams& sp = params_.server;
  KeepawayState& k = state_.keepaway;
  const Vec2 b = state_.ball.pos;
  const bool inside = std::fabs(b.x) < sp.keepaway_length * 0.5 && std::fabs(b.y) < sp.keepaway_width * 0.5;
  char reason = 0;
  if (!inside)
    reason = 'o';
  else if (k.takeover_count >= kTurnoverTime)
    reason = 't';
  if (reason != 0) {
    EpisodeEnd end{k.episode, k.episode_start, state_.time, reason};
    if (episode_log_) episode_log_->write_episode(end.episode, end.start, end.end, end.reason);
    if (logger_) logger_->info("keepaway episode {}: {} cycles, {}", end.episode, end.end - end.start, end.reason);
    ++k.episode;
    k.episode_start = state_.time;
    ++episodes_ended_;
    events.episode_end = end;
    say_referee(kTrainingMsg);
    keepaway_reset();
    events.keepaway_reset = true;
    return;
  }
  const double ka = sp.player_size + sp.kickable_margin + sp.ball_size;
  bool keeper_poss = false;
  for (std::uint8_t id : order_) {
    const PlayerState& p = state_.players[id];
    if (!p.enabled) continue;
    if ((p.pos - b).norm2() < ka * ka) {
      if (p.side == Side::kLeft) {
        keeper_poss = true;
      } else if (p.side == Side::kRight) {
        keeper_poss = false;
        ++k.takeover_count;
        break;
      }
    }
  }
  if (keeper_poss) k.takeover_count = 0;
}

}  // namespace minisim
