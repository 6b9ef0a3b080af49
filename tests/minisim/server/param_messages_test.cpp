// Tests of the parameter messages against rcssserver 15.0.1's transcripts (key sets and defaults per version).
#include "minisim/server/param_messages.hpp"

#include "minisim/core/match_params.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace rp = rcss::protocol;
using minisim::server::player_param_text;
using minisim::server::player_type_text;
using minisim::server::server_param_text;

std::string line_starting(const std::string& file, const std::string& prefix) {
  std::ifstream in(std::string(KA_TEST_DATA_DIR) + "/transcripts/" + file);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) return line;
  return {};
}

/// The transcripts' settings: keepaway, synchronous, ports 6400-6402, logs as the recording ran.
rp::ServerParams transcript_params() {
  rp::ServerParams p;
  const std::vector<std::pair<const char*, const char*>> settings = {{"coach_port", "6401"},
                                                                     {"olcoach_port", "6402"},
                                                                     {"port", "6400"},
                                                                     {"coach_w_referee", "1"},
                                                                     {"drop_ball_time", "0"},
                                                                     {"forbid_kick_off_offside", "0"},
                                                                     {"half_time", "-1"},
                                                                     {"keepaway", "1"},
                                                                     {"keepaway_log_dir", "./logs"},
                                                                     {"keepaway_log_fixed", "1"},
                                                                     {"keepaway_log_fixed_name", "kwy"},
                                                                     {"keepaway_logging", "1"},
                                                                     {"keepaway_start", "-1"},
                                                                     {"synch_mode", "1"},
                                                                     {"text_logging", "0"},
                                                                     {"use_offside", "0"},
                                                                     {"game_logging", "0"}};
  for (auto [k, v] : settings) EXPECT_FALSE(rp::set_param(p, k, v).has_value()) << k;
  return p;
}

TEST(ParamMessages, V15ServerParamIsTheTranscriptByteForByte) {
  const std::string expected = line_starting("rcssserver15/v15_player.txt", "(server_param");
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(server_param_text(transcript_params(), 15), expected);
}

TEST(ParamMessages, V12ServerParamHasTheV12KeySet) {
  const std::string expected = line_starting("rcssserver15/v12_player.txt", "(server_param");
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(server_param_text(transcript_params(), 12), expected);
}

TEST(ParamMessages, PlayerParamPerVersionExceptTheSeed) {
  for (auto [file, version] : {std::pair{"rcssserver15/v15_player.txt", 15}, {"rcssserver15/v12_player.txt", 12}}) {
    std::string expected = line_starting(file, "(player_param");
    ASSERT_FALSE(expected.empty());
    const std::regex seed(R"(\(random_seed (-?\d+)\))");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(expected, m, seed));
    rp::PlayerParams pp;
    pp.random_seed = std::stoi(m[1]);
    EXPECT_EQ(player_param_text(pp, version), expected) << file;
  }
}

TEST(ParamMessages, V19AddsItsKeys) {
  const std::string text = server_param_text(transcript_params(), 19);
  const std::string expected = line_starting("rcssserver19/v19_player.txt", "(server_param");
  auto keys = [](const std::string& s) {
    std::vector<std::string> out;
    const std::regex key(R"(\(([a-z_0-9]+) )");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), key); it != std::sregex_iterator(); ++it)
      out.push_back((*it)[1]);
    return out;
  };
  EXPECT_EQ(keys(text), keys(expected));
  EXPECT_EQ(keys(server_param_text(transcript_params(), 15)).size(), 189u);  // server_param + 188 keys
}

TEST(ParamMessages, DefaultPlayerTypePerVersion) {
  const auto t = minisim::default_player_type(rp::ServerParams{});
  EXPECT_EQ(player_type_text(t, 15), line_starting("rcssserver15/v15_player.txt", "(player_type (id 0)"));
  EXPECT_EQ(player_type_text(t, 12), line_starting("rcssserver15/v12_player.txt", "(player_type (id 0)"));
  EXPECT_EQ(player_type_text(t, 19), line_starting("rcssserver19/v19_player.txt", "(player_type (id 0)"));
}

}  // namespace
