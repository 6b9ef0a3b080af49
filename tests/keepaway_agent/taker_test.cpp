// The taker role on constructed world states: its first command after a reset, before any see, faces the ball from
// the corner it is put back at.
#include <gtest/gtest.h>

#include "keepaway_agent/taker.hpp"

namespace keepaway {
namespace {

using rcss::client::BallState;
using rcss::client::SelfState;

TEST(KeepawayTaker, AfterAResetWithoutASeeFacesTheBallFromTheTakersCorner) {
  WorldModel wm("takers");
  rcss::protocol::InitReply init;
  init.side = rcss::protocol::Side::kRight;
  init.unum = 1;
  wm.on_init(init);
  rcss::protocol::ServerParams sp;
  sp.keepaway = true;
  wm.on_server_params(sp);
  rcss::protocol::SenseBody sb;
  sb.time = 10;
  wm.on_sense_body(sb);
  SelfState s = wm.self();
  s.pos = {5.0, 5.0};  // where the last episode left him
  s.body_deg = 30.0;
  s.pos_conf = 1.0;
  wm.set_self(s);
  BallState b;
  b.pos = {3.0, 4.0};
  b.pos_conf = 1.0;
  b.last_seen_time = 10;
  wm.set_ball(b);
  rcss::protocol::Hear reset;
  reset.message = "training Keepaway 1";
  wm.on_hear(reset);
  sb.time = 11;
  wm.on_sense_body(sb);
  ASSERT_TRUE(wm.reset_this_cycle());
  const CycleCommands c = Taker().act(wm);
  // From the corner estimate (-8.5, 8.5) the ball at (-6, -6) lies at -80.2 deg: turn by that minus the body.
  ASSERT_EQ(c.body.kind, BodyCommand::Kind::kTurn);
  EXPECT_NEAR(c.body.dir_deg, -80.22 - 30.0, 0.05);
}

}  // namespace
}  // namespace keepaway
