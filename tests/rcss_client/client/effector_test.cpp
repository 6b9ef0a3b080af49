// The effector: the cycle's datagram in rcssserver's command grammar, one body command, the world model told.
#include "rcss_client/effector.hpp"

#include <gtest/gtest.h>

#include "rcss_client/skills/body_command.hpp"
#include "rcss_client/world/world_model.hpp"

namespace rcss::client {
namespace {

TEST(Effector, WritesTheGrammarAndOneBodyCommandPerCycle) {
  WorldModel wm("keepers");
  Effector out(wm);
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(out.add(*skills::to_command(skills::BodyCommand::dash(100))));
  EXPECT_TRUE(out.add(cmd::TurnNeck{-12.5}));
  EXPECT_FALSE(out.add(cmd::Kick{50, 10}));  // a second body command: the server would execute one only
  EXPECT_TRUE(out.add(cmd::Say{"abc"}));
  EXPECT_FALSE(out.add(cmd::Done{}));  // the client ends synchronous cycles itself
  EXPECT_EQ(out.text(), "(dash 100)(turn_neck -12.5)(say \"abc\")");
  EXPECT_EQ(out.dropped_body_commands(), 1);
  EXPECT_FALSE(wm.kick_pending());

  out.clear();
  EXPECT_TRUE(out.add(*skills::to_command(skills::BodyCommand::kick(37.123456789, -90.0))));
  EXPECT_EQ(out.text(), "(kick 37.1235 -90)");
  EXPECT_TRUE(wm.kick_pending());  // the model was told, so its next prediction includes the kick
  out.clear();
  EXPECT_TRUE(out.add(*skills::to_command(skills::BodyCommand::turn(1e-9))));
  EXPECT_EQ(out.text(), "(turn 0)");
}

TEST(Effector, TellsTheWorldModelWhereTheDashLeads) {
  WorldModel told("keepers"), untold("keepers");
  Effector out(told);
  out.add(cmd::Dash{100, 0});
  EXPECT_NE(told.predicted_self_pos().x, untold.predicted_self_pos().x);
}

}  // namespace
}  // namespace rcss::client
