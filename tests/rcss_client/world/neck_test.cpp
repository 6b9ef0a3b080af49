// The world model with a turned neck: sees taken with head = body + neck keep the body direction, own kicks go
// along the body, and seen objects are placed along the head; regression test for the turn_neck body error.
#include <gtest/gtest.h>

#include <cmath>

#include "rcss_client/protocol/geometry.hpp"
#include "rcss_client/world/world_model.hpp"
#include "tests/rcss_client/world/world_test_support.hpp"

namespace rcss::client {
namespace {

using protocol::normalize_deg;
using protocol::See;
using protocol::SeenLine;
using protocol::Vec2;

/// A see from `pos` with the head (body + neck) at `head_deg`, 360-degree vision: every flag within 60 m and the
/// line the line of sight crosses, quantised to 0.1 m and whole degrees as rcssserver sends them.
See see_from(Vec2 pos, double head_deg) {
  See see = test::landmarks_seen_from(pos, head_deg);
  struct Line {
    SeenLine::Which which;
    double normal_deg, to_line_m;
  };
  const Line lines[] = {{SeenLine::Which::kLeft, 180.0, 52.5 + pos.x},
                        {SeenLine::Which::kRight, 0.0, 52.5 - pos.x},
                        {SeenLine::Which::kTop, -90.0, 34.0 + pos.y},
                        {SeenLine::Which::kBottom, 90.0, 34.0 - pos.y}};
  for (const auto& l : lines) {
    const double sight = normalize_deg(l.normal_deg - head_deg);
    if (std::fabs(sight) >= 90.0) continue;
    const double along = l.to_line_m * std::tan(sight * protocol::kRadPerDeg);
    const bool vertical = l.which == SeenLine::Which::kLeft || l.which == SeenLine::Which::kRight;
    if (std::fabs(vertical ? pos.y + along : pos.x + along) > (vertical ? 34.0 : 52.5)) continue;
    SeenLine seen;
    seen.which = l.which;
    seen.dir_deg = std::round(sight < 0.0 ? 90.0 + sight : sight - 90.0);
    seen.dist = std::round(l.to_line_m / std::cos(sight * protocol::kRadPerDeg) * 10.0) / 10.0;
    see.lines.push_back(seen);
    break;
  }
  return see;
}

protocol::SeenBall seen_ball(Vec2 self, double head_deg, Vec2 ball) {
  protocol::SeenBall b;
  b.dist = std::round(self.dist(ball) * 10.0) / 10.0;
  b.dir_deg = std::round(normalize_deg((ball - self).dir_deg() - head_deg));
  b.dist_chg = 0.0;
  b.dir_chg_deg = 0.0;
  return b;
}

WorldModel started_model() {
  WorldModel wm = test::keeper_model();
  protocol::ServerParams sp;
  sp.visible_angle = 360.0;
  wm.on_server_params(sp);
  return wm;
}

struct NeckCase {
  double body_deg, neck_deg;
};

class ClientWorldNeck : public ::testing::TestWithParam<NeckCase> {};

TEST_P(ClientWorldNeck, TurnNeckKeepsBodyAndKicksAlongTheBody) {
  const auto [body, neck] = GetParam();
  const Vec2 me{5.0, -3.0};
  WorldModel wm = started_model();
  protocol::SenseBody sb;
  sb.time = 1;
  wm.on_sense_body(sb);
  wm.on_see(see_from(me, body));
  ASSERT_LT(wm.self().pos.dist(me), 0.1);
  ASSERT_LT(protocol::angle_diff_deg(wm.self().body_deg, body), 1.0);

  // The agent turns its neck; the next sense_body reports it and the next see is taken along the new head.
  wm.on_turn_neck(neck);
  sb.time = 2;
  sb.turn_neck_count = 1;
  sb.head_angle_deg = neck;
  wm.on_sense_body(sb);
  EXPECT_DOUBLE_EQ(wm.self().neck_deg, neck);
  const double head = normalize_deg(body + neck);
  See see = see_from(me, head);
  ASSERT_EQ(see.lines.size(), 1u);                    // the line the head looks at gives the head direction
  const Vec2 ball = me + Vec2::polar_deg(0.7, body);  // resting just in front of the body
  see.ball = seen_ball(me, head, ball);
  wm.on_see(see);
  EXPECT_LT(protocol::angle_diff_deg(wm.self().body_deg, body), 1.0) << "body drifted by the neck angle";
  EXPECT_LT(protocol::angle_diff_deg(wm.self().head_deg(), head), 1.0);
  EXPECT_LT(wm.self().pos.dist(me), 0.1);
  EXPECT_LT(wm.ball().pos.dist(ball), 0.1) << "seen objects are placed along the head";

  // A straight kick (direction 0) drives the ball along the body, whatever the neck.
  wm.on_kick(50.0, 0.0);
  sb.time = 3;
  sb.kick_count = 1;
  wm.on_sense_body(sb);
  ASSERT_GT(wm.ball().vel.norm(), 0.3);
  EXPECT_LT(protocol::angle_diff_deg(wm.ball().vel.dir_deg(), body), 3.0);
}

INSTANTIATE_TEST_SUITE_P(Necks, ClientWorldNeck,
                         ::testing::Values(NeckCase{30.0, 50.0}, NeckCase{30.0, -62.0}, NeckCase{-120.0, -70.0},
                                           NeckCase{150.0, 90.0}, NeckCase{-10.0, -90.0}));

}  // namespace
}  // namespace rcss::client
