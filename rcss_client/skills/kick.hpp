// Kicking skills: kick_to_velocity (one kick), kick_to_point (a pass arriving at a speed) and hold_ball.
#pragma once

#include <span>

#include "rcss_client/skills/body_command.hpp"
#include "rcss_client/world/world_model.hpp"

namespace rcss::client::skills {

/// Default hold distance (m): player_size + ball_size + 0.7 x kickable_margin of the default player type.
inline constexpr double kHoldDist_m = 0.3 + 0.085 + 0.7 * 0.7;

/// A kick giving the ball velocity `vel` (m/cycle) after the kick, at most maxpower; `reached` tells if it was
/// possible.
BodyCommand kick_to_velocity(const WorldModel& wm, Vec2 vel, bool* reached = nullptr);
/// The kick toward `target` (m) that makes the ball arrive with `end_speed` m/cycle (ball_decay path); `reached`
/// false when one kick cannot give that velocity (the kick then gives what it can, and more kicks are needed).
BodyCommand kick_to_point(const WorldModel& wm, Vec2 target, double end_speed, bool* reached = nullptr);
/// Keeps the kickable ball `hold_dist_m` from self's next position, 45 degrees off the line away from the one of
/// `opponents` closest to the ball within 5 m (to the side that opponent is not heading for); with none close, keeps
/// it where it is when comfortably in reach. With a box half size (m, centred on the origin) given, hold points
/// within 1.5 m of its edge are avoided by taking the other side (or straight away).
BodyCommand hold_ball(const WorldModel& wm, std::span<const Vec2> opponents, Vec2 box_half_m = {0.0, 0.0},
                      double hold_dist_m = kHoldDist_m);

}  // namespace rcss::client::skills
