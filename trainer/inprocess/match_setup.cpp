// The classic keepaway set-up as minisim tokens, the match's named seeds, and the match parameters built from them.
#include "trainer/inprocess/match_setup.hpp"

#include <stdexcept>

#include "minisim/server/server_config.hpp"
#include "trainer/classic_setup.hpp"
#include "trainer/match_seeds.hpp"

namespace trainer::inprocess {

std::vector<std::string> classic_server_tokens(const MatchSetup& setup) {
  if (setup.keepers < 2 || setup.keepers > 11) throw std::invalid_argument("keepers must be in 2..11");
  if (setup.takers < 1 || setup.takers > 11) throw std::invalid_argument("takers must be in 1..11");
  std::vector<std::string> t = classic_keepaway_tokens();
  t.push_back("server::keepaway_logging=false");
  // Only non-default regions are passed, so a 20 x 20 match has exactly the process evaluator's tokens.
  if (setup.region_length_m != 20.0) t.push_back("server::keepaway_length=" + std::to_string(setup.region_length_m));
  if (setup.region_width_m != 20.0) t.push_back("server::keepaway_width=" + std::to_string(setup.region_width_m));
  t.insert(t.end(), setup.server_args.begin(), setup.server_args.end());
  return t;
}

std::uint64_t match_stream_seed(std::uint64_t match_seed, std::string_view name) {
  return trainer::match_stream_seed(match_seed, name);
}

minisim::MatchParams build_match_params(const MatchSetup& setup) {
  auto tokens = classic_server_tokens(setup);
  const std::uint64_t seed = match_stream_seed(setup.seed, "server");
  tokens.push_back("--seed");
  tokens.push_back(std::to_string(seed));
  minisim::server::ServerConfig config;
  try {
    config = minisim::server::parse_command_line(tokens);
  } catch (const minisim::server::UsageError& e) {
    throw std::invalid_argument(e.what());
  }
  // As minisim's main does with its seed.
  config.player.random_seed = static_cast<int>(seed & 0x7fffffff);
  return minisim::MatchParams::build(config.server, config.player, seed);
}

std::string agent_stream_name(const MatchSetup& setup, int index) { return player_stream_name(setup.keepers, index); }

}  // namespace trainer::inprocess
