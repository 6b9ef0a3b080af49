// keepaway_player: one keeper or taker of the keepaway benchmark, on minisim or a real rcssserver.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <iostream>
#include <random>

#include "keepaway_agent/agent.hpp"
#include "keepaway_agent/join_gaps.hpp"
#include "keepaway_agent/policy.hpp"
#include "keepaway_agent/runner.hpp"
#include "rcss_client/net/udp_channel.hpp"

namespace {

std::atomic<bool> g_stop{false};  // set by SIGINT/SIGTERM only: the one thing a signal handler may touch

extern "C" void on_signal(int) { g_stop.store(true); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"keepaway_player: a keeper or taker of the RoboCup keepaway benchmark (rcssserver protocol 15-19)"};
  std::string role = "keeper", host = "127.0.0.1", team, policy_spec = "hand", level = "info";
  int keepers = 3, takers = 2, port = 6000, version = 15;
  std::uint64_t seed = std::random_device{}();
  long max_cycles = -1;
  int silence_ms = 5000;
  bool no_say = false;
  keepaway::PolicyOptions policy_options;
  std::string join_after, signal_join;
  std::vector<std::uint64_t> print_gaps;
  int join_delay_ms = 20;
  app.add_option("--role", role, "keeper or taker")->check(CLI::IsMember({"keeper", "taker"}));
  app.add_option("--keepers", keepers, "number of keepers n")->check(CLI::Range(2, 11));
  app.add_option("--takers", takers, "number of takers t")->check(CLI::Range(1, 11));
  app.add_option("--host", host, "server host");
  app.add_option("--port", port, "server player port")->check(CLI::Range(1, 65535));
  app.add_option("--team", team, "team name (default: keepers or takers by role)");
  app.add_option("--policy", policy_spec,
                 "keeper policy: hand, random, hold, nn:FILE (an evolved network) or sarsa:FILE "
                 "(Sarsa(lambda) weights, greedy unless --learn)");
  app.add_flag("--learn", policy_options.learn,
               "sarsa:FILE learns online (epsilon-greedy) and saves its table into FILE "
               "(created if missing; the other keepers' tables are kept)");
  app.add_option("--save-every", policy_options.save_every_episodes,
                 "with --learn: save FILE after this many episodes "
                 "(and at exit)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  app.add_option("--seed", seed, "seed of the agent's random stream (default: random, logged)");
  app.add_option("--log-level", level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  app.add_option("--version", version, "protocol version")->check(CLI::Range(15, 19));
  app.add_option("--max-cycles", max_cycles, "stop after this many cycles (-1: until the server goes away)")
      ->check(CLI::Range(-1L, 1000000000L));
  app.add_option("--server-timeout-ms", silence_ms, "silence after which the server counts as gone")
      ->check(CLI::Range(100, 600000));
  app.add_flag("--no-say", no_say, "do not share the ball and own position with (say ...)");
  app.add_option("--join-after", join_after,
                 "join chain: send the init only once this file exists (plus --join-delay-ms); the previous player's "
                 "--signal-join");
  app.add_option("--join-delay-ms", join_delay_ms,
                 "join chain: wait this long after --join-after appears (default 20: "
                 "inside the server's 50 ms pause before a think)")
      ->check(CLI::Range(0, 10000));
  app.add_option(
      "--signal-join", signal_join,
      "join chain: FILE:N creates FILE at the N-th (think) after joining (N >= 1), releasing the next player");
  app.add_option("--print-join-gaps", print_gaps,
                 "print the COUNT join gaps of a match seed (keepaway::join_gaps, for scripts that chain players) "
                 "and exit")
      ->expected(2)
      ->type_name("SEED COUNT");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (!print_gaps.empty()) {
    if (print_gaps[1] > 64) {
      std::cerr << "--print-join-gaps: COUNT " << print_gaps[1] << " is out of range (allowed: 0..64)\n";
      return 2;
    }
    const auto gaps = keepaway::join_gaps(print_gaps[0], static_cast<int>(print_gaps[1]));
    for (std::size_t i = 0; i < gaps.size(); ++i) std::cout << (i ? " " : "") << gaps[i];
    std::cout << "\n";
    return 0;
  }

  auto log = spdlog::stderr_color_mt("keepaway");
  log->set_level(spdlog::level::from_str(level));
  log->set_pattern("[%H:%M:%S.%e] [%n] [%l] %v");
  log->info("keepaway_player seed {}", seed);

  keepaway::AgentConfig config;
  config.role = role == "keeper" ? keepaway::Role::kKeeper : keepaway::Role::kTaker;
  config.keepers = keepers;
  config.takers = takers;
  config.team = team.empty() ? (config.role == keepaway::Role::kKeeper ? "keepers" : "takers") : team;
  config.version = version;
  config.say = !no_say;
  if (config.team.find_first_of(" ()\"") != std::string::npos) {
    std::cerr << "--team: '" << config.team << "' must not contain spaces, parentheses or quotes\n";
    return 2;
  }

  if (!signal_join.empty()) {
    const auto colon = signal_join.rfind(':');
    const std::string n = colon == std::string::npos ? "" : signal_join.substr(colon + 1);
    if (colon == 0 || n.empty() || n.size() > 4 || n.find_first_not_of("0123456789") != std::string::npos ||
        std::stoi(n) < 1) {
      std::cerr << "--signal-join: '" << signal_join << "' must be FILE:N with N a number of thinks from 1 to 9999\n";
      return 2;
    }
  }

  std::unique_ptr<keepaway::Policy> policy;
  try {
    if (config.role == keepaway::Role::kKeeper) {
      // The uniform number is known only after the init reply; a policy file is checked now and bound below.
      policy = keepaway::make_policy(policy_spec, keepers, takers, 1, policy_options);
    } else if (policy_options.learn) {
      throw std::invalid_argument("--learn: a taker does not learn");
    }
  } catch (const keepaway::PolicyFileError& e) {
    std::cerr << "--policy: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";  // names its flag
    return 2;
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    rcss::client::UdpChannelOptions uopt;
    uopt.host = host;
    uopt.port = static_cast<std::uint16_t>(port);
    rcss::client::UdpChannel channel(uopt);
    std::mt19937_64 rng(seed);
    keepaway::RunOptions ropt;
    ropt.max_cycles = max_cycles;
    ropt.stop = &g_stop;
    ropt.join_after = join_after;
    ropt.join_delay = std::chrono::milliseconds(join_delay_ms);
    if (!signal_join.empty()) {
      ropt.signal_file = signal_join.substr(0, signal_join.rfind(':'));
      ropt.signal_after_thinks = std::stoi(signal_join.substr(signal_join.rfind(':') + 1));
    }
    keepaway::KeepawayPlayer player(channel, config, std::move(policy), rng, log,
                                    std::chrono::milliseconds(silence_ms));
    player.agent.set_policy_factory(
        [&](int unum) { return keepaway::make_policy(policy_spec, keepers, takers, unum, policy_options); });
    const auto end = keepaway::run_player(player, ropt, *log);
    const auto& st = player.client.stats();
    log->info("{}: {} cycles, {} episodes, {} datagrams ({} undecodable, {} server errors)",
              end == keepaway::RunEnd::kServerGone ? "server gone"
              : end == keepaway::RunEnd::kStopped  ? "stopped"
                                                   : "cycle limit",
              st.decisions, player.agent.stats().episodes, st.datagrams, st.decode_errors, st.server_errors);
    if (const auto* k = player.agent.keeper()) {
      log->info("decisions {} (hold {}, pass {}, forced hold {})", k->stats().decisions, k->stats().holds,
                k->stats().passes, k->stats().forced_holds);
      player.agent.flush_policy();
    }
    channel.close();
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 1;
  }
  return 0;
}
