// rcssserver 15.0.1's dash, turn and kick effects and the movement step, as pure functions (rcssserver player.cpp).
#include "rcss_client/world/physics.hpp"

#include <algorithm>
#include <cmath>

namespace rcss::client::physics {

using protocol::normalize_deg;

double clamp_dash_power(const ServerParams& sp, double power) {
  return std::clamp(power, sp.min_dash_power, sp.max_dash_power);
}

double normalize_dash_dir(const ServerParams& sp, double dir_deg) {
  double dir = std::clamp(normalize_deg(dir_deg), sp.min_dash_angle, sp.max_dash_angle);
  if (sp.dash_angle_step > 1.0e-10) dir = sp.dash_angle_step * std::round(dir / sp.dash_angle_step);
  return dir;
}

double dash_dir_rate(const ServerParams& sp, double dir_deg) {
  const double a = std::fabs(normalize_deg(dir_deg));
  const double rate = a > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a - 90.0) / 90.0)
                               : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0);
  return std::clamp(rate, 0.0, 1.0);
}

Vec2 dash_accel(const ServerParams& sp, const PlayerType& t, double power, double dir_deg, double body_deg,
                double effort) {
  power = clamp_dash_power(sp, power);
  double dir = normalize_dash_dir(sp, dir_deg);
  const bool back = power < 0.0;
  const double eff = std::fabs(effort * power * dash_dir_rate(sp, dir) * t.dash_power_rate);
  if (back) dir += 180.0;
  Vec2 a = Vec2::polar_deg(eff, body_deg + dir);
  if (a.norm() > sp.player_accel_max) a = a * (sp.player_accel_max / a.norm());
  return a;
}

double turn_actual_deg(const ServerParams& sp, const PlayerType& t, double moment_deg, double speed) {
  const double m = std::clamp(moment_deg, sp.minmoment, sp.maxmoment);
  return m / (1.0 + t.inertia_moment * speed);
}

double turn_moment_for(const ServerParams& sp, const PlayerType& t, double angle_deg, double speed) {
  return std::clamp(normalize_deg(angle_deg) * (1.0 + t.inertia_moment * speed), sp.minmoment, sp.maxmoment);
}

double max_turn_deg(const ServerParams& sp, const PlayerType& t, double speed) {
  return std::fabs(turn_actual_deg(sp, t, sp.maxmoment, speed));
}

double kick_power_factor(const ServerParams& sp, const PlayerType& t, double ball_dist_m, double dir_diff_deg) {
  const double edge = std::max(0.0, ball_dist_m - t.player_size - sp.ball_size);
  return 1.0 - 0.25 * std::fabs(normalize_deg(dir_diff_deg)) / 180.0 - 0.25 * edge / t.kickable_margin;
}

double kick_effective_rate(const ServerParams& sp, const PlayerType& t, double ball_dist_m, double dir_diff_deg) {
  return t.kick_power_rate * kick_power_factor(sp, t, ball_dist_m, dir_diff_deg);
}

Vec2 kick_accel(const ServerParams& sp, const PlayerType& t, Vec2 player_pos, double body_deg, Vec2 ball_pos,
                double power, double dir_deg) {
  const Vec2 rel = ball_pos - player_pos;
  const double dist = rel.norm();
  if (dist > kickable_distance(sp, t)) return {};
  power = std::clamp(power, sp.minpower, sp.maxpower);
  const double dir = std::clamp(dir_deg, sp.minmoment, sp.maxmoment);
  const double dir_diff = normalize_deg(rel.dir_deg() - body_deg);
  const double a = power * kick_effective_rate(sp, t, dist, dir_diff);
  Vec2 accel = Vec2::polar_deg(a, body_deg + dir);
  if (accel.norm() > sp.ball_accel_max) accel = accel * (sp.ball_accel_max / accel.norm());
  return accel;
}

double kickable_distance(const ServerParams& sp, const PlayerType& t) {
  return t.player_size + t.kickable_margin + sp.ball_size;
}

void step_object(Vec2& pos, Vec2& vel, Vec2 accel, double accel_max, double speed_max, double decay) {
  if (accel.norm() > accel_max) accel = accel * (accel_max / accel.norm());
  vel += accel;
  if (vel.norm() > speed_max) vel = vel * (speed_max / vel.norm());
  pos += vel;
  vel *= decay;
}

double ball_travel(double v0, double decay, int n) { return v0 * (1.0 - std::pow(decay, n)) / (1.0 - decay); }

BallShot ball_first_speed_for(double dist, double end_speed, double decay, double speed_max) {
  // After n cycles a ball kicked at v0 has covered (v0 - v_n) / (1 - d) and moves at v_n = v0 d^n;
  // arriving at speed end_speed therefore needs v0 = end_speed + dist (1 - d).
  dist = std::max(0.0, dist);
  const double v0 = std::min(speed_max, end_speed + dist * (1.0 - decay));
  BallShot shot{v0, 0};
  if (dist <= 0.0) return shot;
  const double ratio = 1.0 - dist * (1.0 - decay) / v0;  // d^n
  shot.cycles =
      ratio <= 0.0 ? 1000 : std::max(1, static_cast<int>(std::ceil(std::log(ratio) / std::log(decay) - 1e-9)));
  return shot;
}

}  // namespace rcss::client::physics
