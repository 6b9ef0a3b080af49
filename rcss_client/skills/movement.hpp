// Movement skills: turn_to (a point or direction, inertia at speed), go_to_point (turn then dash), intercept.
#pragma once

#include <optional>

#include "rcss_client/skills/command.hpp"
#include "rcss_client/world/world_model.hpp"

namespace rcss::client::skills {

/// A (turn) that points the body at field direction `dir_deg`, the moment scaled by 1 + inertia_moment * speed
/// (clamped to the server's moment range, so a large angle at speed takes several turns).
cmd::Turn turn_to_angle(const WorldModel& wm, double dir_deg);
/// A (turn) that points the body at `target` (m) as seen from where self will be after this cycle's drift.
cmd::Turn turn_to_point(const WorldModel& wm, Vec2 target);

/// How go_to_point moves.
struct GoToOptions {
  double tolerance_m = 0.5;         ///< within this of the target: nothing to do
  double turn_threshold_deg = 7.0;  ///< turn first when the body is more than this off the target direction
  double max_power = 100.0;         ///< dash power cap
};

/// One command towards `target`: a turn when the body is off by more than the threshold, else a dash whose
/// power brings self at most onto the target (slowing near it). nullopt when already within the tolerance.
std::optional<Command> go_to_point(const WorldModel& wm, Vec2 target, const GoToOptions& options = {});

/// Where and when self can first reach the ball.
struct InterceptPlan {
  bool reachable = false;  ///< false when the ball is unknown or out of reach within max_cycles
  int cycles = 0;          ///< cycles from now until self can have the ball within its kickable distance
  Vec2 point;              ///< predicted ball position at that cycle, m
};

/// Cycles a player of type `t` at `pos` with body `body_deg`, velocity `vel` and effort needs to come within
/// `reach_m` of `target` (one turn if the body is off, then full dashes). Large (1000) when beyond 100 cycles.
int cycles_to_reach(const protocol::ServerParams& sp, const protocol::PlayerType& t, Vec2 pos, Vec2 vel,
                    double body_deg, double effort, Vec2 target, double reach_m);

/// The earliest cycle at which self reaches the ball's predicted path (ball_decay), searching up to max_cycles.
InterceptPlan plan_intercept(const WorldModel& wm, int max_cycles = 50);
/// The command that moves self to the intercept point (nullopt when the ball is kickable or unreachable).
std::optional<Command> intercept(const WorldModel& wm, int max_cycles = 50);

}  // namespace rcss::client::skills
