// Tests of the game log writer against rcssserver 15.0.1's recorded keepaway .rcg: a short in-process 3v2 match with
// the recording's tokens must give the same header, kinds of lines in the same order, show fields of the same count
// and formatting, and the same parameter lines but for values that legitimately differ; bad settings give errors.
#include "minisim/server/game_log_writer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "minisim/core/simulation.hpp"
#include "minisim/server/param_messages.hpp"
#include "minisim/server/server.hpp"
#include "minisim/server/server_config.hpp"
#include "tests/support/process_support.hpp"

namespace {

namespace fs = std::filesystem;
namespace rp = rcss::protocol;
using minisim::MatchParams;
using minisim::server::ClientId;
using minisim::server::ClientKind;
using minisim::server::GameLogWriter;

const fs::path kFixture = fs::path(KA_TEST_DATA_DIR) / "rcssserver15" / "game_log" / "keepaway_3v2.rcg";

class NullOutbox : public minisim::server::Outbox {
 public:
  void send(ClientId, std::string_view) override {}
  void drop(ClientId) override {}
};

/// The recording's server tokens (scripts/lib_match.sh's ka_classic_server_args, then keepaway_start and game log).
std::vector<std::string> recording_tokens(const fs::path& dir) {
  return {"server::synch_mode=true",
          "server::keepaway=true",
          "server::keepaway_start=-1",
          "server::keepaway_logging=true",
          "server::keepaway_log_dir=" + dir.string(),
          "server::keepaway_log_fixed=true",
          "server::keepaway_log_fixed_name=kwy",
          "server::half_time=-1",
          "server::use_offside=false",
          "server::forbid_kick_off_offside=false",
          "server::drop_ball_time=0",
          "server::stamina_inc_max=3500",
          "server::synch_offset=80",
          "server::visible_angle=360",
          "server::game_logging=false",
          "server::text_logging=false",
          "server::port=34019",
          "server::coach_port=34020",
          "server::olcoach_port=34021",
          "server::keepaway_start=1",
          "server::game_logging=true",
          "server::game_log_dir=" + dir.string(),
          "server::game_log_fixed=true",
          "server::game_log_fixed_name=rcssserver"};
}

MatchParams build_params(const std::vector<std::string>& tokens, std::uint64_t seed = 7) {
  auto config = minisim::server::parse_command_line(tokens);
  config.player.random_seed = static_cast<int>(seed & 0x7fffffff);  // as minisim's main does
  return MatchParams::build(config.server, config.player, seed);
}

std::tm fixed_time() {
  std::tm t{};
  t.tm_year = 2026 - 1900;
  t.tm_mon = 11;
  t.tm_mday = 18;
  t.tm_hour = 8;
  t.tm_min = 28;
  return t;
}

/// Plays `cycles` synchronous cycles of a scripted 3v2 match (kick-off by keepaway_start) with a game log.
std::string play_match(const MatchParams& params, int cycles) {
  NullOutbox out;
  minisim::server::Server server(params, 3, {}, out, nullptr);
  auto log = GameLogWriter::open(params, fixed_time());
  server.set_game_log(log);
  server.poll(0);
  const char* teams[] = {"keepers", "keepers", "keepers", "takers", "takers"};
  for (ClientId c = 1; c <= 5; ++c)
    server.receive(ClientKind::kPlayer, c, std::string("(init ") + teams[c - 1] + " (version 15))" + '\0', 0);
  for (int i = 1; i <= cycles + 10; ++i) {
    const std::int64_t now = i * 100;
    for (ClientId c = 1; c <= 5; ++c) {
      std::string cmd = c <= 3 ? (i % 3 == 0 ? "(kick 40 30)" : i % 3 == 1 ? "(turn 25)" : "(dash 60)") : "(dash 100)";
      if (c == 2 && i % 4 == 0) cmd += "(turn_neck 30)";
      server.receive(ClientKind::kPlayer, c, cmd + "(done)" + '\0', now);
    }
    server.poll(now);
  }
  const std::string path = log->finish(server.simulation());
  EXPECT_EQ(path, (fs::path(params.server.game_log_dir) / "rcssserver.rcg").string());
  return ka::test::slurp(path);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string kind_of(const std::string& line) {
  if (line.rfind("ULG", 0) == 0) return line;
  return line.substr(1, line.find_first_of(" )") - 1);
}

/// The kinds of lines with repeats collapsed: ULG5 server_param player_param player_type playmode team show msg.
std::vector<std::string> kind_sequence(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (const auto& l : lines)
    if (out.empty() || out.back() != kind_of(l)) out.push_back(kind_of(l));
  return out;
}

std::vector<std::string> lines_of_kind(const std::vector<std::string>& lines, const std::string& kind) {
  std::vector<std::string> out;
  for (const auto& l : lines)
    if (kind_of(l) == kind) out.push_back(l);
  return out;
}

std::vector<std::pair<std::string, std::string>> param_pairs(const std::string& line) {
  std::vector<std::pair<std::string, std::string>> out;
  const std::regex pair(R"(\(([a-z_0-9]+) ("[^"]*"|[^()]*)\))");
  for (auto it = std::sregex_iterator(line.begin(), line.end(), pair); it != std::sregex_iterator(); ++it)
    out.emplace_back((*it)[1], (*it)[2]);
  return out;
}

/// One show field: its role (ball.x, l1.state, r2.c5, ...) and its text.
struct Field {
  std::string role, text;
};

std::vector<std::string> atoms(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    if (ch == '(' || ch == ')' || ch == ' ') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
      if (ch != ' ') out.emplace_back(1, ch);
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

/// Splits a show line into named fields; ADD_FAILURE on a structure other than rcssserver's.
std::vector<Field> show_fields(const std::string& line) {
  const auto a = atoms(line);
  std::vector<Field> f;
  std::size_t i = 0;
  auto expect = [&](const std::string& s) {
    if (i >= a.size() || a[i] != s) {
      ADD_FAILURE() << "expected '" << s << "' at atom " << i << " of " << line.substr(0, 200);
      i = a.size();
      return false;
    }
    ++i;
    return true;
  };
  auto take = [&](const std::string& role) {
    if (i < a.size()) f.push_back({role, a[i++]});
  };
  if (!expect("(") || !expect("show")) return f;
  take("time");
  expect("(");
  expect("(");
  expect("b");
  expect(")");
  for (const char* r : {"ball.x", "ball.y", "ball.vx", "ball.vy"}) take(r);
  expect(")");
  while (i < a.size() && a[i] == "(") {
    ++i;
    expect("(");
    const std::string id = i < a.size() ? a[i] + (i + 1 < a.size() ? a[i + 1] : "") : "";
    take("side");
    take("unum");
    expect(")");
    for (const char* r : {"type", "state", "x", "y", "vx", "vy", "body", "neck"}) take(id + "." + r);
    if (i < a.size() && a[i] != "(") {
      take(id + ".arm_x");
      take(id + ".arm_y");
    }
    expect("(");
    expect("v");
    take(id + ".quality");
    take(id + ".view_angle");
    expect(")");
    expect("(");
    expect("s");
    for (const char* r : {"stamina", "effort", "recovery", "capacity"})
      if (i < a.size() && a[i] != ")") take(id + "." + r);
    expect(")");
    if (i + 1 < a.size() && a[i] == "(" && a[i + 1] == "f") {
      i += 2;
      take(id + ".focus_side");
      take(id + ".focus_unum");
      expect(")");
    }
    expect("(");
    expect("c");
    for (int k = 0; k < 11; ++k) take(id + ".c" + std::to_string(k));
    expect(")");
    expect(")");
  }
  expect(")");
  EXPECT_EQ(i, a.size()) << line.substr(0, 200);
  return f;
}

/// The number format rcssserver gives a show field: Quantize(v, 0.0001) or (v, 0.001) printed as %g, hex states.
bool well_formatted(const Field& f) {
  static const std::regex m4(R"(-?(0|[1-9]\d*)(\.\d{0,3}[1-9])?)");  // 0.0001 m, trailing zeros dropped
  static const std::regex d3(R"(-?(0|[1-9]\d*)(\.\d{0,2}[1-9])?)");  // 0.001 deg
  static const std::regex g6(R"(-?(0|[1-9]\d*)(\.\d*[1-9])?)");      // %g
  static const std::regex uint(R"(0|[1-9]\d*)");
  static const std::regex hex(R"(0|0x[1-9a-f][0-9a-f]*)");
  static const std::regex counter(R"(\.c\d+$)");
  const std::string& r = f.role;
  auto ends = [&](const char* s) {
    return r.size() >= std::strlen(s) && r.compare(r.size() - std::strlen(s), std::string::npos, s) == 0;
  };
  if (r == "side" || ends(".focus_side")) return f.text == "l" || f.text == "r";
  if (ends(".quality")) return f.text == "h" || f.text == "l";
  if (ends(".state")) return std::regex_match(f.text, hex);
  if (r == "time" || r == "unum" || ends(".type") || ends(".focus_unum") || std::regex_search(r, counter))
    return std::regex_match(f.text, uint);
  if (ends(".body") || ends(".neck") || ends(".view_angle")) return std::regex_match(f.text, d3);
  if (ends(".stamina") || ends(".effort") || ends(".recovery") || ends(".capacity")) {
    std::size_t digits = 0;
    for (char ch : f.text) digits += std::isdigit(static_cast<unsigned char>(ch)) != 0;
    return std::regex_match(f.text, g6) && (digits <= 6 || f.text.find('.') == std::string::npos);
  }
  return std::regex_match(f.text, m4);
}

std::vector<std::string> roles(const std::vector<Field>& fs) {
  std::vector<std::string> out;
  for (const auto& f : fs) out.push_back(f.role);
  return out;
}

/// The text of one player's entry, "((l 4) ...)", in a show line.
std::string player_entry(const std::string& show, char side, int unum) {
  const std::string head = std::string("((") + side + " " + std::to_string(unum) + ")";
  const auto b = show.find(head);
  if (b == std::string::npos) return {};
  return show.substr(b, show.find("))", show.find("(c ", b)) + 2 - b);
}

class GameLog : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kFixture)) << kFixture;
    expected = ka::test::read_lines(kFixture);
    params = std::make_unique<MatchParams>(build_params(recording_tokens(dir.path())));
    actual = lines_of(play_match(*params, 150));
  }
  ka::test::TempDir dir{"game_log_writer"};
  std::unique_ptr<MatchParams> params;
  std::vector<std::string> expected, actual;
};

