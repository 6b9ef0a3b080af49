// rcssserver 15's physics as free functions: dash, turn, turn_neck, kick, object movement with noise, collisions,
// stamina. Internal to minisim_core (Simulation calls them in rcssserver's order); public for unit tests.
#pragma once

#include <random>

#include "minisim/core/match_params.hpp"
#include "minisim/core/world_state.hpp"

namespace minisim::physics {

/// Uniform draw in [lo, hi) (lo when the range is empty), as rcssserver's drand.
double drand(std::mt19937_64& rng, double lo, double hi);

/// The dash direction rcssserver uses: clamped to [min_dash_angle, max_dash_angle], rounded to dash_angle_step (deg).
double dash_direction_deg(const ServerParams& sp, double dir_deg);
/// The dash direction rate: 1 ahead, side_dash_rate at 90 deg, back_dash_rate at 180 deg (linear in between).
double dash_dir_rate(const ServerParams& sp, double dir_deg);
/// Applies (dash power dir): consumes stamina (double for back dashes) and queues the acceleration (m/cycle^2).
void dash(PlayerState& p, const PlayerType& t, const ServerParams& sp, double power, double dir_deg);
/// Applies (turn moment): body turns by moment * (1 + U(-player_rand, player_rand)) / (1 + inertia_moment * speed).
void turn(PlayerState& p, const PlayerType& t, const ServerParams& sp, double moment_deg, std::mt19937_64& rng);
/// Applies (turn_neck moment): neck angle += clamped moment, clamped to [minneckang, maxneckang].
void turn_neck(PlayerState& p, const ServerParams& sp, double moment_deg);
/// Whether the ball is within the type's kickable distance (player_size + kickable_margin + ball_size).
bool ball_kickable(const PlayerState& p, const PlayerType& t, const ServerParams& sp, const BallState& b);
/// The kick's effective power rate: kick_power_rate * (1 - 0.25 dir_diff/180 - 0.25 dist_ball/kickable_margin).
double kick_effective_rate(const PlayerState& p, const PlayerType& t, const ServerParams& sp, const BallState& b);
/// Applies (kick power dir) when kickable: queues the ball acceleration with kick_rand noise. Returns false if not.
bool kick(const PlayerState& p, const PlayerType& t, const ServerParams& sp, BallState& b, double power, double dir_deg,
          std::mt19937_64& rng);
/// Moves an object one cycle as MPObject::_inc: accel capped, speed capped, noise (length U(0, rand*|v|), direction
/// U(-pi, pi)), pos += v, v *= decay.
void move_object(Vec2& pos, Vec2& vel, Vec2& accel, double accel_max, double speed_max, double rand, double decay,
                 std::mt19937_64& rng);
/// Separates overlapping player-player and player-ball pairs as rcssserver's Stadium::collisions: each pass moves every
/// object to the mean of the positions its overlapping pairs send it to; collided objects get v *= -0.1.
void collisions(WorldState& w, const MatchParams& mp, std::mt19937_64& rng);
/// Stamina, effort, recovery and capacity update at the end of a cycle (Player::updateStamina).
void update_stamina(PlayerState& p, const PlayerType& t, const ServerParams& sp);
/// Restores stamina, effort, recovery and capacity (Player::recoverAll).
void recover_all(PlayerState& p, const PlayerType& t, const ServerParams& sp);

}  // namespace minisim::physics
