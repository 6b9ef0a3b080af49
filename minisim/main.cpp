// minisim: the executable — parses rcssserver-style tokens and our flags, builds the match, serves it over UDP.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <random>

#include "minisim/core/episode_log.hpp"
#include "minisim/core/match_params.hpp"
#include "minisim/server/game_log_writer.hpp"
#include "minisim/server/server.hpp"
#include "minisim/server/server_config.hpp"
#include "minisim/server/udp_front_end.hpp"

namespace {

std::tm local_time_now() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  return local;
}

std::string date_prefix(const std::string& format, const std::tm& local) {
  char buf[128];
  const std::size_t n = std::strftime(buf, sizeof buf, format.c_str(), &local);
  return std::string(buf, n);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace minisim;
  server::ServerConfig config;
  try {
    config = server::parse_command_line(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const server::UsageError& e) {
    std::cerr << "minisim: " << e.what() << "\n";
    return 2;
  }
  if (config.help) {
    std::cout << server::help_text();
    return 0;
  }
  auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto make_logger = [&](const char* name) {
    auto l = std::make_shared<spdlog::logger>(name, sink);
    l->set_level(spdlog::level::from_str(config.log_level));
    return l;
  };
  auto log = make_logger("minisim");
  const std::tm start_time = local_time_now();  // rcssserver's start time: dated log names, the result line
  try {
    const std::uint64_t seed =
        config.seed ? *config.seed
                    : (static_cast<std::uint64_t>(std::random_device{}()) << 31) ^ std::random_device{}();
    log->info("minisim seed {}", seed);
    config.player.random_seed = static_cast<int>(seed & 0x7fffffff);
    const MatchParams params = MatchParams::build(config.server, config.player, seed);

    server::UdpConfig udp;
    udp.bind_address = config.bind_address;
    udp.player_port = params.server.port;
    udp.trainer_port = params.server.coach_port;
    udp.olcoach_port = params.server.olcoach_port;
    server::UdpFrontEnd front(udp, make_logger("minisim.udp"));

    server::ServerOptions options;
    options.max_episodes = config.max_episodes;
    options.synch_timeout_ms = config.synch_timeout_ms;
    options.absent_after_missed = config.absent_after;
    options.prekickoff_think_ms = 50;  // rcssserver's doSendThink sleeps 50 ms while the game time is 0
    server::Server srv(params, seed, options, front, make_logger("minisim.server"));
    if (params.server.keepaway && params.server.keepaway_logging) {
      const std::string path = keepaway_log_path(params.server, date_prefix(params.server.log_date_format, start_time));
      const auto dir = std::filesystem::path(path).parent_path();
      if (!dir.empty()) std::filesystem::create_directories(dir);
      srv.set_episode_log(std::make_shared<EpisodeLog>(path));
      log->info("keepaway log {}", path);
    }
    std::shared_ptr<server::GameLogWriter> game_log;
    if (params.server.game_logging) {
      game_log = server::GameLogWriter::open(params, start_time, make_logger("minisim.gamelog"));
      srv.set_game_log(game_log);
      log->info("game log {}", game_log->path());
    }
    log->info("{} mode, {} ms cycles{}", params.server.synch_mode ? "synchronous" : "real-time",
              params.server.simulator_step,
              config.max_episodes > 0 ? ", stopping after " + std::to_string(config.max_episodes) + " episodes" : "");
    front.run(srv);
    if (game_log) log->info("game log written to {}", game_log->finish(srv.simulation()));
    const auto& st = srv.stats();
    log->info("stopped at cycle {}: {} steps, {} episodes, {} datagrams in, {} out, {} bad commands, {} missed cycles",
              srv.simulation().state().time, st.cycles, srv.simulation().episodes_ended(), st.datagrams_in,
              st.datagrams_out, st.bad_commands, st.missed_cycles);
    return 0;
  } catch (const std::invalid_argument& e) {
    log->error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 1;
  }
}
