// bench_minisim_server: synchronous cycles per second over UDP with five trivial clients (3 keepers, 2 takers that
// answer every think with done) and a trainer that kicks off; the server (UdpFrontEnd + Server) runs in a thread.
#include <benchmark/benchmark.h>

#include <thread>

#include "minisim/core/match_params.hpp"
#include "minisim/server/server.hpp"
#include "minisim/server/udp_front_end.hpp"
#include "synch_clients.hpp"

namespace {

void BM_SynchCyclesOverUdp(benchmark::State& state) {
  rcss::protocol::ServerParams sp;
  sp.synch_mode = true;
  sp.keepaway = true;
  sp.keepaway_logging = false;
  sp.drop_ball_time = 0;
  sp.half_time = -1;
  sp.use_offside = false;
  sp.visible_angle = static_cast<double>(state.range(0));
  const auto params = minisim::MatchParams::build(sp, rcss::protocol::PlayerParams{}, 1);
  minisim::server::UdpConfig udp;
  udp.player_port = udp.trainer_port = udp.olcoach_port = 0;  // ephemeral ports
  udp.handle_signals = false;
  minisim::server::UdpFrontEnd front(udp, nullptr);
  minisim::server::Server server(params, 1, minisim::server::ServerOptions{}, front, nullptr);
  std::thread serving([&] { front.run(server); });
  {
    minisim::bench::SynchClients clients(front.player_port(), front.trainer_port(), 3, 2);
    clients.run_cycles(10);  // warm up: everyone connected, play_on
    std::int64_t cycles = 0;
    for (auto _ : state) {
      if (!clients.run_cycles(1000)) {
        state.SkipWithError("the server went silent");
        break;
      }
      cycles += 1000;
    }
    state.SetItemsProcessed(cycles);
    state.counters["datagrams_per_cycle"] =
        benchmark::Counter(static_cast<double>(clients.received()) / static_cast<double>(cycles + 10));
  }
  front.stop();
  serving.join();
}
BENCHMARK(BM_SynchCyclesOverUdp)->Arg(90)->Arg(360)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Discards every datagram (counts the bytes so the work is not optimised away).
class NullOutbox : public minisim::server::Outbox {
 public:
  void send(minisim::server::ClientId, std::string_view text) override { bytes += text.size(); }
  void drop(minisim::server::ClientId) override {}
  std::size_t bytes = 0;
};

/// The server core alone (no sockets): five players answering think with done, step + sensing + encoding.
void BM_SynchCycleInProcess(benchmark::State& state) {
  rcss::protocol::ServerParams sp;
  sp.synch_mode = true;
  sp.keepaway = true;
  sp.keepaway_logging = false;
  sp.coach_w_referee = true;  // the trainer below is an offline coach
  sp.visible_angle = static_cast<double>(state.range(0));
  const auto params = minisim::MatchParams::build(sp, rcss::protocol::PlayerParams{}, 1);
  NullOutbox out;
  minisim::server::Server server(params, 1, minisim::server::ServerOptions{}, out, nullptr);
  using minisim::server::ClientKind;
  for (minisim::server::ClientId c = 1; c <= 5; ++c)
    server.receive(ClientKind::kPlayer, c,
                   c <= 3 ? std::string_view("(init Keepers (version 15))") : "(init Takers (version 15))", 0);
  server.receive(ClientKind::kTrainer, 6, "(init (version 15))", 0);
  server.receive(ClientKind::kTrainer, 6, "(start)", 0);
  server.poll(0);
  for (auto _ : state) {
    for (minisim::server::ClientId c = 1; c <= 5; ++c)
      server.receive(ClientKind::kPlayer, c, std::string_view("(done)\0", 7), 0);
    server.poll(0);
  }
  state.SetItemsProcessed(state.iterations());
  benchmark::DoNotOptimize(out.bytes);
}
BENCHMARK(BM_SynchCycleInProcess)->Arg(90)->Arg(360);

}  // namespace
