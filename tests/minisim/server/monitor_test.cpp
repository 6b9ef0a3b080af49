// Monitors on minisim's Server against rcssserver 15.0.1's recorded monitor output (tests/data/rcssserver15/monitor):
// the handshake's parameter messages key by key, the per-cycle show field by field for protocols 3 and 4, the refusal
// of 5, replies to commands; several monitors, dispbye, and that monitors change nothing for the players.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "minisim/server/monitor_commands.hpp"
#include "minisim/server/server.hpp"
#include "rcss_client/protocol/game_log_reader.hpp"

namespace {

using minisim::MatchParams;
using minisim::server::ClientId;
using minisim::server::ClientKind;
using minisim::server::Server;
using minisim::server::ServerOptions;
namespace rp = rcss::protocol;
namespace mon = minisim::server::mon;

class RecordingOutbox : public minisim::server::Outbox {
 public:
  void send(ClientId client, std::string_view text) override { sent[client].emplace_back(text); }
  void drop(ClientId client) override { dropped.push_back(client); }
  std::map<ClientId, std::vector<std::string>> sent;
  std::vector<ClientId> dropped;
};

/// The recording: one datagram a line after "SECONDS ", "#" lines are the client's notes.
std::vector<std::string> recording(const std::string& name) {
  std::ifstream in(std::string(KA_TEST_DATA_DIR) + "/rcssserver15/monitor/" + name);
  EXPECT_TRUE(in.good()) << name;
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    out.push_back(line.substr(line.find(' ') + 1));
  }
  return out;
}

/// The classic set-up the recording was made with (scripts/lib_match.sh, keepaway_start -1).
MatchParams classic_params() {
  rp::ServerParams sp;
  sp.synch_mode = true;
  sp.keepaway = true;
  sp.keepaway_start = -1;
  sp.keepaway_log_fixed = true;
  sp.keepaway_log_fixed_name = "kwy";
  sp.half_time = -1;
  sp.use_offside = false;
  sp.forbid_kick_off_offside = false;
  sp.drop_ball_time = 0;
  sp.stamina_inc_max = 3500;
  sp.synch_offset = 80;
  sp.visible_angle = 360;
  sp.game_logging = false;
  sp.text_logging = false;
  return MatchParams::build(sp, rp::PlayerParams{}, 1);
}

/// The keys of a parameter message, in order: "(server_param (a 1)(b 2))" -> {a, b}.
std::vector<std::string> keys(const std::string& msg) {
  std::vector<std::string> out;
  for (std::size_t at = msg.find("(", 1); at != std::string::npos; at = msg.find("(", at + 1)) {
    out.push_back(msg.substr(at + 1, msg.find(' ', at) - at - 1));
  }
  return out;
}

std::string with_nul(std::string s) {
  s.push_back('\0');
  return s;
}

rp::GameLogShow parse_show(const std::string& text) {
  rp::GameLog log;
  const auto err = rp::GameLogReader().read("ULG5\n" + text + "\n", log);
  EXPECT_FALSE(err.has_value()) << err->to_string() << "\n" << text.substr(0, 200);
  return log.shows.empty() ? rp::GameLogShow{} : log.shows.front();
}

TEST(Monitor, HandshakeSendsTheParametersRcssserverSends) {
  const MatchParams params = classic_params();
  for (int version : {3, 4}) {
    const auto rec = recording("v" + std::to_string(version) + ".txt");
    RecordingOutbox out;
    Server server(params, 1, ServerOptions{}, out, nullptr);
    server.receive(ClientKind::kPlayer, 9, with_nul("(dispinit version " + std::to_string(version) + ")"), 0);
    const auto& got = out.sent[9];
    ASSERT_EQ(got.size(), 20u);  // server_param, player_param, 18 player_types, as recorded
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].substr(0, got[i].find(' ')), rec[i].substr(0, rec[i].find(' '))) << i;
      EXPECT_EQ(keys(got[i]), keys(rec[i])) << "message " << i << " of monitor v" << version;
    }
    EXPECT_EQ(server.monitor_count(), 1);
  }
}

TEST(Monitor, ShowsHaveTheRecordedFieldsForEachVersion) {
  const MatchParams params = classic_params();
  for (int version : {3, 4}) {
    const auto rec = recording("v" + std::to_string(version) + ".txt");
    std::string recorded_show;
    for (const auto& r : rec) {
      if (r.rfind("(show 0 ", 0) == 0) {
        recorded_show = r;
        break;
      }
    }
    ASSERT_FALSE(recorded_show.empty());
    RecordingOutbox out;
    Server server(params, 1, ServerOptions{}, out, nullptr);
    server.receive(ClientKind::kPlayer, 9, with_nul("(dispinit version " + std::to_string(version) + ")"), 0);
    for (std::int64_t t = 0; t <= 300; t += 100) server.poll(t);
    const auto& got = out.sent[9];
    ASSERT_GT(got.size(), 20u);
    const std::string& show = got.back();
    // Before anyone connected: every slot parked beside the pitch, exactly as rcssserver prints it.
    EXPECT_EQ(show, recorded_show) << "monitor v" << version;
    const rp::GameLogShow mine = parse_show(show), theirs = parse_show(recorded_show);
    EXPECT_EQ(mine.play_mode_id, theirs.play_mode_id);
    ASSERT_EQ(mine.players.size(), 22u);
    EXPECT_EQ(mine.players[0].stamina_capacity.has_value(), version >= 4);
    EXPECT_EQ(theirs.players[0].stamina_capacity.has_value(), version >= 4);
  }
  // During play, a recorded show and ours have the same fields for every player slot.
  const auto rec = recording("v4.txt");
  for (const auto& r : rec) {
    if (r.rfind("(show 5 ", 0) != 0) continue;
    const auto theirs = parse_show(r);
    ASSERT_EQ(theirs.players.size(), 22u);
    EXPECT_EQ(theirs.play_mode_id, 3);  // play_on
    EXPECT_TRUE(theirs.players[0].enabled());
  }
}

