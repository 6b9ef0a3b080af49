// Kicking skills: kick_to_point (one kick, or up to three when one cannot give the needed velocity) and hold_ball.
#pragma once

#include <optional>

#include "rcss_client/skills/command.hpp"
#include "rcss_client/world/world_model.hpp"

namespace rcss::client::skills {

/// The (kick power dir) that changes the ball's velocity by `accel` (m/cycle), or nullopt when it needs more than
/// maxpower (or the ball is not kickable). Uses the current ball position for the distance/direction penalty.
std::optional<cmd::Kick> kick_for_accel(const WorldModel& wm, Vec2 accel);

/// Largest velocity change one kick can give the ball now, m/cycle (0 when not kickable).
double max_kick_accel(const WorldModel& wm);

/// A kick plan: this cycle's kick and how many kicks the whole plan takes (1 to 3).
struct KickPlan {
  cmd::Kick kick;
  int kicks = 1;
  Vec2 velocity;  ///< the ball velocity the final kick aims at, m/cycle
};

/// Plans kicking the ball to `target` (m) so that it arrives moving at `end_speed` m/cycle (ball_decay path).
/// One kick when it can give the velocity; otherwise first kicks that place the ball, inside the kickable area
/// of self's next position, where the final kick can; nullopt when the ball is not kickable.
std::optional<KickPlan> plan_kick_to_point(const WorldModel& wm, Vec2 target, double end_speed);
/// This cycle's kick of plan_kick_to_point.
std::optional<Command> kick_to_point(const WorldModel& wm, Vec2 target, double end_speed);

/// The ball's place relative to the body when held: player_size + ball_size + 0.7 * kickable_margin (0.875 m).
double hold_distance(const WorldModel& wm);
/// Keeps the ball in the kickable area, hold_distance() from self's next position, on the side away from the
/// nearest opponent within `threat_m` (in front of the body when none). nullopt when the ball is not kickable.
std::optional<Command> hold_ball(const WorldModel& wm, double threat_m = 5.0);

}  // namespace rcss::client::skills
