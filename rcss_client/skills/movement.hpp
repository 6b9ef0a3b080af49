// Movement skills: turn_to_point, go_to_point (braking and backing up), the interception search, intercept,
// intercept_close, charge_at, and the neck moment toward a point.
#pragma once

#include "rcss_client/skills/body_command.hpp"
#include "rcss_client/world/world_model.hpp"

namespace rcss::client::skills {

/// Turns the body toward `target` (m) as seen from self's next position; none when already within `tolerance_deg`.
BodyCommand turn_to_point(const WorldModel& wm, Vec2 target, double tolerance_deg = 0.5);
/// Turns toward `target` when more than `turn_threshold_deg` off, else dashes; none within `stop_within_m`.
/// With `back_up_within_m` > 0 (and a server allowing negative dashes) backs up to points that close behind.
/// When negative dashes are allowed it brakes before a big turn at speed (a turn at speed hardly turns).
BodyCommand go_to_point(const WorldModel& wm, Vec2 target, double stop_within_m, double turn_threshold_deg = 7.0,
                        double back_up_within_m = 0.0);

/// Cycles a player at `pos` needs to reach the ball's predicted path (no kick), capped at `horizon`;
/// `speed_m_per_cycle` its running speed, `lag_cycles` cycles lost accelerating or turning.
int cycles_to_ball(const WorldModel& wm, Vec2 pos, double speed_m_per_cycle, int lag_cycles, int horizon = 60);
/// The point (m) where self meets the ball's predicted path first; `cycles` (if given) gets when (at most 60).
Vec2 self_intercept_point(const WorldModel& wm, int* cycles = nullptr);
/// Runs to where self first meets the ball (backing up to points within `back_up_within_m` behind).
BodyCommand intercept(const WorldModel& wm, double back_up_within_m = 0.0);

/// The close interception of a ball nearly in reach: a dash along the body line that leaves the ball in reach after
/// the next step (running into it is allowed), else a turn after which one dash reaches it; none when neither works.
BodyCommand intercept_close(const WorldModel& wm);

/// Runs straight at `target` (a ball an opponent controls, whose velocity says nothing about where it will be),
/// turning only when the body line misses it; running into it is allowed.
BodyCommand charge_at(const WorldModel& wm, Vec2 target);

/// Neck moment (deg) that turns the head toward `target`, within the neck's range.
double neck_toward(const WorldModel& wm, Vec2 target);

}  // namespace rcss::client::skills
