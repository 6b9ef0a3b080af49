// Parses a client's datagram (one or more commands) into typed commands, with rcssserver's error replies.
// Sample: (turn 30)(turn_neck -15)(say "k1 b 3 4")(done)
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "minisim/server/client_commands.hpp"
#include "rcss_client/protocol/sexpr.hpp"

namespace minisim::server {

/// Which port a client came in on.
enum class ClientKind : std::uint8_t { kPlayer, kTrainer, kOnlineCoach };

/// The commands of one datagram and the replies its faults earn.
struct ParsedCommands {
  std::vector<cmd::ClientCommand> commands;  ///< in datagram order
  std::vector<std::string> replies;          ///< e.g. "(error illegal_command_form)", one per faulty command
  bool missing_nul = false;                  ///< the datagram had no trailing NUL
  int faults = 0;                            ///< number of refused commands
};

/// (init TEAM (version V) [(goalie)]), (init (version V)) for the trainer, (reconnect TEAM UNUM).
struct InitRequest {
  bool reconnect = false;
  std::string team;  ///< empty for the trainer
  int version = 3;   ///< rcssserver's default when (version V) is absent
  bool goalie = false;
  int unum = 0;  ///< reconnect only
};

/// Reusable parser (keeps its buffers between calls). Never throws on wire input.
class CommandParser {
 public:
  /// Parses every command of `datagram` sent on a `kind` port into `out` (cleared first).
  void parse(ClientKind kind, std::string_view datagram, ParsedCommands& out);
  /// Parses a first datagram as an init or reconnect request; nullopt when it is neither or malformed.
  std::optional<InitRequest> parse_init(ClientKind kind, std::string_view datagram);

 private:
  rcss::protocol::SParser parser_;
  rcss::protocol::SDocument doc_;
};

/// Strips one trailing NUL (and what follows it); sets `missing_nul` when there was none.
std::string_view strip_nul(std::string_view datagram, bool& missing_nul);

}  // namespace minisim::server
