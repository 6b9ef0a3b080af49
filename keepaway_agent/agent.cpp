// The keepaway agent's decisions inside the client cycle: the policy bound on connecting, says fused, episodes
// counted, and each cycle's body, neck and say commands.
#include "keepaway_agent/agent.hpp"

#include <spdlog/spdlog.h>

#include <variant>

#include "keepaway_agent/say_codec.hpp"

namespace keepaway {

namespace proto = rcss::protocol;
namespace client = rcss::client;

KeepawayAgent::KeepawayAgent(AgentConfig config, std::unique_ptr<Policy> policy, std::mt19937_64 rng,
                             std::shared_ptr<spdlog::logger> log)
    : config_(std::move(config)), taker_(config_.min_conf), rng_(rng), log_(std::move(log)) {
  if (!log_) log_ = std::make_shared<spdlog::logger>("keepaway");
  if (config_.role == Role::kKeeper) {
    if (!policy) throw std::invalid_argument("a keeper needs a policy");
    keeper_.emplace(config_.keepers, config_.takers, std::move(policy), config_.min_conf);
  }
}

client::PlayerClientOptions KeepawayAgent::client_options() const {
  client::PlayerClientOptions o;
  o.team_name = config_.team;
  o.version = config_.version;
  return o;
}

void KeepawayAgent::on_connected(const proto::InitReply& reply, client::WorldModel&) {
  if (keeper_ && policy_factory_) keeper_->set_policy(policy_factory_(reply.unum));
}

void KeepawayAgent::track_episode(const client::WorldModel& wm) {
  if (!wm.reset_this_cycle()) return;
  if (episode_start_time_ >= 0) {
    const int cycles = wm.time() - episode_start_time_;
    ++stats_.episodes;
    stats_.episode_cycles += cycles;
    log_->info("episode {} ended after {} cycles ({:.1f} s)", stats_.episodes, cycles,
               cycles * wm.server_params().simulator_step / 1000.0);
  }
  episode_start_time_ = wm.time();
  if (keeper_) keeper_->on_episode_start(wm);
}

void KeepawayAgent::on_message(const proto::Message& message, client::WorldModel& wm) {
  if (std::holds_alternative<proto::SenseBody>(message)) {
    track_episode(wm);
  } else if (const auto* hear = std::get_if<proto::Hear>(&message)) {
    if (const auto report = teammate_report(*hear); report && wm.on_teammate_report(*report)) ++stats_.heard_fused;
  }
}

namespace {

/// The cycle's say: the ball and self as predicted after the commands just written; empty with say off.
std::string report(const client::WorldModel& wm) {
  const auto ball = wm.predicted_ball();
  SayInfo info;
  info.ball_pos = ball.pos;
  info.ball_vel = ball.vel;
  info.self_pos = wm.predicted_self_pos();
  info.ball_age = wm.time() - wm.ball_info_time();
  info.kicked = wm.kick_pending();
  return encode_say(info);
}

}  // namespace

// One machine-readable line per decision, the belief the decision was made on (read by scripts/belief_errors):
// belief TIME SIDE UNUM self X Y BODY ball X Y CONF players [l|r]UNUM:X:Y ... cmd COMMANDS
void KeepawayAgent::log_belief(const client::WorldModel& wm, const std::string& commands) const {
  std::string players;
  for (const auto side : {proto::Side::kLeft, proto::Side::kRight})
    for (const auto* p : wm.known_players(side))
      players +=
          fmt::format(" {}{}:{:.2f}:{:.2f}", side == proto::Side::kLeft ? 'l' : 'r', p->unum, p->pos.x, p->pos.y);
  const auto& self = wm.self();
  log_->debug("belief {} {} {} self {:.2f} {:.2f} {:.0f} ball {:.2f} {:.2f} {:.2f} players{} cmd {}", wm.time(),
              self.side == proto::Side::kRight ? 'r' : 'l', self.unum, self.pos.x, self.pos.y, self.body_deg,
              wm.ball().pos.x, wm.ball().pos.y, wm.ball().pos_conf, players, commands);
}

void KeepawayAgent::act(const client::WorldModel& wm, client::Effector& out) {
  const CycleCommands c = keeper_ ? keeper_->act(wm, rng_) : taker_.act(wm);
  if (const auto body = rcss::client::skills::to_command(c.body)) out.add(*body);
  if (c.turn_neck_deg) out.add(client::cmd::TurnNeck{*c.turn_neck_deg});
  // The effector has told the model of the commands above, so the say reports where they lead.
  if (config_.say && wm.ball().known()) out.add(client::cmd::Say{report(wm)});
  if (log_->should_log(spdlog::level::debug)) log_belief(wm, out.text());
}

KeepawayPlayer::KeepawayPlayer(client::DatagramChannel& channel, AgentConfig config, std::unique_ptr<Policy> policy,
                               std::mt19937_64 rng, const std::shared_ptr<spdlog::logger>& log,
                               std::chrono::milliseconds server_timeout)
    : agent(std::move(config), std::move(policy), rng, log),
      client(
          channel,
          [&] {
            auto o = agent.client_options();
            o.server_timeout = server_timeout;
            return o;
          }(),
          agent, log) {}

}  // namespace keepaway
