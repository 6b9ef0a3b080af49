// The world model after a reported ball collision: rcssserver separates ball and player around their midpoint and
// reverses the ball (x -0.1); a model that ignores (collision (ball)) believes a fast pass runs on through the body.
#include <gtest/gtest.h>

#include "rcss_client/world/world_model.hpp"
#include "tests/rcss_client/world/world_test_support.hpp"

namespace rcss::client {
namespace {

using protocol::Vec2;

/// A keeper at rest at the origin facing +x and a ball 1 m ahead coming straight at him at 1.5 m/cycle.
WorldModel ball_arriving() {
  WorldModel wm = test::keeper_model();
  protocol::SenseBody sb;
  sb.time = 1;
  wm.on_sense_body(sb);
  SelfState s = wm.self();
  s.pos = {0.0, 0.0};
  s.vel = {};
  s.body_deg = 0.0;
  s.pos_conf = 1.0;
  wm.set_self(s);
  BallState b;
  b.pos = {1.0, 0.0};
  b.vel = {-1.5, 0.0};
  b.pos_conf = b.vel_conf = 1.0;
  b.last_seen_time = 1;
  wm.set_ball(b);
  return wm;
}

TEST(ClientWorldCollision, ReportedBallCollisionSeparatesAndReversesTheBall) {
  WorldModel wm = ball_arriving();
  protocol::SenseBody sb;
  sb.time = 2;
  sb.collided_ball = true;
  wm.on_sense_body(sb);
  // The step takes the ball to (-0.5, 0) with velocity -1.41; the collision reverses it to +0.141 and pushes the two
  // apart around their midpoint (-0.25, 0) to touching distance, player_size + ball_size = 0.385 m.
  EXPECT_NEAR(wm.ball().vel.x, 0.141, 1e-9);
  EXPECT_NEAR(wm.ball().vel.y, 0.0, 1e-9);
  EXPECT_NEAR(wm.ball().pos.dist(wm.self().pos), 0.385, 1e-9);
  EXPECT_NEAR((wm.ball().pos + wm.self().pos).x / 2.0, -0.25, 1e-9);
  EXPECT_LT(wm.ball().pos.x, wm.self().pos.x);
}

TEST(ClientWorldCollision, WithoutTheReportTheBallRollsOn) {
  WorldModel wm = ball_arriving();
  protocol::SenseBody sb;
  sb.time = 2;
  wm.on_sense_body(sb);
  EXPECT_NEAR(wm.ball().vel.x, -1.41, 1e-9);
  EXPECT_NEAR(wm.ball().pos.x, -0.5, 1e-9);
}

}  // namespace
}  // namespace rcss::client
