// Low-level keepaway skills on the world model: turn, go to a point, intercept, kick to a velocity, hold, pass.
#pragma once

#include <span>

#include "keepaway_agent/actions.hpp"
#include "rcss_client/world/world_model.hpp"

namespace keepaway {

/// Hold distances of the classic players: player_size + ball_size + ratio x kickable_margin, with ratio 0.7 for a
/// keeper and 0.3 for a taker.
inline constexpr double kKeeperHoldDist_m = 0.3 + 0.085 + 0.7 * 0.7;
inline constexpr double kTakerHoldDist_m = 0.3 + 0.085 + 0.3 * 0.7;

using rcss::client::WorldModel;
using rcss::protocol::Vec2;

/// Turns the body toward `target` (m); none when already within `tolerance_deg`.
BodyCommand turn_to_point(const WorldModel& wm, Vec2 target, double tolerance_deg = 0.5);
/// Turns toward `target` when more than `turn_threshold_deg` off, else dashes; none within `stop_within_m`.
/// With `back_up_within_m` > 0 (and a server allowing negative dashes) backs up to points that close behind.
/// When negative dashes are allowed it brakes before a big turn at speed (a turn at speed hardly turns).
BodyCommand go_to_point(const WorldModel& wm, Vec2 target, double stop_within_m, double turn_threshold_deg = 7.0,
                        double back_up_within_m = 0.0);

/// Cycles a player at `pos` needs to reach the ball's predicted path (no kick), capped at `horizon`;
/// `speed_m_per_cycle` its running speed, `lag_cycles` cycles lost accelerating or turning.
int cycles_to_ball(const WorldModel& wm, Vec2 pos, double speed_m_per_cycle, int lag_cycles, int horizon = 60);
/// The point (m) where self meets the ball's predicted path first.
Vec2 self_intercept_point(const WorldModel& wm, int* cycles = nullptr);
/// Runs to where self first meets the ball (backing up to points within `back_up_within_m` behind).
BodyCommand intercept(const WorldModel& wm, double back_up_within_m = 0.0);

/// The classic close interception for a ball nearly in reach: a dash along the body line that leaves the ball in
/// reach after the next step (running into it is allowed), else a turn after which one dash reaches it; none when
/// neither works.
BodyCommand intercept_close(const WorldModel& wm);

/// Runs straight at `target` (a ball an opponent controls, whose velocity says nothing about where it will be),
/// turning only when the body line misses it; running into it is allowed.
BodyCommand charge_at(const WorldModel& wm, Vec2 target);

/// A kick giving the ball velocity `vel` (m/cycle) after the kick, at most maxpower; `reached` tells if it was possible.
BodyCommand kick_to_velocity(const WorldModel& wm, Vec2 vel, bool* reached = nullptr);
/// Keeps the kickable ball about 0.875 m from the body, on the side away from the closest of `opponents` within 5 m;
/// with a region half size (m, centred on the origin) given, prefers the side that keeps the ball further inside.
BodyCommand hold_ball(const WorldModel& wm, std::span<const Vec2> opponents, Vec2 region_half_m = {0.0, 0.0},
                      double hold_dist_m = kKeeperHoldDist_m);
/// The pass kick toward `target` arriving with `end_speed` m/cycle; `reached` false when more kicks are needed.
BodyCommand pass_kick(const WorldModel& wm, Vec2 target, double end_speed, bool* reached = nullptr);
/// Neck moment that turns the head toward `target`, within the neck's range.
double neck_toward(const WorldModel& wm, Vec2 target);

}  // namespace keepaway
