// ProcessEvaluator: per attempt a fresh directory, free ports, the server, (held: the trainer holding the clock),
// keepers then takers launched in order, the kick-off, a poll loop over the .kwy log and the children (done, crashed,
// hung), and the children always reaped.
#include "trainer/process_evaluator.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "keepaway_agent/join_gaps.hpp"
#include "trainer/classic_setup.hpp"
#include "trainer/coach_start.hpp"
#include "trainer/kwy_log.hpp"
#include "trainer/match_seeds.hpp"
#include "trainer/parallel_requests.hpp"
#include "trainer/subprocess.hpp"

namespace trainer {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr auto kPoll = std::chrono::milliseconds(10);
constexpr const char* kLogName = "match";

/// Whether a UDP socket on `port` is listed in /proc/net/udp or udp6.
bool udp_port_in_use(int port) {
  for (const char* table : {"/proc/net/udp", "/proc/net/udp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot;
      std::string local;
      fields >> slot >> local;
      const auto colon = local.rfind(':');
      if (colon == std::string::npos) continue;
      if (std::stoi(local.substr(colon + 1), nullptr, 16) == port) return true;
    }
  }
  return false;
}

/// Sockets open in process `pid` (-1 when /proc cannot tell).
int count_sockets(pid_t pid) {
  std::error_code ec;
  fs::directory_iterator it(fs::path("/proc") / std::to_string(pid) / "fd", ec);
  if (ec) return -1;
  int n = 0;
  for (const auto& entry : it) {
    const auto target = fs::read_symlink(entry.path(), ec);
    if (!ec && target.string().rfind("socket:", 0) == 0) ++n;
  }
  return n;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& a : v) s += (s.empty() ? "" : " ") + a;
  return s;
}

/// Episodes in the match's log (the fixed name first, any other .kwy in the directory otherwise).
std::vector<KwyEpisode> read_episodes(const fs::path& dir) {
  auto log = read_kwy(dir / (std::string(kLogName) + ".kwy"));
  if (!log) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.path().extension() == ".kwy") {
        log = read_kwy(entry.path());
        break;
      }
    }
  }
  return log ? log->episodes : std::vector<KwyEpisode>{};
}

}  // namespace

std::string kickoff_name(Kickoff kickoff) {
  switch (kickoff) {
    case Kickoff::kHeld: return "held";
    case Kickoff::kTrainer: return "trainer";
    case Kickoff::kServer: return "server";
  }
  return "held";
}

Kickoff kickoff_from_name(const std::string& name) {
  for (Kickoff k : {Kickoff::kHeld, Kickoff::kTrainer, Kickoff::kServer}) {
    if (kickoff_name(k) == name) return k;
  }
  throw std::invalid_argument("--kickoff " + name + " is not known (allowed: held, trainer, server)");
}

ProcessEvaluator::ProcessEvaluator(ProcessEvaluatorOptions options, std::shared_ptr<spdlog::logger> logger)
    : options_(std::move(options)), log_(std::move(logger)) {
  if (!log_) throw std::invalid_argument("ProcessEvaluator: logger required");
  std::vector<std::string> tokens = classic_keepaway_tokens();
  tokens.insert(tokens.end(), options_.server_args.begin(), options_.server_args.end());
  cycle_s_ = cycle_seconds(tokens);
  if (options_.server_cmd.empty()) throw std::invalid_argument("--server-cmd must not be empty");
  if (options_.player_cmd.empty()) throw std::invalid_argument("--player-cmd must not be empty");
  if (options_.jobs < 1 || options_.jobs > 256) {
    throw std::invalid_argument("--jobs " + std::to_string(options_.jobs) + " is out of range (allowed: 1..256)");
  }
  if (options_.match_timeout_s < 0.0) throw std::invalid_argument("--match-timeout must be >= 0");
  if (!options_.write_policy) throw std::invalid_argument("ProcessEvaluator: write_policy required");
  if (options_.work_dir.empty()) throw std::invalid_argument("ProcessEvaluator: work directory required");
  if (options_.kickoff == Kickoff::kHeld && !options_.minisim_flags) {
    throw std::invalid_argument(
        "--kickoff held needs minisim: rcssserver waits at most 1.25 s for a trainer's (done), "
        "so it cannot hold the clock (use --kickoff trainer or server)");
  }
  // Programs given as paths are made absolute: every child runs in its own match directory.
  for (auto* cmd : {&options_.server_cmd, &options_.player_cmd}) {
    if (cmd->front().find('/') != std::string::npos) cmd->front() = fs::absolute(cmd->front()).string();
  }
  fs::create_directories(options_.work_dir);
  options_.work_dir = fs::absolute(options_.work_dir);
}

