// The keepaway rules as rcssserver 15's KeepawayRef: episode end (out of the region, taken), the reset placement.
#include "minisim/core/keepaway_referee.hpp"

#include <cmath>

#include <spdlog/spdlog.h>

#include "minisim/core/episode_log.hpp"
#include "minisim/core/physics.hpp"

namespace minisim {
namespace {

constexpr int kTurnoverTime = 4;  // rcssserver TURNOVER_TIME

}  // namespace

KeepawayReferee::KeepawayReferee(const MatchParams& params, std::shared_ptr<spdlog::logger> logger)
    : params_(params), logger_(std::move(logger)) {}

void KeepawayReferee::count(WorldState& state) const {
  KeepawayState& k = state.keepaway;
  k.counted = true;
  k.episode = 1;
  k.episode_start = state.time;
  k.keepers = k.takers = 0;
  for (const auto& p : state.players) {
    if (!p.enabled) continue;
    if (p.side == Side::kLeft)
      ++k.keepers;
    else if (p.side == Side::kRight)
      ++k.takers;
  }
  if (log_) log_->write_header(k.keepers, k.takers, params_.server.keepaway_length, params_.server.keepaway_width);
  if (logger_) logger_->info("keepaway: {} keepers, {} takers", k.keepers, k.takers);
}

std::optional<EpisodeEnd> KeepawayReferee::step(WorldState& state, std::span<const std::uint8_t> order) const {
  const ServerParams& sp = params_.server;
  KeepawayState& k = state.keepaway;
  const Vec2 b = state.ball.pos;
  const bool inside = std::fabs(b.x) < sp.keepaway_length * 0.5 && std::fabs(b.y) < sp.keepaway_width * 0.5;
  const char reason = !inside ? 'o' : k.takeover_count >= kTurnoverTime ? 't' : 0;
  if (reason != 0) {
    const EpisodeEnd end{k.episode, k.episode_start, state.time, reason};
    if (log_) log_->write_episode(end.episode, end.start, end.end, end.reason);
    if (logger_) logger_->info("keepaway episode {}: {} cycles, {}", end.episode, end.end - end.start, end.reason);
    ++k.episode;
    k.episode_start = state.time;
    return end;
  }
  const double ka = sp.player_size + sp.kickable_margin + sp.ball_size;
  bool keeper_poss = false;
  for (const std::uint8_t id : order) {
    const PlayerState& p = state.players[id];
    if (!p.enabled || (p.pos - b).norm2() >= ka * ka) continue;
    if (p.side == Side::kLeft) {
      keeper_poss = true;
    } else if (p.side == Side::kRight) {
      keeper_poss = false;
      ++k.takeover_count;
      break;
    }
  }
  if (keeper_poss) k.takeover_count = 0;
  return std::nullopt;
}

void KeepawayReferee::reset(WorldState& state, std::span<const std::uint8_t> order, std::mt19937_64& rng) const {
  const ServerParams& sp = params_.server;
  KeepawayState& k = state.keepaway;
  const double hl = sp.keepaway_length * 0.5, hw = sp.keepaway_width * 0.5;
  int slot = k.keepers > 0 ? std::uniform_int_distribution<int>(0, k.keepers - 1)(rng) : 0;
  for (const std::uint8_t id : order) {
    PlayerState& p = state.players[id];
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
  state.ball.pos = {-hl + 4.0, -hw + 4.0};
  state.ball.vel = {};
  state.ball.accel = {};
  for (auto& p : state.players)
    if (p.enabled) physics::recover_all(p, params_.types[static_cast<std::size_t>(p.type)], sp);
  k.takeover_count = 0;
}

}  // namespace minisim
