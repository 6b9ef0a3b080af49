// Movement skills: rcssserver's dash and turn effects (via the client's physics) turned into one command a cycle.
#include "rcss_client/skills/movement.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "rcss_client/world/physics.hpp"

namespace rcss::client::skills {

using protocol::angle_diff_deg;
using protocol::normalize_deg;

namespace {

constexpr double kBrakeSpeed = 0.25;       // m/cycle above which a big turn is preceded by a braking dash
constexpr double kInterceptShort_m = 0.5;  // run to this far short of the meeting point
constexpr double kInterceptReach = 0.75;   // fraction of the kickable distance counted as "in reach" next cycle
constexpr double kDashReach = 0.95;        // a close interception's single dash must end this far inside the reach
constexpr double kTurnDashReach = 0.8;     // ... and a turn followed by a dash this far
constexpr double kChargeLane = 0.5;        // charge without turning while the target is this close to the body line

Vec2 self_next(const WorldModel& wm) { return wm.self().pos + wm.self().vel; }

double self_speed(const WorldModel& wm) { return wm.self().vel.norm(); }

}  // namespace

BodyCommand turn_to_point(const WorldModel& wm, Vec2 target, double tolerance_deg) {
  const Vec2 from = self_next(wm);
  const Vec2 d = target - from;
  if (d.norm2() < 1e-12) return BodyCommand::none();
  const double angle = normalize_deg(d.dir_deg() - wm.self().body_deg);
  if (std::fabs(angle) <= tolerance_deg) return BodyCommand::none();
  return BodyCommand::turn(physics::turn_moment_for(wm.server_params(), wm.self_type(), angle, self_speed(wm)));
}

BodyCommand go_to_point(const WorldModel& wm, Vec2 target, double stop_within_m, double turn_threshold_deg,
                        double back_up_within_m) {
  const auto& sp = wm.server_params();
  const auto& self = wm.self();
  const Vec2 next = self_next(wm);
  const Vec2 d = target - next;
  const double dist = d.norm();
  if (target.dist(self.pos) <= stop_within_m || dist <= stop_within_m * 0.5) return BodyCommand::none();
  const double angle = normalize_deg(d.dir_deg() - self.body_deg);
  // rcssserver 15 dashes backwards at full rate (min_dash_power -100): back up to points close behind.
  const double back_angle = normalize_deg(angle - 180.0);
  // Only when no turn is needed, so the choice does not flip between cycles.
  const bool backwards =
      sp.min_dash_power < 0.0 && dist < back_up_within_m && std::fabs(back_angle) <= turn_threshold_deg;
  const double steer = backwards ? back_angle : angle;
  if (std::fabs(steer) > turn_threshold_deg) {
    // A big turn at speed hardly turns (moment / (1 + inertia x speed)): brake first when dashing backwards is allowed.
    const double turned = physics::turn_actual_deg(
        sp, wm.self_type(), physics::turn_moment_for(sp, wm.self_type(), steer, self_speed(wm)), self_speed(wm));
    const Vec2 fwd = Vec2::polar_deg(1.0, self.body_deg);
    const double vel_fwd = self.vel.x * fwd.x + self.vel.y * fwd.y;
    if (sp.min_dash_power < 0.0 && std::fabs(turned) < 0.5 * std::fabs(steer) && std::fabs(vel_fwd) > kBrakeSpeed) {
      const double rate = wm.self_type().dash_power_rate * std::max(self.effort, 1e-3);
      return BodyCommand::dash(std::clamp(-vel_fwd / rate, sp.min_dash_power, sp.maxpower));
    }
    return BodyCommand::turn(physics::turn_moment_for(sp, wm.self_type(), steer, self_speed(wm)));
  }
  // Dash just enough to reach the point next cycle (full power when further).
  const Vec2 body_dir = Vec2::polar_deg(backwards ? -1.0 : 1.0, self.body_deg);
  const Vec2 to = target - self.pos;
  const double need = (to.x * body_dir.x + to.y * body_dir.y) - (self.vel.x * body_dir.x + self.vel.y * body_dir.y);
  const double rate = wm.self_type().dash_power_rate * std::max(self.effort, 1e-3);
  const double power = std::clamp(need / rate, 0.0, backwards ? -sp.min_dash_power : sp.maxpower);
  return BodyCommand::dash(backwards ? -power : power);
}

int cycles_to_ball(const WorldModel& wm, Vec2 pos, double speed, int lag_cycles, int horizon) {
  const double reach = wm.kickable_distance() * 0.9;
  for (int t = 0; t < horizon; ++t) {
    const Vec2 b = wm.ball_pos_after(t);
    const double need = pos.dist(b) - reach;
    if (need <= 0.0) return t;
    if (t > lag_cycles && need <= speed * (t - lag_cycles)) return t;
  }
  return horizon;
}

Vec2 self_intercept_point(const WorldModel& wm, int* cycles) {
  const auto& self = wm.self();
  const auto& type = wm.self_type();
  const double reach = wm.kickable_distance() * 0.9;
  constexpr int kHorizon = 60;
  // Distance covered by n full dashes from rest on top of the drift (rcssserver: accelerate, cap, move, decay).
  std::array<double, kHorizon + 1> covered{};
  const double accel = std::min(wm.server_params().maxpower * type.dash_power_rate * std::max(self.effort, 1e-3),
                                wm.server_params().player_accel_max);
  double u = 0.0;
  for (int n = 1; n <= kHorizon; ++n) {
    u = std::min(u + accel, type.player_speed_max);
    covered[static_cast<std::size_t>(n)] = covered[static_cast<std::size_t>(n - 1)] + u;
    u *= type.player_decay;
  }
  for (int t = 0; t < kHorizon; ++t) {
    const Vec2 b = wm.ball_pos_after(t);
    const Vec2 from = wm.self_pos_after(t);
    const double need = from.dist(b) - reach;
    const double off = angle_diff_deg((b - self.pos).dir_deg(), self.body_deg);
    const int lag = off > 10.0 ? 1 : 0;
    if (need <= 0.0 || (t > lag && need <= covered[static_cast<std::size_t>(t - lag)])) {
      if (cycles) *cycles = t;
      return b;
    }
  }
  if (cycles) *cycles = kHorizon;
  return wm.ball_pos_after(kHorizon);
}

BodyCommand intercept(const WorldModel& wm, double back_up_within_m) {
  // The ball comes within reach next cycle without a dash: do not run into it (a collision would bounce it away).
  if (self_next(wm).dist(wm.ball_pos_after(1)) < wm.kickable_distance() * kInterceptReach) {
    return turn_to_point(wm, wm.ball_pos_after(1), 20.0);
  }
  Vec2 p = self_intercept_point(wm);
  const Vec2 back = wm.self().pos - p;
  if (back.norm() > kInterceptShort_m) p += back * (kInterceptShort_m / back.norm());  // stop short, ball in reach
  BodyCommand c = go_to_point(wm, p, 0.0, 10.0, back_up_within_m);
  if (c.kind == BodyCommand::Kind::kNone) c = turn_to_point(wm, wm.ball().pos, 5.0);
  return c;
}

BodyCommand intercept_close(const WorldModel& wm) {
  const auto& sp = wm.server_params();
  const auto& type = wm.self_type();
  const auto& self = wm.self();
  const double kickable = wm.kickable_distance();
  // Where one dash along the body line (any power, backwards included) puts me after the next step.
  auto after_dash = [&](Vec2 pos, Vec2 vel, double body_deg, double power) {
    physics::step_object(pos, vel, physics::dash_accel(sp, type, power, 0.0, body_deg, std::max(self.effort, 1e-3)),
                         sp.player_accel_max, type.player_speed_max, type.player_decay);
    return pos;
  };
  // The dash power that leaves the ball just in front of the body (or as close as the line allows).
  auto power_toward = [&](Vec2 from, double body_deg, Vec2 ball) {
    const Vec2 dir = Vec2::polar_deg(1.0, body_deg);
    const Vec2 rel = ball - from;
    const double along = rel.x * dir.x + rel.y * dir.y;
    const double side = std::fabs(rel.x * dir.y - rel.y * dir.x);
    const double front = type.player_size + sp.ball_size + type.kickable_margin / 6.0;
    const double shift = side < front ? along - std::sqrt(front * front - side * side) : along;
    const double rate = type.dash_power_rate * std::max(self.effort, 1e-3);
    return std::clamp(shift / rate, sp.min_dash_power, sp.maxpower);
  };
  const Vec2 ball1 = wm.ball_pos_after(1);
  const Vec2 drift1 = self.pos + self.vel;
  const double power1 = power_toward(drift1, self.body_deg, ball1);
  if (after_dash(self.pos, self.vel, self.body_deg, power1).dist(ball1) < kDashReach * kickable) {
    return BodyCommand::dash(power1);
  }
  // A turn now toward where the ball will be, then one dash, reaching it the cycle after.
  const Vec2 ball2 = wm.ball_pos_after(2);
  const double want = normalize_deg((ball2 - drift1).dir_deg() - self.body_deg);
  const double moment = physics::turn_moment_for(sp, type, want, self_speed(wm));
  const double body2 = normalize_deg(self.body_deg + physics::turn_actual_deg(sp, type, moment, self_speed(wm)));
  const Vec2 vel2 = self.vel * type.player_decay;
  const double power2 = power_toward(drift1 + vel2, body2, ball2);
  if (after_dash(drift1, vel2, body2, power2).dist(ball2) < kTurnDashReach * kickable) return BodyCommand::turn(moment);
  return BodyCommand::none();
}

BodyCommand charge_at(const WorldModel& wm, Vec2 target) {
  const auto& self = wm.self();
  const Vec2 rel = target - self_next(wm);
  const Vec2 dir = Vec2::polar_deg(1.0, self.body_deg);
  const double along = rel.x * dir.x + rel.y * dir.y;
  const double side = std::fabs(rel.x * dir.y - rel.y * dir.x);
  if (along > 0.0 && side < kChargeLane * wm.kickable_distance()) {
    const double rate = wm.self_type().dash_power_rate * std::max(self.effort, 1e-3);
    return BodyCommand::dash(std::clamp(along / rate, 0.0, wm.server_params().maxpower));
  }
  return turn_to_point(wm, target, 0.0);
}

double neck_toward(const WorldModel& wm, Vec2 target) {
  const auto& sp = wm.server_params();
  const auto& self = wm.self();
  const double want =
      std::clamp(normalize_deg((target - self.pos).dir_deg() - self.body_deg), sp.minneckang, sp.maxneckang);
  return want - self.neck_deg;
}

}  // namespace rcss::client::skills