std::vector<std::string> ProcessEvaluator::server_command(const EvalRequest& request, const std::vector<int>& ports,
                                                          const fs::path& log_dir) const {
  const std::uint64_t seed = match_stream_seed(request.seed, "server");
  std::vector<std::string> argv = options_.server_cmd;
  std::vector<std::string> classic = {
      "server::port=" + std::to_string(ports.at(0)),
      "server::coach_port=" + std::to_string(ports.at(1)),
      "server::olcoach_port=" + std::to_string(ports.at(2)),
  };
  for (std::string& token : classic_keepaway_tokens()) classic.push_back(std::move(token));
  classic.push_back("server::keepaway_logging=true");
  classic.push_back("server::keepaway_log_dir=" + log_dir.string());
  classic.push_back("server::keepaway_log_fixed=true");
  classic.push_back("server::keepaway_log_dated=false");
  classic.push_back(std::string("server::keepaway_log_fixed_name=") + kLogName);
  argv.insert(argv.end(), classic.begin(), classic.end());
  argv.insert(argv.end(), options_.server_args.begin(), options_.server_args.end());
  if (options_.minisim_flags) {
    // rcssserver 15.0.1 has no server::random_seed (its noise is seeded from the clock): minisim only.
    argv.insert(argv.end(), {"server::random_seed=" + std::to_string(seed), "--max-episodes",
                             std::to_string(request.episodes), "--seed", std::to_string(seed)});
  } else {
    // rcssserver writes server.conf, player.conf and CSVSaver.conf under HOME / RCSS_CONF_DIR: keep them in the match.
    argv.insert(argv.begin(), {"env", "HOME=" + log_dir.string(), "RCSS_CONF_DIR=" + log_dir.string()});
  }
  if (options_.kickoff == Kickoff::kHeld) {
    const auto ms = static_cast<long long>(std::ceil(attempt_timeout_s(request) * 1000.0));
    argv.insert(argv.end(), {"--synch-timeout-ms", std::to_string(std::max(1LL, ms))});
  }
  return argv;
}

std::vector<std::string> ProcessEvaluator::player_command(const EvalRequest& request, int index, int player_port,
                                                          const fs::path& policy) const {
  const bool keeper = index < options_.keepers;
  std::vector<std::string> argv = options_.player_cmd;
  const std::vector<std::string> args = {
      "--role",
      keeper ? "keeper" : "taker",
      "--keepers",
      std::to_string(options_.keepers),
      "--takers",
      std::to_string(options_.takers),
      "--host",
      "127.0.0.1",
      "--port",
      std::to_string(player_port),
      "--team",
      keeper ? options_.keeper_team : options_.taker_team,
      "--policy",
      keeper ? (request.keeper_policy.empty() ? "nn:" + policy.string() : request.keeper_policy)
             : options_.taker_policy,
      "--seed",
      std::to_string(match_stream_seed(request.seed, player_stream_name(options_.keepers, index)))};
  argv.insert(argv.end(), args.begin(), args.end());
  const std::vector<int> gaps = join_gaps(request);
  if (options_.kickoff != Kickoff::kHeld && options_.join_cycles != 0) {
    // The chain: player i joins once player i - 1 has had its gap of thinks (the trainer cannot pace rcssserver).
    const fs::path dir = policy.parent_path();
    // The last player signals its first think too: then everybody is in and the trainer may kick off.
    const bool last = index + 1 == options_.keepers + options_.takers;
    if (index > 0) argv.insert(argv.end(), {"--join-after", (dir / ("join." + std::to_string(index))).string()});
    argv.insert(argv.end(),
                {"--signal-join", (dir / ("join." + std::to_string(index + 1))).string() + ":" +
                                      std::to_string(last ? 1 : std::max(gaps[static_cast<std::size_t>(index)], 1))});
  }
  if (options_.kickoff == Kickoff::kHeld) {
    // A joined player hears nothing until everybody has: it must not take the silence for a vanished server.
    const auto ms = static_cast<long long>(std::ceil(attempt_timeout_s(request) * 1000.0));
    argv.insert(argv.end(), {"--server-timeout-ms", std::to_string(std::clamp(ms, 100LL, 600000LL))});
  }
  return argv;
}

std::vector<int> ProcessEvaluator::join_gaps(const EvalRequest& request) const {
  return keepaway::match_join_gaps(options_.join_cycles, request.seed, options_.keepers + options_.takers);
}

double ProcessEvaluator::attempt_timeout_s(const EvalRequest& request) const {
  return options_.match_timeout_s > 0.0 ? options_.match_timeout_s : 60.0 + 10.0 * request.episodes;
}

