// The referees that matter with keepaway settings: time, stuck ball (drop_ball_time), and the KeepawayReferee's
// cycle with what the Simulation does around it (the referee's say, paired-episode reseeding).
#include <cmath>

#include <spdlog/spdlog.h>

#include "minisim/core/physics.hpp"
#include "minisim/core/simulation.hpp"

namespace minisim {
namespace {
/// |v| as rcssserver computes it (sqrt of the squared length).
inline double len(Vec2 v) { return std::sqrt(v.norm2()); }
}  // namespace
namespace {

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

void Simulation::keepaway_reset() {
  // Paired episodes: every stream restarts from (base, episode), so an episode does not depend on the ones before.
  if (episode_reseed_) {
    streams_ =
        RandomStreams(*episode_reseed_ + 0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(state_.keepaway.episode));
  }
  keepaway_.reset(state_, order_, streams_.referee);
}

void Simulation::keepaway_step(StepEvents& events) {
  if (state_.play_mode != PlayMode::kPlayOn || !state_.keepaway.counted) return;
  const std::optional<EpisodeEnd> end = keepaway_.step(state_, order_);
  if (!end) return;
  ++episodes_ended_;
  events.episode_end = end;
  say_referee(kTrainingMsg);
  keepaway_reset();
  events.keepaway_reset = true;
}

}  // namespace minisim
