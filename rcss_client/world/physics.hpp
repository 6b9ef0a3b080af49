// rcssserver's command effects as pure functions (dash, turn, kick, movement step), shared by the world model and
// skills.
#pragma once

#include "rcss_client/protocol/geometry.hpp"
#include "rcss_client/protocol/messages.hpp"
#include "rcss_client/protocol/params.hpp"

namespace rcss::client::physics {

using protocol::PlayerType;
using protocol::ServerParams;
using protocol::Vec2;

/// Dash power clamped to [min_dash_power, max_dash_power].
double clamp_dash_power(const ServerParams& sp, double power);
/// Dash direction clamped to [min_dash_angle, max_dash_angle] and rounded to dash_angle_step (deg).
double normalize_dash_dir(const ServerParams& sp, double dir_deg);
/// The direction factor of a dash: 1 forwards, side_dash_rate at 90 deg, back_dash_rate backwards.
double dash_dir_rate(const ServerParams& sp, double dir_deg);
/// Acceleration (m/cycle^2) of a dash of `power` at `dir_deg` from the body at `body_deg`, with the given effort.
/// Ignores the stamina limit (a tired player's power is lower: pass the power it can afford).
Vec2 dash_accel(const ServerParams& sp, const PlayerType& t, double power, double dir_deg, double body_deg,
                double effort);
/// Body rotation (deg) of (turn moment) at speed `speed` m/cycle: moment / (1 + inertia_moment * speed).
double turn_actual_deg(const ServerParams& sp, const PlayerType& t, double moment_deg, double speed);
/// The moment needed to rotate by `angle_deg` at speed `speed`, clamped to [minmoment, maxmoment].
double turn_moment_for(const ServerParams& sp, const PlayerType& t, double angle_deg, double speed);
/// Largest body rotation one turn can give at speed `speed` (deg, >= 0).
double max_turn_deg(const ServerParams& sp, const PlayerType& t, double speed);

/// The fraction of kick power that reaches the ball: 1 - 0.25*dir_diff/180 - 0.25*edge_dist/kickable_margin,
/// with dir_diff the ball's direction off the body (deg) and edge_dist = dist - player_size - ball_size (m).
double kick_power_factor(const ServerParams& sp, const PlayerType& t, double ball_dist_m, double dir_diff_deg);
/// kick_power_rate times kick_power_factor: ball acceleration per unit of kick power (m/cycle^2).
double kick_effective_rate(const ServerParams& sp, const PlayerType& t, double ball_dist_m, double dir_diff_deg);
/// The ball acceleration of (kick power dir) by a player at `player_pos` with body `body_deg`, ball at `ball_pos`,
/// capped at ball_accel_max; zero when the ball is beyond the kickable distance.
Vec2 kick_accel(const ServerParams& sp, const PlayerType& t, Vec2 player_pos, double body_deg, Vec2 ball_pos,
                double power, double dir_deg);
/// Kickable distance (player_size + kickable_margin + ball_size) of a type, m.
double kickable_distance(const ServerParams& sp, const PlayerType& t);

/// One rcssserver movement step of an object: vel += accel (capped at accel_max), speed capped, pos += vel, vel *=
/// decay.
void step_object(Vec2& pos, Vec2& vel, Vec2 accel, double accel_max, double speed_max, double decay);

/// Distance a ball with initial speed v0 covers in n cycles with decay d: v0 (1 - d^n) / (1 - d).
double ball_travel(double v0, double decay, int n);
/// Initial speed for a ball to cover `dist` m and arrive there moving at `end_speed` m/cycle (capped at speed_max),
/// and the cycles it takes (1000 when the capped speed cannot cover the distance).
struct BallShot {
  double first_speed = 0.0;  ///< m/cycle right after the kick
  int cycles = 0;            ///< cycles to cover the distance
};
BallShot ball_first_speed_for(double dist, double end_speed, double decay, double speed_max);

}  // namespace rcss::client::physics
