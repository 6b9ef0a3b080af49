// Command effects: player commands in player order with rcssserver's one-per-cycle rules, and trainer commands.
#include "minisim/core/simulation.hpp"

#include <type_traits>

#include "minisim/core/physics.hpp"

namespace minisim {
namespace {

enum DoneBits : std::uint32_t { kBodyDone = 1, kNeckDone = 2 };

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

bool move_allowed(PlayMode pm) {
  return pm == PlayMode::kBeforeKickOff || pm == PlayMode::kAfterGoalLeft || pm == PlayMode::kAfterGoalRight;
}

}  // namespace

void Simulation::apply_commands(std::span<const PlayerCommands> commands) {
  for (std::uint8_t id : order_) {
    std::uint32_t done = 0;
    for (const PlayerCommands& pc : commands) {
      if (pc.player != id) continue;
      for (const PlayerCommand& c : pc.commands) apply_player_command(id, c, done);
    }
  }
}

void Simulation::apply_player_command(PlayerId id, const PlayerCommand& command, std::uint32_t& done) {
  PlayerState& p = state_.players[id];
  if (!p.enabled) return;
  const ServerParams& sp = params_.server;
  const PlayerType& t = params_.types[static_cast<std::size_t>(p.type)];
  const bool frozen = p.tackle_until > state_.time;
  auto body = [&]() {
    if (done & kBodyDone) return false;
    done |= kBodyDone;
    return true;
  };
  std::visit(Overloaded{
                 [&](const cmd::Move& c) {
                   if (!body() || !move_allowed(state_.play_mode)) return;
                   Vec2 pos = c.pos;
                   if (p.side == Side::kRight) pos = -pos;
                   p.pos = pos;
                   p.vel = {};
                   p.accel = {};
                   ++p.counts.move;
                 },
                 [&](const cmd::Dash& c) {
                   if (frozen || !body()) return;
                   physics::dash(p, t, sp, c.power, c.dir_deg);
                   ++p.counts.dash;
                 },
                 [&](const cmd::Turn& c) {
                   if (frozen || !body()) return;
                   physics::turn(p, t, sp, c.moment_deg, streams_.physics);
                   ++p.counts.turn;
                 },
                 [&](const cmd::TurnNeck& c) {
                   if (done & kNeckDone) return;
                   done |= kNeckDone;
                   physics::turn_neck(p, sp, c.moment_deg);
                   ++p.counts.turn_neck;
                 },
                 [&](const cmd::Kick& c) {
                   if (frozen || !body()) return;
                   p.kicked = true;
                   const PlayMode pm = state_.play_mode;
                   if (pm == PlayMode::kBeforeKickOff || pm == PlayMode::kTimeOver || pm == PlayMode::kAfterGoalLeft ||
                       pm == PlayMode::kAfterGoalRight || pm == PlayMode::kOffSideLeft ||
                       pm == PlayMode::kOffSideRight) {
                     p.kick_fault = true;
                     return;
                   }
                   if (physics::kick(p, t, sp, state_.ball, c.power, c.dir_deg, streams_.physics))
                     ++p.counts.kick;
                   else
                     p.kick_fault = true;
                 },
                 [&](const cmd::Tackle&) {
                   if (frozen || !body()) return;
                   p.tackled = true;
                   p.tackle_until = state_.time + sp.tackle_cycles;
                   ++p.counts.tackle;
                 },
                 [&](const cmd::Catch&) {
                   if (frozen || !body()) return;
                   ++p.counts.catch_;
                 },
                 [&](const cmd::ChangeView& c) {
                   p.view_width = c.width;
                   if (c.quality) p.view_quality = *c.quality;
                   ++p.counts.change_view;
                 },
                 [&](const cmd::Say& c) {
                   if (sp.say_msg_size >= 0 && c.message.size() > static_cast<std::size_t>(sp.say_msg_size)) return;
                   says_.push_back({id, c.message});
                   ++p.counts.say;
                 },
                 [&](const cmd::PointTo& c) {
                   if (c.off) {
                     p.pointing = false;
                     ++p.counts.pointto;
                     return;
                   }
                   if (state_.time < p.arm_movable_until) return;
                   p.pointing = true;
                   p.point_target = p.pos + Vec2::polar_deg(c.dist, p.body_deg + p.neck_deg + c.dir_deg);
                   p.arm_movable_until = state_.time + sp.point_to_ban;
                   p.arm_expires_at = state_.time + sp.point_to_duration;
                   ++p.counts.pointto;
                 },
                 [&](const cmd::AttentionTo& c) {
                   if (c.off) {
                     p.focus_side = Side::kNeutral;
                     p.focus_unum = 0;
                   } else {
                     const Side other = p.side == Side::kLeft ? Side::kRight : Side::kLeft;
                     p.focus_side = c.our ? p.side : other;
                     p.focus_unum = c.unum;
                   }
                   ++p.counts.attentionto;
                 },
                 [&](const cmd::Ear& c) { p.ear_on = c.on; },
                 [&](const cmd::SynchSee&) { p.synch_see = true; },
                 [&](const cmd::Bye&) { p.enabled = false; },
                 [&](const cmd::Score&) {},
                 [&](const cmd::SenseBodyRequest&) {},
                 [&](const cmd::Done&) {},
             },
             command);
}

StartStatus Simulation::can_start() const {
  if (state_.keepaway.counted || state_.play_mode == PlayMode::kPlayOn) return StartStatus::kAlreadyStarted;
  if (!params_.server.keepaway) return StartStatus::kReady;
  int keepers = 0, takers = 0;
  for (const auto& p : state_.players) {
    if (!p.enabled) continue;
    if (p.side == Side::kLeft)
      ++keepers;
    else
      ++takers;
  }
  if (keepers == 0) return StartStatus::kNoKeepers;
  if (takers == 0) return StartStatus::kNoTakers;
  return StartStatus::kReady;
}

void Simulation::change_play_mode(PlayMode mode, StepEvents* events) {
  state_.play_mode = mode;
  if (events) events->play_mode_change = mode;
  if (params_.server.keepaway && mode == PlayMode::kPlayOn && !state_.keepaway.counted) {
    keepaway_.count(state_);
    keepaway_reset();
    if (events) events->keepaway_reset = true;
  }
  if (mode != PlayMode::kAfterGoalLeft && mode != PlayMode::kAfterGoalRight) say_referee(play_mode_name(mode));
}

// What the referee says on a trainer's command joins the hear lists of the cycle (the Server sends the new lines).
bool Simulation::apply_trainer(const TrainerCommand& command) {
  return std::visit(Overloaded{
                        [&](const trainer_cmd::MoveBall& c) {
                          state_.ball.pos = c.pos;
                          state_.ball.vel = c.vel.value_or(Vec2{});
                          state_.ball.accel = {};
                          return true;
                        },
                        [&](const trainer_cmd::MovePlayer& c) {
                          const auto side = team_side(c.team);
                          if (!side) return false;
                          const auto id = find_player(*side, c.unum);
                          if (!id) return false;
                          PlayerState& p = state_.players[*id];
                          p.pos = c.pos;
                          if (c.body_deg) p.body_deg = rcss::protocol::normalize_deg(*c.body_deg);
                          if (c.vel) p.vel = *c.vel;
                          physics::collisions(state_, params_, streams_.physics);
                          return true;
                        },
                        [&](const trainer_cmd::ChangeMode& c) {
                          if (c.mode == PlayMode::kNull || c.mode == PlayMode::kMax) return false;
                          if (c.mode == PlayMode::kPlayOn && params_.server.keepaway &&
                              can_start() != StartStatus::kReady && can_start() != StartStatus::kAlreadyStarted)
                            return false;
                          change_play_mode(c.mode, nullptr);
                          return true;
                        },
                        [&](const trainer_cmd::Start&) {
                          if (params_.server.keepaway) {
                            const StartStatus s = can_start();
                            if (s == StartStatus::kAlreadyStarted) return true;
                            if (s != StartStatus::kReady) return false;
                            change_play_mode(PlayMode::kPlayOn, nullptr);
                            return true;
                          }
                          if (state_.play_mode != PlayMode::kBeforeKickOff) return true;
                          state_.ball = {};
                          change_play_mode(PlayMode::kKickOffLeft, nullptr);
                          return true;
                        },
                        [&](const trainer_cmd::Recover&) {
                          for (auto& p : state_.players)
                            if (p.enabled)
                              physics::recover_all(p, params_.types[static_cast<std::size_t>(p.type)], params_.server);
                          return true;
                        },
                        [&](const trainer_cmd::Eye&) { return true; },
                        [&](const trainer_cmd::Ear&) { return true; },
                        [&](const trainer_cmd::Look&) { return true; },
                    },
                    command);
}

}  // namespace minisim
