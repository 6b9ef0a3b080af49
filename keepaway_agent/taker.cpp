// The taker role: rules in order (search, hold, mark, wait for a teammate holding the ball, intercept).
#include "keepaway_agent/taker.hpp"

#include <algorithm>
#include <limits>

#include "keepaway_agent/body_skills.hpp"

namespace keepaway {

namespace {

constexpr double kMarkDist_m = 4.0;

}  // namespace

CycleCommands Taker::act(const WorldModel& wm) const {
  CycleCommands c;
  const Region region = region_from(wm);
  c.turn_neck_deg = neck_toward(wm, region.center);
  const auto& ball = wm.ball();
  if (!ball.known() || ball.pos_conf < 0.1) {
    c.body = BodyCommand::turn(60.0);
    return c;
  }
  const auto mates = confident_teammates(wm, min_conf_);
  const auto keepers = confident_opponents(wm, min_conf_);
  const double my_dist = wm.self().pos.dist(ball.pos);
  int closer = 0;  // takers closer to the ball than me
  bool mate_has_ball = false;
  for (const auto& m : mates) {
    const double d = m.pos.dist(ball.pos);
    if (d < my_dist || (d == my_dist && m.unum < wm.self().unum)) ++closer;
    if (d <= wm.kickable_distance()) mate_has_ball = true;
  }
  if (wm.ball_kickable() && closer == 0) {
    c.body = hold_ball(wm, positions(keepers));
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
      c.body = go_to_point(wm, target, 1.0, 10.0);
      if (c.body.kind == BodyCommand::Kind::kNone) c.body = turn_to_point(wm, ball.pos, 10.0);
      return c;
    }
  }
  if (mate_has_ball) {
    c.body = turn_to_point(wm, ball.pos, 5.0);
    return c;
  }
  c.body = intercept(wm);
  return c;
}

}  // namespace keepaway