TEST_F(GameLog, SameHeaderAndKindsOfLinesInTheSameOrder) {
  ASSERT_FALSE(actual.empty());
  EXPECT_EQ(actual.front(), "ULG5");
  EXPECT_EQ(actual.front(), expected.front());
  const std::vector<std::string> kinds = {"ULG5",     "server_param", "player_param", "player_type",
                                          "playmode", "team",         "show",         "msg"};
  EXPECT_EQ(kind_sequence(expected), kinds);
  EXPECT_EQ(kind_sequence(actual), kinds);
  EXPECT_EQ(lines_of_kind(actual, "player_type").size(), lines_of_kind(expected, "player_type").size());
  EXPECT_GE(lines_of_kind(actual, "show").size(), 150u);
  // play mode, teams and the result line as rcssserver words them (times differ)
  const std::regex time(R"(^\((playmode|team|msg) \d+ )");
  auto untimed = [&](const std::string& kind) {
    return std::regex_replace(lines_of_kind(actual, kind).at(0), time, "($1 T ") + " | " +
           std::regex_replace(lines_of_kind(expected, kind).at(0), time, "($1 T ");
  };
  EXPECT_EQ(untimed("playmode"), "(playmode T play_on) | (playmode T play_on)");
  EXPECT_EQ(untimed("team"), "(team T keepers takers 0 0) | (team T keepers takers 0 0)");
  const std::regex result(R"re(\(msg \d+ 1 "\(result \d{12} keepers_0-vs-takers_0\)"\))re");
  EXPECT_TRUE(std::regex_match(lines_of_kind(actual, "msg").at(0), result)) << lines_of_kind(actual, "msg").at(0);
  EXPECT_TRUE(std::regex_match(lines_of_kind(expected, "msg").at(0), result));
  EXPECT_NE(lines_of_kind(actual, "msg").at(0).find("(result 202612180828 "), std::string::npos);  // the start time
  // shows run cycle by cycle from the kick-off, the playmode and team lines just before the first
  const auto shows = lines_of_kind(actual, "show");
  for (std::size_t k = 1; k < shows.size(); ++k)
    EXPECT_EQ(std::stoi(shows[k].substr(6)), std::stoi(shows[k - 1].substr(6)) + 1);
}

