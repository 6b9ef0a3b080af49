// Parameter tokens, range checks and heterogeneous player types (rcssserver's HeteroPlayer formulas).
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "minisim/core/match_params.hpp"
#include "minisim/core/param_ranges.hpp"
#include "minisim/core/param_tokens.hpp"

namespace minisim {
namespace {

std::string error_of(const std::string& token) {
  ServerParams sp;
  PlayerParams pp;
  try {
    apply_param_token(token, sp, pp);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ParamTokens, SetsServerAndPlayerParameters) {
  ServerParams sp;
  PlayerParams pp;
  apply_param_token("server::visible_angle=360", sp, pp);
  apply_param_token("server::keepaway=true", sp, pp);
  apply_param_token("server::keepaway_log_dir=/tmp/x", sp, pp);
  apply_param_token("player::random_seed=17", sp, pp);
  EXPECT_DOUBLE_EQ(sp.visible_angle, 360.0);
  EXPECT_TRUE(sp.keepaway);
  EXPECT_EQ(sp.keepaway_log_dir, "/tmp/x");
  EXPECT_EQ(pp.random_seed, 17);
}

TEST(ParamTokens, ErrorsNameTheParameterAndTheRange) {
  EXPECT_EQ(error_of("server::no_such_thing=1"), "unknown parameter server::no_such_thing");
  EXPECT_EQ(error_of("player::bogus=1"), "unknown parameter player::bogus");
  EXPECT_NE(error_of("server::ball_decay=abc").find("server::ball_decay"), std::string::npos);
  EXPECT_EQ(error_of("server::ball_decay=1.5"), "server::ball_decay=1.5 is out of range [0, 1]");
  EXPECT_EQ(error_of("server::visible_angle=400"), "server::visible_angle=400 is out of range [0, 360]");
  EXPECT_NE(error_of("server::ball_decay"), "");
  EXPECT_NE(error_of("client::x=1"), "");
  EXPECT_EQ(error_of("server::ball_decay=0.9"), "");
}

TEST(MatchParamsBuild, RefusesOutOfRangeValuesNamingTheRange) {
  ServerParams sp;
  sp.back_dash_rate = 2.0;
  try {
    MatchParams::build(sp, PlayerParams{}, 1);
    FAIL() << "expected a range error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "server::back_dash_rate=2 is out of range [0, 1]");
  }
  PlayerParams pp;
  pp.player_types = 0;
  EXPECT_THROW(MatchParams::build(ServerParams{}, pp, 1), std::invalid_argument);
}

TEST(PlayerTypes, EighteenTypesWithTypeZeroTheDefault) {
  const MatchParams mp = MatchParams::build(ServerParams{}, PlayerParams{}, 1234);
  ASSERT_EQ(mp.types.size(), 18u);
  const PlayerType& t0 = mp.types[0];
  EXPECT_DOUBLE_EQ(t0.player_speed_max, 1.05);
  EXPECT_DOUBLE_EQ(t0.stamina_inc_max, 45.0);
  EXPECT_DOUBLE_EQ(t0.kickable_margin, 0.7);
  EXPECT_DOUBLE_EQ(t0.effort_max, 1.0);
  EXPECT_EQ(mp.player.random_seed, 1234);
  EXPECT_NEAR(mp.kickable_area(0), 1.085, 1e-12);
  for (std::size_t i = 1; i < mp.types.size(); ++i) {
    const PlayerType& t = mp.types[i];
    EXPECT_EQ(t.id, static_cast<int>(i));
    const double dpr = t.dash_power_rate - 0.006;
    EXPECT_GE(dpr, -0.0012 - 1e-12);
    EXPECT_LE(dpr, 0.0008 + 1e-12);
    EXPECT_NEAR(t.stamina_inc_max, 45.0 + dpr * -6000.0, 1e-9);
    EXPECT_NEAR(t.inertia_moment, 5.0 + (t.player_decay - 0.4) * 25.0, 1e-9);
    EXPECT_NEAR(t.kick_rand, 0.1 + (t.kickable_margin - 0.7), 1e-9);
    EXPECT_NEAR(t.effort_max, 1.0 + (t.extra_stamina - 50.0) * -0.004, 1e-9);
    EXPECT_NEAR(t.effort_min, 0.6 + (t.extra_stamina - 50.0) * -0.004, 1e-9);
    EXPECT_GE(t.catchable_area_l_stretch, 1.0);
    EXPECT_LE(t.catchable_area_l_stretch, 1.3);
  }
  const MatchParams again = MatchParams::build(ServerParams{}, PlayerParams{}, 1234);
  EXPECT_DOUBLE_EQ(again.types[5].player_decay, mp.types[5].player_decay);
}

TEST(PlayerTypes, FormulasMatchTheTypesOfARealRcssserver) {
  // The same relations hold on the 18 player_type lines rcssserver 15.0.1 sent in the v15 transcript.
  std::ifstream in(std::string(KA_TEST_DATA_DIR) + "/transcripts/rcssserver15/v15_player.txt");
  std::string line;
  int checked = 0;
  auto field = [](const std::string& l, const std::string& name) {
    const auto at = l.find("(" + name + " ");
    return std::stod(l.substr(at + name.size() + 2));
  };
  while (std::getline(in, line)) {
    if (line.rfind("(player_type ", 0) != 0) continue;
    const double dpr = field(line, "dash_power_rate") - 0.006;
    EXPECT_NEAR(field(line, "stamina_inc_max"), 45.0 + dpr * -6000.0, 1e-3);
    EXPECT_NEAR(field(line, "inertia_moment"), 5.0 + (field(line, "player_decay") - 0.4) * 25.0, 1e-3);
    EXPECT_NEAR(field(line, "kick_rand"), 0.1 + (field(line, "kickable_margin") - 0.7), 1e-4);
    EXPECT_NEAR(field(line, "effort_max"), 1.0 + (field(line, "extra_stamina") - 50.0) * -0.004, 1e-4);
    ++checked;
  }
  EXPECT_EQ(checked, 18);
}

}  // namespace
}  // namespace minisim
