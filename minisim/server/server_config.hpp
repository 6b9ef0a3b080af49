// ServerConfig: minisim's command line — rcssserver's server::name=value / player::name=value tokens plus our flags.
// Sample: minisim server::synch_mode=true server::keepaway=true server::port=6400 --max-episodes 10 --seed 7
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rcss_client/protocol/params.hpp"

namespace minisim::server {

/// A command-line mistake: main prints it and exits 2.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Everything main needs to start a server.
struct ServerConfig {
  rcss::protocol::ServerParams server;
  rcss::protocol::PlayerParams player;
  std::optional<std::uint64_t> seed;  ///< --seed or server::random_seed / player::random_seed; nullopt: draw one
  int max_episodes = 0;               ///< --max-episodes (0: run until stopped)
  int synch_timeout_ms = 1250;        ///< --synch-timeout-ms: a synchronous cycle goes on without a silent client
  int absent_after = 20;              ///< --absent-after: missed cycles after which a silent client is not waited for
  std::string bind_address = "127.0.0.1";
  std::string log_level = "info";
  bool help = false;  ///< --help was given: print help_text() and exit 0
};

/// Parses argv (without argv[0]). Throws UsageError naming the token, the value and the allowed range.
ServerConfig parse_command_line(const std::vector<std::string>& args);

/// The --help text: our flags, then every server:: and player:: parameter with its default, unit and meaning.
std::string help_text();

}  // namespace minisim::server