ProcessEvaluator::Attempt ProcessEvaluator::run_attempt_(const EvalRequest& request, const fs::path& dir) const {
  Attempt result;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path policy = dir / "policy.json";
  if (request.keeper_policy.empty()) options_.write_policy(*request.genome, policy);

  const std::vector<int> ports = pick_free_udp_ports(3);
  const auto server_argv = server_command(request, ports, dir);
  std::ofstream(dir / "commands.txt") << join(server_argv) << "\n";
  const double timeout_s = attempt_timeout_s(request);
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));

  ChildProcess server(server_argv, dir, dir / "server.log");
  struct Player {
    std::string name;
    std::unique_ptr<ChildProcess> proc;
  };
  std::vector<Player> players;
  const auto stop_all = [&] {
    for (auto& p : players) p.proc->stop(std::chrono::milliseconds(1000));
    server.stop(std::chrono::milliseconds(1000));
  };
  const auto fail = [&](std::string why) {
    stop_all();
    result.ok = false;
    result.failure = std::move(why);
    return result;
  };

  const auto wait_until = [&](const std::function<bool()>& ready, double limit_s) {
    const auto until =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit_s));
    while (!ready()) {
      if (Clock::now() >= until || server.poll()) return false;
      std::this_thread::sleep_for(kPoll);
    }
    return true;
  };

  const bool held = options_.kickoff == Kickoff::kHeld;
  CoachStart coach;
  bool count_connections = options_.connect_wait == ConnectWait::kSockets;
  int baseline = 0;
  if (held) {
    // The trainer joins first and turns its eye on; once it has its (think), the server waits for its (done).
    // (Its port bound first, so the first (init) is not lost to a server still starting.)
    wait_until([&] { return udp_port_in_use(ports[1]); }, options_.connect_timeout_s);
    std::string error;
    if (!coach.connect(ports[1], options_.connect_timeout_s, error) ||
        !coach.request("(eye on)", "(ok eye on)", options_.connect_timeout_s, error) ||
        !coach.await("(think)", options_.connect_timeout_s, error)) {
      if (auto e = server.poll()) return fail("the server exited at start-up (" + e->describe() + ")");
      return fail(error + " (the held kick-off needs minisim in synchronous mode)");
    }
    if (count_connections) {
      baseline = count_sockets(server.pid());
      if (baseline < 0) {
        log_->warn("match {}: cannot count the server's sockets; launching players {} ms apart", request.label,
                   options_.launch_gap_ms);
        count_connections = false;
      }
    }
  } else {
    // Players started before the server listens would find nobody (whichever way connections are then awaited).
    const bool bound =
        wait_until([&] { return udp_port_in_use(ports[0]) || server.poll().has_value(); }, options_.connect_timeout_s);
    const auto ended = server.poll();
    if (ended && count_connections) return fail("the server exited at start-up (" + ended->describe() + ")");
    if (!bound) {
      log_->warn("match {}: the server did not bind port {} within {} s; launching players anyway", request.label,
                 ports[0], options_.connect_timeout_s);
      count_connections = false;
    } else if (count_connections) {
      wait_until([&] { return udp_port_in_use(ports[1]) && udp_port_in_use(ports[2]); }, 0.2);
      baseline = count_sockets(server.pid());
      if (baseline < 0) count_connections = false;
    }
  }

  const int total = options_.keepers + options_.takers;
  const std::vector<int> gaps = join_gaps(request);
  for (int i = 0; i < total; ++i) {
    const bool keeper = i < options_.keepers;
    std::string name = player_stream_name(options_.keepers, i);
    const std::vector<std::string> argv = player_command(request, i, ports[0], policy);
    if (i == 0) std::ofstream(dir / "commands.txt", std::ios::app) << join(argv) << "\n";
    if (options_.launch_gap_ms > 0 && i > 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(options_.launch_gap_ms));
    try {
      players.push_back({name, std::make_unique<ChildProcess>(argv, dir, dir / (name + ".log"))});
    } catch (const std::exception& e) {
      return fail(e.what());
    }
    // Held: every player in turn (its number comes with its seed). Otherwise keepers in turn; takers' order is free.
    if (count_connections && (held || keeper || i == total - 1)) {
      ChildProcess& proc = *players.back().proc;
      const bool connected =
          wait_until([&] { return count_sockets(server.pid()) >= baseline + i + 1 || proc.poll().has_value(); },
                     options_.connect_timeout_s);
      if (!connected && !server.poll()) {
        if (held) {
          char secs[32];
          std::snprintf(secs, sizeof secs, "%.1f", options_.connect_timeout_s);
          return fail(name + " did not connect within " + secs + " s");
        }
        log_->warn("match {}: no new server socket for {} within {} s; no longer waiting for connections",
                   request.label, name, options_.connect_timeout_s);
        count_connections = false;
      }
    }
    if (held && i + 1 < total) {
      // The next player joins after this one's gap of cycles, which the trainer releases one (done) at a time.
      for (int c = 0; c < gaps[static_cast<std::size_t>(i)]; ++c) {
        std::string error;
        if (!coach.send("(done)") || !coach.await("(think)", options_.connect_timeout_s, error)) {
          if (auto e = server.poll()) return fail("the server ended (" + e->describe() + ") while the players joined");
          return fail(error.empty() ? "cannot send (done) to the server" : error);
        }
      }
    }
  }

  if (held) {
    // Everybody is in: kick off, stop watching, and release the held cycle.
    std::string error;
    if (!coach.request("(start)", "(ok start)", options_.connect_timeout_s, error) ||
        !coach.request("(eye off)", "(ok eye off)", options_.connect_timeout_s, error) || !coach.send("(done)")) {
      if (auto e = server.poll()) return fail("the server ended (" + e->describe() + ") before the kick-off");
      return fail(error.empty() ? "cannot send (done) to the server" : error);
    }
  } else if (options_.kickoff == Kickoff::kTrainer) {
    if (options_.join_cycles != 0) {
      // Chained players join over several cycles: kick off once the last one has had its first think.
      const fs::path all_in = dir / ("join." + std::to_string(total));
      if (!wait_until([&] { return fs::exists(all_in); }, options_.connect_timeout_s * total)) {
        if (auto e = server.poll()) return fail("the server ended (" + e->describe() + ") while the players joined");
        return fail("the players' join chain did not complete within " +
                    std::to_string(static_cast<int>(options_.connect_timeout_s * total)) +
                    " s (see the players' logs)");
      }
    }
    std::string error;
    if (!coach.start(ports[1], options_.connect_timeout_s, error)) return fail(error);
  }

  const auto n = static_cast<std::size_t>(request.episodes);
  while (true) {
    auto episodes = read_episodes(dir);
    if (episodes.size() >= n) {
      stop_all();
      for (std::size_t e = 0; e < n; ++e) result.durations_s.push_back(episodes[e].duration_cycles * cycle_s_);
      result.ok = true;
      return result;
    }
    std::string ended;
    if (auto e = server.poll()) ended = "the server ended (" + e->describe() + ")";
    for (auto& p : players) {
      if (!ended.empty()) break;
      if (auto e = p.proc->poll()) ended = p.name + " ended (" + e->describe() + ")";
    }
    if (!ended.empty()) {
      episodes = read_episodes(dir);  // the server may have finished the log as it exited
      if (episodes.size() >= n) continue;
      return fail(ended + " after " + std::to_string(episodes.size()) + " of " + std::to_string(n) + " episodes");
    }
    if (Clock::now() >= deadline) {
      char secs[32];
      std::snprintf(secs, sizeof secs, "%.1f", timeout_s);
      return fail(std::string("timed out after ") + secs + " s with " + std::to_string(episodes.size()) + " of " +
                  std::to_string(n) + " episodes");
    }
    std::this_thread::sleep_for(kPoll);
  }
}

