// Server: sessions, handshake, command routing and the per-cycle rules of real-time and synchronous mode.
#include "minisim/server/server.hpp"

#include "minisim/server/monitor_commands.hpp"
#include "minisim/server/show_text.hpp"

#include <spdlog/logger.h>
#include <spdlog/sinks/null_sink.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "minisim/server/encoders.hpp"
#include "minisim/server/game_log_writer.hpp"
#include "minisim/server/param_messages.hpp"

namespace minisim::server {
namespace {

template <typename T, typename Variant>
struct is_alternative;
template <typename T, typename... Ts>
struct is_alternative<T, std::variant<Ts...>> : std::bool_constant<(std::is_same_v<T, Ts> || ...)> {};

/// The core's command for a parsed one, when the core applies it.
template <typename Target>
std::optional<Target> to_core(const cmd::ClientCommand& c) {
  return std::visit(
      [](const auto& x) -> std::optional<Target> {
        using T = std::decay_t<decltype(x)>;
        if constexpr (is_alternative<T, Target>::value)
          return Target{x};
        else
          return std::nullopt;
      },
      c);
}

std::string side_text(Side s) { return s == Side::kRight ? "r" : "l"; }

constexpr int kMaxVersion = 19;
constexpr int kMonitorParamVersion = 15;  // the parameter set monitors get: all of rcssserver 15.0.1's
constexpr int kMaxMonitors = 32;          // rcssserver's max_monitors is -1 (no limit); a flood of inits stops here
constexpr int kMinVersion = 12;

}  // namespace

Server::Server(const MatchParams& params, std::uint64_t seed, ServerOptions options, Outbox& outbox,
               std::shared_ptr<spdlog::logger> logger)
    : params_(params), options_(options), outbox_(outbox), log_(std::move(logger)), schedule_(params.server) {
  if (!log_) log_ = std::make_shared<spdlog::logger>("minisim.server", std::make_shared<spdlog::sinks::null_sink_mt>());
  sim_ = std::make_unique<Simulation>(params_, seed, log_);
  sim_->set_episode_reseed(options_.episode_reseed);
  std::mt19937_64 first_join(seed ^ 0x66697273746a6f69ULL);  // "firstjoi": a draw of its own, apart from the match's
  first_join_thinks_ = static_cast<int>(first_join() % 3);
  text_.reserve(4096);
}

Server::~Server() = default;

void Server::set_episode_log(std::shared_ptr<EpisodeLog> log) { sim_->set_episode_log(std::move(log)); }

int Server::player_count() const {
  return static_cast<int>(std::count_if(sessions_.begin(), sessions_.end(),
                                        [](const auto& kv) { return kv.second.kind == ClientKind::kPlayer; }));
}

void Server::send(ClientId client, std::string_view text) {
  ++stats_.datagrams_out;
  outbox_.send(client, text);
}

void Server::drop(ClientId client) {
  sessions_.erase(client);
  order_.erase(std::remove(order_.begin(), order_.end(), client), order_.end());
  outbox_.drop(client);
}

void Server::receive(ClientKind kind, ClientId client, std::string_view datagram, std::int64_t now_ms) {
  ++stats_.datagrams_in;
  if (std::any_of(monitors_.begin(), monitors_.end(), [&](const Monitor& m) { return m.client == client; })) {
    handle_monitor(client, datagram);
    return;
  }
  auto it = sessions_.find(client);
  if (it == sessions_.end()) {
    // A monitor connects to the player port with (dispinit ...); it is not a player and is never waited for.
    if (kind == ClientKind::kPlayer) {
      if (const auto version = mon::parse_dispinit(datagram)) {
        handle_monitor_init(client, *version);
        return;
      }
    }
    // rcssserver reads its sockets only while it waits for (done)s: an init sent during its 50 ms pause before a
    // think is read after that think went out, so the newcomer's see timer starts with the next cycle's ticks.
    // The first player to join an empty server is read likewise, after a think that went to nobody.
    const bool awaiting_dones = think_outstanding_ && !all_done();
    if (params_.server.synch_mode && options_.prekickoff_think_ms > 0 && !awaiting_dones && sim_->state().time <= 0) {
      if (deferred_inits_.size() < 64) {
        deferred_inits_.push_back({kind, client, std::string(datagram)});
      } else {
        log_->warn("client {}: more than 64 newcomers before one think; its datagram is dropped", client);
      }
      return;
    }
    handle_init(kind, client, datagram);
    return;
  }
  Session& s = it->second;
  s.missed = 0;
  parser_.parse(s.kind, datagram, parsed_);
  if (parsed_.faults > 0) {
    stats_.bad_commands += parsed_.faults;
    log_->warn("client {}: {} bad command(s) in '{}'", client, parsed_.faults,
               datagram.substr(0, std::min<std::size_t>(datagram.size(), 80)));
  }
  for (const auto& r : parsed_.replies) send(client, r);
  for (const auto& c : parsed_.commands) {
    // a bye drops the session: stop at once
    if (sessions_.find(client) == sessions_.end()) break;
    if (s.kind == ClientKind::kPlayer)
      handle_player(client, s, c);
    else
      handle_coach(client, s, c);
  }
  (void)now_ms;
}

// rcssserver 15.0.1 serves monitor protocols 1-4 (1 and 2 binary); minisim the text ones, 3 and 4, and refuses the
// others as 15.0.1 refuses 5 and later.
void Server::handle_monitor_init(ClientId client, int version) {
  if (static_cast<int>(monitors_.size()) >= kMaxMonitors) {
    send(client, "(error no_more_monitor)");
    outbox_.drop(client);
    return;
  }
  if (version != 3 && version != 4) {
    log_->warn("monitor client {}: protocol version {} is not served (3 and 4 are)", client, version);
    send(client, "(error illegal_client_version)");
    outbox_.drop(client);
    return;
  }
  monitors_.push_back({client, version});
  log_->info("a new (v{}) monitor connected (client {})", version, client);
  // Monitors get every server parameter of 15.0.1, as its game log does (InitSenderCommonV8, client version 999).
  send(client, server_param_log_text(params_.server));
  send(client, player_param_text(params_.player, kMonitorParamVersion));
  for (const auto& t : params_.types) send(client, player_type_text(t, kMonitorParamVersion));
}

void Server::handle_monitor(ClientId client, std::string_view datagram) {
  const int time = sim_->state().time;
  auto reply = [&](std::string_view text) { send(client, mon::msg_text(time, 1, text)); };
  const mon::Command c = mon::parse_command(datagram);
  if (std::holds_alternative<mon::Bye>(c)) {
    std::erase_if(monitors_, [&](const Monitor& m) { return m.client == client; });
    outbox_.drop(client);
    log_->info("monitor client {} said dispbye", client);
  } else if (std::holds_alternative<mon::Start>(c)) {
    start_requested_ = true;
    try_start(0, false);
  } else if (const auto* mp = std::get_if<mon::MovePlayer>(&c); mp && mp->side != 1 && mp->side != -1) {
    log_->warn("monitor client {}: dispplayer side {} is neither 1 (left) nor -1 (right); ignored", client, mp->side);
  } else if (const auto* d = std::get_if<mon::Discard>(&c); d && d->side != 1 && d->side != -1) {
    log_->warn("monitor client {}: dispdiscard side {} is neither 1 (left) nor -1 (right); ignored", client, d->side);
  } else if (const auto* mp = std::get_if<mon::MovePlayer>(&c)) {
    TrainerCommand move = cmd::MovePlayer{std::string(sim_->team_name(mp->side < 0 ? Side::kRight : Side::kLeft)),
                                          mp->unum,
                                          {mp->x_m, mp->y_m},
                                          mp->body_deg,
                                          Vec2{0.0, 0.0}};
    if (!apply_trainer(move))
      log_->warn("monitor client {}: dispplayer {} {}: no such player", client, mp->side, mp->unum);
  } else if (const auto* d = std::get_if<mon::Discard>(&c)) {
    const auto id = sim_->find_player(d->side < 0 ? Side::kRight : Side::kLeft, d->unum);
    if (id) {
      sim_->remove_player(*id);
      pending_[*id].commands.clear();
      log_->info("monitor client {} discarded player {} {}", client, d->side, d->unum);
    }
  } else if (std::holds_alternative<mon::Compression>(c)) {
    reply("(warning compression_unsupported)");  // what rcssserver built without zlib answers
  } else if (std::holds_alternative<mon::Foul>(c) || std::holds_alternative<mon::Card>(c)) {
    log_->warn("monitor client {}: fouls and cards are not refereed by minisim; ignored", client);
  } else if (std::holds_alternative<mon::TrainerStart>(c) && (params_.server.coach || params_.server.coach_w_referee)) {
    start_requested_ = true;
    try_start(0, false);
    reply("(ok start)");
  } else {
    reply("(error illegal_command_form)");
  }
}

void Server::send_monitor_shows() {
  if (monitors_.empty()) return;
  for (const int version : {3, 4}) {
    text_.clear();
    for (const Monitor& m : monitors_) {
      if (m.version != version) continue;
      if (text_.empty()) append_show(text_, *sim_, params_.server, ShowFormat{true, version >= 4});
      send(m.client, text_);
      ++stats_.monitor_datagrams_out;
    }
  }
}

void Server::handle_init(ClientKind kind, ClientId client, std::string_view datagram) {
  auto req = parser_.parse_init(kind, datagram);
  if (!req) {
    log_->warn("client {}: refused first message '{}'", client,
               datagram.substr(0, std::min<std::size_t>(datagram.size(), 80)));
    send(client, "(error illegal_command_form)");
    outbox_.drop(client);
    return;
  }
  const int version = std::clamp(req->version, kMinVersion, kMaxVersion);
  if (version != req->version) log_->warn("client {}: protocol {} served as {}", client, req->version, version);
  Session s;
  s.kind = kind;
  s.version = version;
  if (kind == ClientKind::kPlayer) {
    std::optional<Side> side = sim_->team_side(req->team);
    if (req->reconnect) {
      std::optional<PlayerId> id = side ? sim_->find_player(*side, req->unum) : std::nullopt;
      if (!id) {
        send(client, "(error no_such_team_or_player)");
        outbox_.drop(client);
        return;
      }
      for (auto& [other, os] : sessions_)  // the old address is forgotten
        if (os.kind == ClientKind::kPlayer && os.player == *id) {
          drop(other);
          break;
        }
      s.player = *id;
      s.side = *side;
    } else {
      if (!side) {
        if (sim_->team_name(Side::kLeft).empty())
          side = Side::kLeft;
        else if (sim_->team_name(Side::kRight).empty())
          side = Side::kRight;
      }
      if (!side) {
        send(client, "(error no_more_team_or_player_or_goalie)");
        outbox_.drop(client);
        return;
      }
      try {
        s.player = sim_->add_player(*side, req->team, 0, req->goalie, 0);
      } catch (const std::invalid_argument& e) {
        log_->warn("client {}: cannot join {}: {}", client, req->team, e.what());
        send(client, "(error no_more_team_or_player_or_goalie)");
        outbox_.drop(client);
        return;
      }
      s.side = *side;
    }
    const auto& ps = sim_->state().players[s.player];
    if (pending_.size() <= s.player) pending_.resize(s.player + 1u);
    pending_[s.player].player = s.player;
    sessions_[client] = s;
    order_.push_back(client);
    send(client, std::string(req->reconnect ? "(reconnect " : "(init ") + side_text(s.side) + " " +
                     std::to_string(ps.unum) + " " + std::string(play_mode_name(sim_->state().play_mode)) + ")");
    send_parameters(client, version);
    if (version >= 18) {
      send(client, "(ok synch_see)");
      pending_[s.player].commands.emplace_back(minisim::cmd::SynchSee{});
    }
    log_->info("player {} {} {} joined (protocol {}, client {})", req->team, side_text(s.side), ps.unum, version,
               client);
    return;
  }
  if (kind == ClientKind::kTrainer) {
    if (!params_.server.coach && !params_.server.coach_w_referee) {
      // rcssserver (src/netif.cpp) takes an offline coach only in coach mode or with server::coach_w_referee=true.
      log_->warn("client {}: refused a trainer: neither server::coach nor server::coach_w_referee is on", client);
      send(client, "(error connected_offline_coach_without_coach_mode)");
      outbox_.drop(client);
      return;
    }
    for (const auto& [other, os] : sessions_)
      if (os.kind == ClientKind::kTrainer) {
        send(client, "(error already_have_offline_coach)");
        outbox_.drop(client);
        return;
      }
    sessions_[client] = s;
    order_.push_back(client);
    send(client, "(init ok)");
    send_parameters(client, version);
    log_->info("trainer joined (protocol {}, client {})", version, client);
    return;
  }
  std::optional<Side> side = sim_->team_side(req->team);
  bool taken = false;
  for (const auto& [other, os] : sessions_)
    if (os.kind == ClientKind::kOnlineCoach && side && os.side == *side) taken = true;
  if (!side || taken) {
    send(client, "(error no_such_team_or_already_have_coach)");
    outbox_.drop(client);
    return;
  }
  s.side = *side;
  sessions_[client] = s;
  order_.push_back(client);
  send(client, "(init " + side_text(*side) + " ok)");
  send_parameters(client, version);
  log_->info("online coach of {} joined (protocol {}, client {})", req->team, version, client);
}

void Server::send_parameters(ClientId client, int version) {
  send(client, server_param_text(params_.server, version));
  send(client, player_param_text(params_.player, version));
  for (const auto& t : params_.types) send(client, player_type_text(t, version));
}

void Server::handle_player(ClientId client, Session& s, const cmd::ClientCommand& c) {
  if (std::holds_alternative<cmd::Done>(c)) {
    s.awaiting_done = false;
    return;
  }
  if (std::holds_alternative<cmd::Bye>(c)) {
    log_->info("player client {} said bye", client);
    sim_->remove_player(s.player);
    pending_[s.player].commands.clear();
    drop(client);
    return;
  }
  if (std::holds_alternative<cmd::SenseBodyRequest>(c)) {
    send_sense_body(client, s);
    return;
  }
  if (std::holds_alternative<cmd::Score>(c)) {
    const auto& st = sim_->state();
    const bool left = s.side == Side::kLeft;
    send(client, "(score " + std::to_string(st.time) + " " + std::to_string(left ? st.score_left : st.score_right) +
                     " " + std::to_string(left ? st.score_right : st.score_left) + ")");
    return;
  }
  if (const auto* comp = std::get_if<cmd::Compression>(&c)) {
    send(client, comp->level == 0 ? "(ok compression 0)" : "(warning compression_not_supported)");
    return;
  }
  if (const auto* cl = std::get_if<cmd::Clang>(&c)) {
    send(client, "(ok clang (ver " + std::to_string(cl->min_ver) + " " + std::to_string(cl->max_ver) + "))");
    return;
  }
  if (std::holds_alternative<cmd::ChangeFocus>(c)) return;
  if (std::holds_alternative<cmd::SynchSee>(c))
    send(client, "(ok synch_see)");  // v19 focus: accepted, no effect in 15.0.1's model
  if (const auto* say = std::get_if<cmd::Say>(&c)) {
    const auto& ps = sim_->state().players[s.player];
    const std::string_view team = sim_->team_name(s.side);
    for (ClientId other : order_) {
      const Session& os = sessions_[other];
      if (os.kind != ClientKind::kPlayer && os.ear) {
        text_.clear();
        encode_coach_hear_say(sim_->state().time, team, ps.unum, say->message, text_);
        send(other, text_);
      }
    }
  }
  if (auto core = to_core<PlayerCommand>(c)) pending_[s.player].commands.push_back(std::move(*core));
}

void Server::handle_coach(ClientId client, Session& s, const cmd::ClientCommand& c) {
  const int time = sim_->state().time;
  if (std::holds_alternative<cmd::Done>(c)) {
    s.awaiting_done = false;
  } else if (std::holds_alternative<cmd::Bye>(c)) {
    drop(client);
  } else if (const auto* eye = std::get_if<cmd::Eye>(&c)) {
    s.eye = eye->on;
    send(client, eye->on ? "(ok eye on)" : "(ok eye off)");
  } else if (const auto* ear = std::get_if<cmd::Ear>(&c)) {
    s.ear = ear->on;
    send(client, ear->on ? "(ok ear on)" : "(ok ear off)");
  } else if (std::holds_alternative<cmd::Look>(c)) {
    text_.clear();
    encode_see_global(sim_->global_sensation(), s.version, text_, "ok look");
    send(client, text_);
  } else if (std::holds_alternative<cmd::TeamNames>(c)) {
    std::string r = "(ok team_names";
    for (Side side : {Side::kLeft, Side::kRight})
      if (!sim_->team_name(side).empty())
        r += " (team " + side_text(side) + " " + std::string(sim_->team_name(side)) + ")";
    send(client, r + ")");
  } else if (std::holds_alternative<cmd::CheckBall>(c)) {
    send(client, "(ok check_ball " + std::to_string(time) + " in_field)");
  } else if (std::holds_alternative<cmd::Start>(c)) {
    send(client, "(ok start)");
    start_requested_ = true;
    try_start(0, false);
  } else if (const auto* mode = std::get_if<cmd::ChangeMode>(&c)) {
    if (mode->mode == PlayMode::kPlayOn && sim_->can_start() != StartStatus::kReady &&
        sim_->can_start() != StartStatus::kAlreadyStarted) {
      send(client, "(ok change_mode)");
      start_requested_ = true;  // play_on waits for keepers and takers, as (start) does
      try_start(0, false);
    } else if (apply_trainer(*mode)) {
      send(client, "(ok change_mode)");
    } else {
      send(client, "(error illegal_mode)");
    }
  } else if (std::holds_alternative<cmd::MoveBall>(c) || std::holds_alternative<cmd::MovePlayer>(c)) {
    auto core = to_core<TrainerCommand>(c);
    send(client, core && apply_trainer(*core) ? "(ok move)" : "(error illegal_object_form)");
  } else if (std::holds_alternative<cmd::Recover>(c)) {
    apply_trainer(cmd::Recover{});
    send(client, "(ok recover)");
  } else if (const auto* cpt = std::get_if<cmd::ChangePlayerType>(&c)) {
    log_->warn("change_player_type {} {} {}: heterogeneous types are not simulated, ignored", cpt->team, cpt->unum,
               cpt->type);
    send(client, "(warning change_player_type_ignored)");
  } else if (std::holds_alternative<cmd::CoachSay>(c)) {
    send(client, "(ok say)");
  } else if (const auto* comp = std::get_if<cmd::Compression>(&c)) {
    send(client, comp->level == 0 ? "(ok compression 0)" : "(warning compression_not_supported)");
  } else if (const auto* cl = std::get_if<cmd::Clang>(&c)) {
    send(client, "(ok clang (ver " + std::to_string(cl->min_ver) + " " + std::to_string(cl->max_ver) + "))");
  }
}

bool Server::apply_trainer(const TrainerCommand& command) {
  // What the referee says on a trainer's command is heard at once (rcssserver: (hear 0 referee play_on) before the
  // next step), so send what the command added to the hear lists.
  std::vector<std::size_t> heard_before(order_.size(), 0);
  for (std::size_t i = 0; i < order_.size(); ++i) {
    const Session& s = sessions_[order_[i]];
    heard_before[i] =
        s.kind == ClientKind::kPlayer ? sim_->aural_sensations(s.player).size() : sim_->trainer_aural().size();
  }
  const bool ok = sim_->apply_trainer(command);
  for (std::size_t i = 0; i < order_.size(); ++i) {
    const ClientId client = order_[i];
    const Session& s = sessions_[client];
    const auto heard = s.kind == ClientKind::kPlayer ? sim_->aural_sensations(s.player) : sim_->trainer_aural();
    for (std::size_t k = heard_before[i]; k < heard.size(); ++k) send_hear(client, s, heard[k]);
  }
  return ok;
}

void Server::send_hear(ClientId client, const Session& s, const AuralSensation& a) {
  text_.clear();
  if (s.kind == ClientKind::kPlayer) {
    encode_player_hear(a, text_);
  } else {
    if (a.sender != AuralSensation::Sender::kReferee) return;
    if (s.kind == ClientKind::kTrainer)
      encode_trainer_referee_hear(a.time, a.message, text_);
    else
      encode_player_hear(a, text_);
  }
  send(client, text_);
}

void Server::try_start(std::int64_t now_ms, bool in_step) {
  const auto& sp = params_.server;
  const bool timed = sp.keepaway && sp.keepaway_start >= 0 && started_clock_ &&
                     now_ms - first_step_ms_ >= static_cast<std::int64_t>(sp.keepaway_start) * 1000;
  if (!start_requested_ && !timed) return;
  if (sim_->state().play_mode != PlayMode::kBeforeKickOff) {
    start_requested_ = false;
    return;
  }
  const StartStatus status = sim_->can_start();
  if (status == StartStatus::kReady) {
    // Inside a step (rcssserver's referee starts play during the step, the clock still at 0) the play_on joins that
    // step's referee hears; on a trainer's command it is heard at once.
    if (in_step)
      sim_->apply_trainer(cmd::Start{});
    else
      apply_trainer(cmd::Start{});
    start_requested_ = false;
    log_->info("kick off at cycle {}", sim_->state().time);
  } else if (status == StartStatus::kAlreadyStarted) {
    start_requested_ = false;
  } else if (!start_wait_logged_) {
    start_wait_logged_ = true;
    log_->info("start requested: waiting for {} to connect", status == StartStatus::kNoKeepers ? "keepers" : "takers");
  }
}

bool Server::all_done() const {
  return std::none_of(sessions_.begin(), sessions_.end(), [](const auto& kv) { return kv.second.awaiting_done; });
}

std::int64_t Server::poll(std::int64_t now_ms) {
  const auto& sp = params_.server;
  if (!started_clock_) {
    started_clock_ = true;
    first_step_ms_ = now_ms;
    next_cycle_ms_ = now_ms + sp.simulator_step;
  }
  if (finished_) return now_ms + sp.simulator_step;
  if (!sp.synch_mode) {
    while (now_ms >= next_cycle_ms_ && !finished_) {
      run_cycle(now_ms);
      next_cycle_ms_ += sp.simulator_step;
      if (now_ms - next_cycle_ms_ > 10 * sp.simulator_step) next_cycle_ms_ = now_ms;  // fell far behind: resynchronise
    }
    return next_cycle_ms_;
  }
  if (think_outstanding_) {
    if (!all_done()) {
      if (now_ms - think_sent_ms_ < options_.synch_timeout_ms) return think_sent_ms_ + options_.synch_timeout_ms;
      for (auto& [id, s] : sessions_)
        if (s.awaiting_done) {
          ++s.missed;
          ++stats_.missed_cycles;
          s.awaiting_done = false;
          log_->warn("client {} sent no (done) for cycle {} within {} ms ({} in a row){}", id, sim_->state().time,
                     options_.synch_timeout_ms, s.missed,
                     s.missed >= options_.absent_after_missed ? ": no longer waited for" : "");
        }
    }
    think_outstanding_ = false;
  }
  // Until the clock starts rcssserver sleeps 50 ms in every think (doSendThink): the players that join a waiting
  // server meet that pace, which sets how their see timers fall against each other.
  if (sim_->state().time <= 0 && now_ms < next_think_ms_) return next_think_ms_;
  // Nobody to wait for: free-run, except before kick-off with nobody connected who thinks (no player, no coach with
  // its eye on): then the loop waits, so that the first such client always meets the same point of the loop and a
  // held kick-off repeats exactly.
  const bool anyone_thinks = std::any_of(sessions_.begin(), sessions_.end(), [](const auto& kv) {
    return kv.second.kind == ClientKind::kPlayer || kv.second.eye;
  });
  if (!anyone_thinks && deferred_inits_.empty() && sim_->state().play_mode == PlayMode::kBeforeKickOff) {
    // rcssserver's loop steps on with nobody to wait for; the steps change nothing before kick-off but the shows
    // its monitors get, which go out here.
    send_monitor_shows();
    return now_ms + options_.idle_cycle_ms;
  }
  run_synch_until_think(now_ms);
  if (sim_->state().time <= 0) next_think_ms_ = now_ms + options_.prekickoff_think_ms;
  return sim_->state().time <= 0 && !think_outstanding_ ? next_think_ms_ : now_ms;
}

void Server::step(std::int64_t now_ms) {
  std::vector<PlayerCommands> batch;
  batch.reserve(pending_.size());
  for (auto& p : pending_)
    if (!p.commands.empty()) {
      batch.push_back(PlayerCommands{p.player, std::move(p.commands)});
      p.commands.clear();
    }
  const StepEvents events = sim_->step(batch);
  ++stats_.cycles;
  try_start(now_ms, true);
  if (game_log_) game_log_->write_cycle(*sim_);
  send_monitor_shows();
  if (events.episode_end) {
    const auto& e = *events.episode_end;
    log_->debug("episode {}: {} -> {} ({} cycles, {})", e.episode, e.start, e.end, e.end - e.start, e.reason);
    if (options_.max_episodes > 0 && sim_->episodes_ended() >= options_.max_episodes) {
      finished_ = true;
      log_->info("{} episodes played: finishing", sim_->episodes_ended());
    }
  }
}

// rcssserver sends what the referee says during the step itself, before any sense_body.
void Server::send_referee_hears() {
  for (ClientId client : order_) {
    const Session& s = sessions_[client];
    const auto heard = s.kind == ClientKind::kPlayer ? sim_->aural_sensations(s.player) : sim_->trainer_aural();
    for (const auto& a : heard)
      if (a.sender == AuralSensation::Sender::kReferee) send_hear(client, s, a);
  }
}

// Every player's sense_body, then the says heard this cycle (rcssserver's sendSenseBody, then the audio's new cycle).
void Server::send_sense_bodies() {
  for (ClientId client : order_) {
    const Session& s = sessions_[client];
    if (s.kind != ClientKind::kPlayer) continue;
    send_sense_body(client, s);
  }
  for (ClientId client : order_) {
    const Session& s = sessions_[client];
    if (s.kind != ClientKind::kPlayer) continue;
    for (const auto& a : sim_->aural_sensations(s.player))
      if (a.sender != AuralSensation::Sender::kReferee) send_hear(client, s, a);
  }
}

void Server::send_sense_body(ClientId client, const Session& s) {
  const BodySensation& body = sim_->body_sensation(s.player);
  if (outbox_.send_sense_body(client, body, s.version)) {
    ++stats_.datagrams_out;
    return;
  }
  text_.clear();
  encode_sense_body(body, s.version, text_);
  send(client, text_);
}

void Server::send_see(ClientId client, const Session& s) {
  sim_->visual_sensation(s.player, visual_);
  if (outbox_.send_see(client, visual_, s.version)) {
    ++stats_.datagrams_out;
    return;
  }
  text_.clear();
  encode_see(visual_, s.version, text_);
  send(client, text_);
}

void Server::send_visual_tick() {
  for (ClientId client : order_) {
    Session& s = sessions_[client];
    if (s.kind != ClientKind::kPlayer) continue;
    const auto& ps = sim_->state().players[s.player];
    if (ps.synch_see || !ps.enabled) continue;
    const int interval = visual_interval_ticks(ps.view_width == ViewWidth::kNarrow, ps.view_width == ViewWidth::kWide,
                                               ps.view_quality == ViewQuality::kLow);
    if (++s.see_count < interval) continue;
    s.see_count = 0;
    send_see(client, s);
  }
}

void Server::send_synch_visuals() {
  for (ClientId client : order_) {
    const Session& s = sessions_[client];
    if (s.kind == ClientKind::kPlayer && sim_->state().players[s.player].synch_see) send_see(client, s);
  }
}

void Server::send_coach_visuals() {
  for (ClientId client : order_) {
    const Session& s = sessions_[client];
    if (s.kind == ClientKind::kPlayer || !s.eye) continue;
    text_.clear();
    encode_see_global(sim_->global_sensation(), s.version, text_);
    send(client, text_);
  }
}

void Server::send_think() {
  bool any_think = false;
  for (ClientId client : order_) {
    Session& s = sessions_[client];
    if (s.kind != ClientKind::kPlayer && !s.eye) continue;
    send(client, "(think)");
    s.awaiting_done = s.missed < options_.absent_after_missed;
    any_think = any_think || s.awaiting_done;
  }
  think_outstanding_ = any_think;
}

void Server::run_synch_until_think(std::int64_t now_ms) {
  events_.clear();
  schedule_.until_think(events_);
  for (const SynchEvent e : events_) {
    switch (e) {
      case SynchEvent::kStep:
        step(now_ms);
        send_referee_hears();
        break;
      case SynchEvent::kSenseBody: send_sense_bodies(); break;
      case SynchEvent::kVisualTick: send_visual_tick(); break;
      case SynchEvent::kSynchVisual: send_synch_visuals(); break;
      case SynchEvent::kCoach: send_coach_visuals(); break;
      case SynchEvent::kThink:
        send_think();
        if (first_join_thinks_ > 0 && order_.empty()) {
          --first_join_thinks_;  // the first init waits for the drawn third of the see-tick period
          break;
        }
        first_join_thinks_ = 0;
        for (auto& d : deferred_inits_)
          if (sessions_.find(d.client) == sessions_.end()) handle_init(d.kind, d.client, d.datagram);
        deferred_inits_.clear();
        break;
    }
  }
  think_sent_ms_ = now_ms;
}

// Real time: a step, then sense_bodies and hears, the sees due and the coaches' visuals at once.
void Server::run_cycle(std::int64_t now_ms) {
  step(now_ms);
  send_referee_hears();
  send_sense_bodies();
  for (ClientId client : order_) {
    const Session& s = sessions_[client];
    if (s.kind != ClientKind::kPlayer) continue;
    for (int i = sim_->sees_due(s.player); i > 0; --i) send_see(client, s);
  }
  send_coach_visuals();
}

}  // namespace minisim::server