TEST_F(GameLog, ShowLinesFieldByField) {
  const auto ours = lines_of_kind(actual, "show");
  const auto theirs = lines_of_kind(expected, "show");
  ASSERT_FALSE(ours.empty());
  ASSERT_FALSE(theirs.empty());
  const auto reference = roles(show_fields(theirs.front()));
  EXPECT_EQ(reference.size(), 1u + 4u + 22u * (2u + 8u + 2u + 4u + 11u));
  for (const auto* set : {&ours, &theirs}) {
    for (const auto& line : *set) {
      const auto fields = show_fields(line);
      EXPECT_EQ(roles(fields), reference) << line.substr(0, 120);
      for (const auto& f : fields)
        EXPECT_TRUE(well_formatted(f)) << f.role << " = '" << f.text << "' in " << line.substr(0, 60);
    }
  }
  // players that never connected are written identically
  for (int u = 4; u <= 11; ++u) EXPECT_EQ(player_entry(ours.back(), 'l', u), player_entry(theirs.back(), 'l', u));
  for (int u = 3; u <= 11; ++u) EXPECT_EQ(player_entry(ours.back(), 'r', u), player_entry(theirs.back(), 'r', u));
  EXPECT_EQ(player_entry(ours.back(), 'l', 4),
            "((l 4) 0 0 -12 -37 0 0 0 0 (v h 360) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0))");
  // connected players stand (0x1) with the flags of the cycle: kicks (0x2), missed kicks (0x4), collisions
  std::map<std::string, int> states;
  for (const auto& line : ours)
    for (const auto& f : show_fields(line))
      if (f.role.ends_with(".state")) ++states[f.text];
  EXPECT_GT(states["0x1"], 0);
  EXPECT_GT(states["0x3"] + states["0x7"], 0);
}