EvalResult ProcessEvaluator::run_match_(const EvalRequest& request) const {
  std::vector<std::string> dirs;
  std::string failures;
  for (int attempt = 1; attempt <= 2; ++attempt) {
    const fs::path dir = options_.work_dir / (request.label + "-a" + std::to_string(attempt));
    Attempt a;
    try {
      a = run_attempt_(request, dir);
    } catch (const std::exception& e) {
      a.ok = false;
      a.failure = e.what();
    }
    if (a.ok) {
      if (!options_.keep_logs) {
        std::error_code ec;
        fs::remove_all(dir, ec);
      }
      return EvalResult{std::move(a.durations_s)};
    }
    dirs.push_back(dir.string());
    failures += (failures.empty() ? "" : "; ") + ("attempt " + std::to_string(attempt) + ": " + a.failure);
    if (attempt == 1)
      log_->warn("match {} failed ({}), logs in {}; retrying once", request.label, a.failure, dir.string());
  }
  throw EvaluationError("match " + request.label + " failed twice (" + failures + "); logs in " + dirs[0] + " and " +
                        dirs[1]);
}

std::vector<EvalResult> ProcessEvaluator::evaluate(std::span<const EvalRequest> requests) {
  std::vector<EvalResult> results(requests.size());
  run_requests_in_parallel(requests.size(), options_.jobs, [&](std::size_t i) {
    if ((requests[i].genome == nullptr && requests[i].keeper_policy.empty()) || requests[i].episodes < 1) {
      throw EvaluationError("bad evaluation request " + requests[i].label);
    }
    results[i] = run_match_(requests[i]);
  });
  return results;
}

}  // namespace trainer
