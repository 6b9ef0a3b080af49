// The taker role: rules in order (search, hold, mark, wait for a teammate holding the ball, intercept).
#include "keepaway_agent/taker.hpp"

#include <algorithm>
#include <limits>

#include "rcss_client/skills/skills.hpp"

namespace keepaway {

namespace skills = rcss::client::skills;

namespace {

/// The classic taker's hold distance: player_size + ball_size + 0.3 x kickable_margin (m).
constexpr double kTakerHoldDist_m = 0.3 + 0.085 + 0.3 * 0.7;

constexpr double kMarkDist_m = 4.0;
constexpr double kResetInward_m = 1.5;  // mean inward shift of a taker's start position after a reset
constexpr double kHeldReach = 1.5;      // a keeper this many kickable distances from the ball still controls it

}  // namespace

CycleCommands Taker::act(const WorldModel& wm) const {
  CycleCommands c;
  const Region region = region_from(wm);
  c.turn_neck_deg = skills::neck_toward(wm, region.center);
  const auto& ball = wm.ball();
  if (!ball.known() || ball.pos_conf < 0.1) {
    c.body = BodyCommand::turn(60.0);
    return c;
  }
  if (wm.reset_this_cycle() && !wm.seen_this_cycle()) {
    // The referee has just moved everybody and no see has come yet: takers start in the (-L/2, +W/2) corner, moved
    // inward by up to 3 m, and the ball rests at (-L/2 + 4, -W/2 + 4). Face it from there (velocities are zero).
    const Vec2 half{region.length_m / 2.0, region.width_m / 2.0};
    const Vec2 corner = region.center + Vec2{-half.x + kResetInward_m, half.y - kResetInward_m};
    c.body = BodyCommand::turn(rcss::protocol::normalize_deg((ball.pos - corner).dir_deg() - wm.self().body_deg));
    return c;
  }
  const auto mates = confident_teammates(wm, min_conf_);
  const auto keepers = confident_opponents(wm, min_conf_);
  const double my_dist = wm.self().pos.dist(ball.pos);
  int closer = 0;  // takers closer to the ball than me
  double mate_dist = std::numeric_limits<double>::infinity();
  for (const auto& m : mates) {
    const double d = m.pos.dist(ball.pos);
    if (d < my_dist || (d == my_dist && m.unum < wm.self().unum)) ++closer;
    mate_dist = std::min(mate_dist, d);
  }
  double keeper_dist = std::numeric_limits<double>::infinity();
  Vec2 holder;
  for (const auto& k : keepers) {
    const double d = k.pos.dist(ball.pos);
    if (d < keeper_dist) {
      keeper_dist = d;
      holder = k.pos;
    }
  }
  if (wm.ball_kickable() && closer == 0) {
    c.body = skills::hold_ball(wm, positions(keepers), {0.0, 0.0}, kTakerHoldDist_m);
    return c;
  }
  if (mates.size() + 1 > 2 && closer >= 2 && !keepers.empty()) {
    // Mark the most open keeper that does not have the ball: 4 m from it toward the ball.
    const PlayerSpot* best = nullptr;
    double best_open = -1.0;
    double holder_dist = std::numeric_limits<double>::infinity();
    const PlayerSpot* holder = nullptr;
    for (const auto& k : keepers) {
      const double d = k.pos.dist(ball.pos);
      if (d < holder_dist) {
        holder_dist = d;
        holder = &k;
      }
    }
    for (const auto& k : keepers) {
      if (&k == holder) continue;
      double open = std::numeric_limits<double>::infinity();
      for (const auto& m : mates) open = std::min(open, m.pos.dist(k.pos));
      open = std::min(open, wm.self().pos.dist(k.pos) + 1e-6);
      if (open > best_open) {
        best_open = open;
        best = &k;
      }
    }
    if (best != nullptr) {
      const Vec2 to_ball = ball.pos - best->pos;
      const double len = to_ball.norm();
      const Vec2 target = len > kMarkDist_m ? best->pos + to_ball * (kMarkDist_m / len) : best->pos + to_ball * 0.5;
      c.body = skills::go_to_point(wm, target, 1.0, 10.0);
      if (c.body.kind == BodyCommand::Kind::kNone) c.body = skills::turn_to_point(wm, ball.pos, 10.0);
      return c;
    }
  }
  // A teammate has the ball (closest of all players and in reach): leave it to him.
  if (mate_dist < my_dist && mate_dist < keeper_dist && mate_dist <= wm.kickable_distance()) {
    c.body = skills::turn_to_point(wm, ball.pos, 5.0);
    return c;
  }
  // A keeper controls the ball: run at him. The ball moves around him from cycle to cycle (his hold kicks), so a
  // believed ball, predicted from the last sighting in a cycle without a see, is often a metre off and a taker that
  // chases it turns back and forth; the keeper moves little and the ball stays within his reach.
  if (keeper_dist <= kHeldReach * wm.kickable_distance() && keeper_dist < my_dist) {
    c.body = skills::charge_at(wm, holder);
    return c;
  }
  c.body = skills::intercept_close(wm);
  if (c.body.kind == BodyCommand::Kind::kNone) c.body = skills::intercept(wm);
  return c;
}

}  // namespace keepaway
