// fuzz_minisim_commands: libFuzzer over minisim's command parser (player, trainer and online coach ports, init) and
// the Server that acts on the parsed commands; any input must give commands or error replies, never a crash.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>

#include "minisim/core/match_params.hpp"
#include "minisim/server/command_parser.hpp"
#include "minisim/server/server.hpp"

namespace {

class NullOutbox : public minisim::server::Outbox {
 public:
  void send(minisim::server::ClientId, std::string_view) override {}
  void drop(minisim::server::ClientId) override {}
};

struct Fixture {
  Fixture() : params(make()), server(params, 1, minisim::server::ServerOptions{}, out, nullptr) {
    using minisim::server::ClientKind;
    server.receive(ClientKind::kPlayer, 1, "(init Keepers (version 15))", 0);
    server.receive(ClientKind::kPlayer, 2, "(init Takers (version 12))", 0);
    server.receive(ClientKind::kTrainer, 3, "(init (version 15))", 0);
    server.receive(ClientKind::kOnlineCoach, 4, "(init Keepers (version 15))", 0);
  }
  static minisim::MatchParams make() {
    rcss::protocol::ServerParams sp;
    sp.synch_mode = true;
    sp.keepaway = true;
    sp.keepaway_logging = false;
    sp.coach_w_referee = true;
    return minisim::MatchParams::build(sp, rcss::protocol::PlayerParams{}, 1);
  }
  minisim::MatchParams params;
  NullOutbox out;
  minisim::server::Server server;
  minisim::server::CommandParser parser;
  minisim::server::ParsedCommands parsed;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Fixture f;
  using minisim::server::ClientKind;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (ClientKind kind : {ClientKind::kPlayer, ClientKind::kTrainer, ClientKind::kOnlineCoach}) {
    f.parser.parse(kind, text, f.parsed);
    (void)f.parser.parse_init(kind, text);
  }
  // through the server: as the keeper, the taker, the trainer and the coach, then a cycle
  const minisim::server::ClientId who = size > 0 ? 1 + data[0] % 4 : 1;
  const ClientKind kind = who <= 2 ? ClientKind::kPlayer : who == 3 ? ClientKind::kTrainer : ClientKind::kOnlineCoach;
  f.server.receive(kind, who, text, 0);
  f.server.receive(ClientKind::kPlayer, 1, std::string_view("(done)\0", 7), 0);
  f.server.receive(ClientKind::kPlayer, 2, std::string_view("(done)\0", 7), 0);
  f.server.receive(ClientKind::kTrainer, 3, std::string_view("(done)\0", 7), 0);
  f.server.poll(0);
  return 0;
}