TEST_F(GameLog, ParameterLinesAsRcssserverButForLegitimateDifferences) {
  const auto ours = param_pairs(lines_of_kind(actual, "server_param").at(0));
  const auto theirs = param_pairs(lines_of_kind(expected, "server_param").at(0));
  ASSERT_EQ(ours.size(), theirs.size());
  const std::vector<std::string> may_differ = {"game_log_dir", "keepaway_log_dir"};  // our temporary directory
  for (std::size_t i = 0; i < ours.size(); ++i) {
    EXPECT_EQ(ours[i].first, theirs[i].first);
    if (std::find(may_differ.begin(), may_differ.end(), ours[i].first) == may_differ.end()) {
      EXPECT_EQ(ours[i].second, theirs[i].second) << ours[i].first;
    }
  }
  EXPECT_EQ(ours.size(), 190u);  // every key, the log-only coach_msg_file and max_monitors included

  const auto pp_ours = param_pairs(lines_of_kind(actual, "player_param").at(0));
  const auto pp_theirs = param_pairs(lines_of_kind(expected, "player_param").at(0));
  ASSERT_EQ(pp_ours.size(), pp_theirs.size());
  for (std::size_t i = 0; i < pp_ours.size(); ++i) {
    EXPECT_EQ(pp_ours[i].first, pp_theirs[i].first);
    if (pp_ours[i].first != "random_seed") {
      EXPECT_EQ(pp_ours[i].second, pp_theirs[i].second) << pp_ours[i].first;
    }
  }
  // the default type is the same; the heterogeneous ones are drawn from another seed, with the same keys
  const auto types_ours = lines_of_kind(actual, "player_type");
  const auto types_theirs = lines_of_kind(expected, "player_type");
  EXPECT_EQ(types_ours.at(0), types_theirs.at(0));
  for (std::size_t i = 0; i < types_ours.size(); ++i) {
    std::vector<std::string> a, b;
    for (auto& kv : param_pairs(types_ours[i])) a.push_back(kv.first);
    for (auto& kv : param_pairs(types_theirs[i])) b.push_back(kv.first);
    EXPECT_EQ(a, b) << i;
  }
}

TEST(GameLogWriter, ParameterLineWithTheRecordingsValuesIsByteForByte) {
  const auto expected = ka::test::read_lines(kFixture);
  ASSERT_GT(expected.size(), 3u);
  rp::ServerParams sp;
  for (const auto& [k, v] : param_pairs(expected[1])) {
    if (k == "coach_msg_file" || k == "max_monitors") continue;  // fixed values, not minisim parameters
    std::string value = v;
    if (value.size() >= 2 && value.front() == '"') value = value.substr(1, value.size() - 2);
    EXPECT_FALSE(rp::set_param(sp, k, value).has_value()) << k;
  }
  EXPECT_EQ(minisim::server::server_param_log_text(sp), expected[1]);
}

