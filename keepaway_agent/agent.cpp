// The keepaway player's cycle: decode a datagram, update the world model, and on (think) or sense_body decide and
// encode.
#include "keepaway_agent/agent.hpp"

#include <spdlog/spdlog.h>

#include <variant>

#include "keepaway_agent/say_codec.hpp"

namespace keepaway {

namespace proto = rcss::protocol;

KeepawayAgent::KeepawayAgent(AgentConfig config, std::unique_ptr<Policy> policy, std::mt19937_64 rng,
                             std::shared_ptr<spdlog::logger> log)
    : config_(std::move(config)), taker_(config_.min_conf), rng_(rng), log_(std::move(log)), wm_(config_.team) {
  if (!log_) log_ = std::make_shared<spdlog::logger>("keepaway");
  if (config_.role == Role::kKeeper) {
    if (!policy) throw std::invalid_argument("a keeper needs a policy");
    keeper_.emplace(config_.keepers, config_.takers, std::move(policy), config_.min_conf);
  }
}

std::string KeepawayAgent::init_command() const {
  return "(init " + config_.team + " (version " + std::to_string(config_.version) + "))";
}

void KeepawayAgent::fuse_hear(const proto::Hear& hear) {
  if (const auto report = teammate_report(hear); report && wm_.on_teammate_report(*report)) ++stats_.heard_fused;
}

void KeepawayAgent::track_episode() {
  if (!wm_.reset_this_cycle()) return;
  if (episode_start_time_ >= 0) {
    const int cycles = wm_.time() - episode_start_time_;
    ++stats_.episodes;
    stats_.episode_cycles += cycles;
    log_->info("episode {} ended after {} cycles ({:.1f} s)", stats_.episodes, cycles,
               cycles * wm_.server_params().simulator_step / 1000.0);
  }
  episode_start_time_ = wm_.time();
  if (keeper_) keeper_->on_episode_start(wm_);
}

CycleCommands KeepawayAgent::decide() { return keeper_ ? keeper_->act(wm_, rng_) : taker_.act(wm_); }

std::string KeepawayAgent::report() const {
  if (!config_.say || !wm_.ball().known()) return {};
  const auto ball = wm_.predicted_ball();
  SayInfo info;
  info.ball_pos = ball.pos;
  info.ball_vel = ball.vel;
  info.self_pos = wm_.predicted_self_pos();
  info.ball_age = wm_.time() - wm_.ball_info_time();
  info.kicked = wm_.kick_pending();
  return encode_say(info);
}

// One machine-readable line per decision, the belief the decision was made on (read by scripts/belief_errors):
// belief TIME SIDE UNUM self X Y BODY ball X Y CONF players [l|r]UNUM:X:Y ... cmd COMMANDS
void KeepawayAgent::log_belief(const std::string& commands) const {
  std::string players;
  for (const auto side : {rcss::protocol::Side::kLeft, rcss::protocol::Side::kRight})
    for (const auto* p : wm_.known_players(side))
      players += fmt::format(" {}{}:{:.2f}:{:.2f}", side == rcss::protocol::Side::kLeft ? 'l' : 'r', p->unum, p->pos.x,
                             p->pos.y);
  const auto& self = wm_.self();
  log_->debug("belief {} {} {} self {:.2f} {:.2f} {:.0f} ball {:.2f} {:.2f} {:.2f} players{} cmd {}", wm_.time(),
              self.side == rcss::protocol::Side::kRight ? 'r' : 'l', self.unum, self.pos.x, self.pos.y, self.body_deg,
              wm_.ball().pos.x, wm_.ball().pos.y, wm_.ball().pos_conf, players, commands);
}

// Commands are applied by the next step: tell the model what was sent.
void KeepawayAgent::note_commands(const CycleCommands& c) {
  switch (c.body.kind) {
    case BodyCommand::Kind::kDash: wm_.on_dash(c.body.power); break;
    case BodyCommand::Kind::kTurn: wm_.on_turn(c.body.dir_deg); break;
    case BodyCommand::Kind::kKick: wm_.on_kick(c.body.power, c.body.dir_deg); break;
    case BodyCommand::Kind::kNone: break;
  }
  if (c.turn_neck_deg) wm_.on_turn_neck(*c.turn_neck_deg);
}

void KeepawayAgent::act(std::vector<std::string>& out, bool done) {
  if (initialised_ && last_acted_cycle_ != wm_.cycle()) {
    last_acted_cycle_ = wm_.cycle();
    CycleCommands c = decide();
    note_commands(c);
    c.say = report();
    std::string text = format_commands(c);
    if (log_->should_log(spdlog::level::debug)) log_belief(text);
    ++stats_.cycles_acted;
    if (!text.empty()) {
      log_->trace("send {}", text);
      out.push_back(std::move(text));
    }
  }
  if (done) out.emplace_back("(done)");
}

void KeepawayAgent::on_datagram(std::string_view text, std::vector<std::string>& out) {
  ++stats_.datagrams;
  log_->trace("recv {}", text);
  if (auto err = decoder_.decode(text, msg_)) {
    ++stats_.decode_errors;
    log_->warn("dropped a datagram: {}", err->to_string());
    return;
  }
  handle_(msg_, out);
}

void KeepawayAgent::on_message(const proto::Message& message, std::vector<std::string>& out) {
  ++stats_.datagrams;
  handle_(message, out);
}

void KeepawayAgent::handle_(const proto::Message& message, std::vector<std::string>& out) {
  std::visit(
      [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, proto::InitReply>) {
          wm_.on_init(m);
          initialised_ = true;
          if (keeper_ && policy_factory_) keeper_->set_policy(policy_factory_(m.unum));
          log_->info("connected as {} {} ({} side), play mode {}", config_.team, m.unum,
                     m.side == proto::Side::kLeft ? "left" : "right", m.play_mode);
        } else if constexpr (std::is_same_v<T, proto::SenseBody>) {
          wm_.on_sense_body(m);
          track_episode();
          if (!synchronous_) act(out, false);
        } else if constexpr (std::is_same_v<T, proto::Hear>) {
          wm_.on_hear(m);
          fuse_hear(m);
        } else if constexpr (std::is_same_v<T, proto::Think>) {
          if (!synchronous_) log_->info("synchronous mode: answering (think) with (done)");
          synchronous_ = true;
          act(out, true);
        } else if constexpr (std::is_same_v<T, proto::Error>) {
          ++stats_.server_errors;
          log_->warn("server error: {}", m.what);
        } else {
          wm_.on_message(message);
        }
      },
      message);
}

}  // namespace keepaway