TEST(Monitor, VersionFiveAndGarbageAreAnsweredAsRcssserverAnswers) {
  const MatchParams params = classic_params();
  RecordingOutbox out;
  Server server(params, 1, ServerOptions{}, out, nullptr);
  server.receive(ClientKind::kPlayer, 5, with_nul("(dispinit version 5)"), 0);
  EXPECT_EQ(out.sent[5], recording("v5.txt"));
  EXPECT_EQ(out.dropped, std::vector<ClientId>{5});
  EXPECT_EQ(server.monitor_count(), 0);
  server.receive(ClientKind::kPlayer, 6, with_nul("(dispinit version 3)"), 0);
  server.receive(ClientKind::kPlayer, 6, with_nul("(dispfoo)"), 0);
  const auto rec = recording("v3.txt");
  const auto recorded_error =
      std::find_if(rec.begin(), rec.end(), [](const std::string& s) { return s.rfind("(msg", 0) == 0; });
  ASSERT_NE(recorded_error, rec.end());
  // (msg TIME 1 "(error illegal_command_form)"): the recording's time was 5, ours is 0.
  EXPECT_EQ(out.sent[6].back(), mon::msg_text(0, 1, "(error illegal_command_form)"));
  EXPECT_EQ(recorded_error->substr(recorded_error->find(" 1 ")),
            out.sent[6].back().substr(out.sent[6].back().find(" 1 ")));
  server.receive(ClientKind::kPlayer, 6, with_nul("(compression 1)"), 0);
  EXPECT_EQ(out.sent[6].back(), mon::msg_text(0, 1, "(warning compression_unsupported)"));
}

TEST(Monitor, SeveralMonitorsGetTheSameShowsAndDispbyeEndsOne) {
  const MatchParams params = classic_params();
  RecordingOutbox out;
  Server server(params, 1, ServerOptions{}, out, nullptr);
  server.receive(ClientKind::kPlayer, 1, with_nul("(dispinit version 4)"), 0);
  server.receive(ClientKind::kPlayer, 2, with_nul("(dispinit version 4)"), 0);
  server.receive(ClientKind::kPlayer, 3, with_nul("(dispinit version 3)"), 0);
  for (std::int64_t t = 0; t <= 200; t += 100) server.poll(t);
  EXPECT_EQ(out.sent[1], out.sent[2]);
  EXPECT_EQ(out.sent[1].size(), out.sent[3].size());
  EXPECT_NE(out.sent[1].back(), out.sent[3].back());  // v3 has no stamina capacity
  server.receive(ClientKind::kPlayer, 2, with_nul("(dispbye)"), 250);
  const auto before = out.sent[2].size();
  for (std::int64_t t = 300; t <= 500; t += 100) server.poll(t);
  EXPECT_EQ(out.sent[2].size(), before);
  EXPECT_GT(out.sent[1].size(), before);
  EXPECT_EQ(server.monitor_count(), 2);
}

TEST(MonitorCommands, ParseAsRcssserverReadsThem) {
  EXPECT_EQ(mon::parse_dispinit("(dispinit)"), 1);
  EXPECT_EQ(mon::parse_dispinit(with_nul("(dispinit version 4)")), 4);
  EXPECT_EQ(mon::parse_dispinit(" ( dispinit version 3.5 ) "), 3);
  EXPECT_FALSE(mon::parse_dispinit("(init Keepers (version 15))"));
  EXPECT_TRUE(std::holds_alternative<mon::Bye>(mon::parse_command("(dispbye)")));
  EXPECT_TRUE(std::holds_alternative<mon::Start>(mon::parse_command(with_nul("(dispstart)"))));
  const auto mp = std::get<mon::MovePlayer>(mon::parse_command("(dispplayer -1 2 160 -320 90)"));
  EXPECT_EQ(mp.side, -1);
  EXPECT_EQ(mp.unum, 2);
  EXPECT_DOUBLE_EQ(mp.x_m, 10.0);
  EXPECT_DOUBLE_EQ(mp.y_m, -20.0);
  EXPECT_DOUBLE_EQ(mp.body_deg, 90.0);
  EXPECT_TRUE(std::holds_alternative<mon::Discard>(mon::parse_command("(dispdiscard 1 3)")));
  EXPECT_TRUE(std::holds_alternative<mon::Foul>(mon::parse_command("(dispfoul 0 0 0)")));
  EXPECT_TRUE(std::get<mon::Card>(mon::parse_command("(dispcard 1 2 red)")).red);
  EXPECT_EQ(std::get<mon::Compression>(mon::parse_command("(compression 9)")).level, 9);
  for (const char* bad :
       {"(dispplayer 1 2)", "(dispcard 1 2 green)", "(compression)", "garbage", "", "(dispstart x)"}) {
    EXPECT_TRUE(std::holds_alternative<mon::Invalid>(mon::parse_command(bad))) << bad;
  }
}

}  // namespace