TEST(GameLogWriter, FileNamesAsRcssserver) {
  rp::ServerParams sp;
  sp.game_log_dir = "logs";
  EXPECT_EQ(minisim::server::game_log_open_path(sp), "logs/incomplete.rcg");
  EXPECT_EQ(minisim::server::game_log_final_path(sp, fixed_time(), "keepers", 0, "takers", 0),
            "logs/202612180828-keepers_0-vs-takers_0.rcg");
  sp.game_log_dated = false;
  EXPECT_EQ(minisim::server::game_log_final_path(sp, fixed_time(), "keepers", 2, "", 0), "logs/keepers_2-vs-null.rcg");
  sp.game_log_fixed = true;
  sp.game_log_fixed_name = "match";
  sp.game_log_dir = "logs/";
  EXPECT_EQ(minisim::server::game_log_open_path(sp), "logs/match.rcg");
  EXPECT_EQ(minisim::server::game_log_final_path(sp, fixed_time(), "keepers", 0, "takers", 0), "logs/match.rcg");
}

TEST(GameLogWriter, DatedLogIsRenamedAtTheEnd) {
  ka::test::TempDir dir("game_log_writer");
  auto tokens = recording_tokens(dir.path() / "sub");
  tokens.push_back("server::game_log_fixed=false");
  tokens.push_back("server::log_date_format=%Y-%m-%d_");
  const MatchParams params = build_params(tokens);
  NullOutbox out;
  minisim::server::Server server(params, 3, {}, out, nullptr);
  auto log = GameLogWriter::open(params, fixed_time());
  EXPECT_EQ(log->path(), (dir.path() / "sub" / "incomplete.rcg").string());
  EXPECT_TRUE(fs::exists(log->path()));
  const std::string final_path = log->finish(server.simulation());
  EXPECT_EQ(final_path, (dir.path() / "sub" / "2026-12-18_null-vs-null.rcg").string());
  EXPECT_TRUE(fs::exists(final_path));
  EXPECT_FALSE(fs::exists(dir.path() / "sub" / "incomplete.rcg"));
  const auto lines = ka::test::read_lines(final_path);
  EXPECT_EQ(lines.front(), "ULG5");
  EXPECT_EQ(lines.back(), "(msg 0 1 \"(result 202612180828 null-vs-null)\")");
}

TEST(GameLogWriter, BadDirectoryIsAnErrorNamingThePathAndTheFlag) {
  ka::test::TempDir dir("game_log_writer");
  std::ofstream(dir.path() / "file") << "not a directory";
  const std::string bad = (dir.path() / "file" / "logs").string();
  const MatchParams params = build_params({"server::game_log_dir=" + bad});
  try {
    GameLogWriter::open(params, fixed_time());
    FAIL() << "no error for " << bad;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(bad), std::string::npos) << what;
    EXPECT_NE(what.find("server::game_log_dir"), std::string::npos) << what;
  }
  // a fixed name that is a directory cannot be opened either
  fs::create_directories(dir.path() / "d" / "rcssserver.rcg");
  const MatchParams p2 =
      build_params({"server::game_log_dir=" + (dir.path() / "d").string(), "server::game_log_fixed=true"});
  EXPECT_THROW(GameLogWriter::open(p2, fixed_time()), std::runtime_error);
}

TEST(GameLogWriter, VersionsOtherThanTheTextOnesAreRefused) {
  for (const char* v : {"1", "2", "3", "6"}) {
    const MatchParams params = build_params({std::string("server::game_log_version=") + v});
    std::ostringstream out;
    try {
      GameLogWriter writer(out, params, fixed_time());
      ADD_FAILURE() << "version " << v << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("server::game_log_version=" + std::string(v)), std::string::npos)
          << e.what();
    }
  }
}

TEST(GameLogWriter, Version4HasNoStaminaCapacity) {
  ka::test::TempDir dir("game_log_writer");
  auto tokens = recording_tokens(dir.path());
  tokens.push_back("server::game_log_version=4");
  const MatchParams params = build_params(tokens);
  const auto lines = lines_of(play_match(params, 5));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front(), "ULG4");
  const auto shows = lines_of_kind(lines, "show");
  ASSERT_FALSE(shows.empty());
  EXPECT_NE(shows.front().find("(s 8000 1 1) (c 0 0 0 0 0 0 0 0 0 0 0))"), std::string::npos) << shows.front();
}

}  // namespace
