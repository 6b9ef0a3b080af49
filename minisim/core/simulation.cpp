// Simulation: players joining, the step in rcssserver 15's order, body/aural/global sensors and vision timing.
#include "minisim/core/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <spdlog/spdlog.h>

#include "minisim/core/episode_log.hpp"
#include "minisim/core/physics.hpp"

namespace minisim {
namespace {
/// |v| as rcssserver computes it (sqrt of the squared length).
inline double len(Vec2 v) { return std::sqrt(v.norm2()); }
}  // namespace

Simulation::Simulation(const MatchParams& params, std::uint64_t seed, std::shared_ptr<spdlog::logger> logger)
    : params_(params),
      logger_(std::move(logger)),
      streams_(seed),
      keepaway_(params, logger_),
      quant_(params.server.quantize_step),
      quant_l_(params.server.quantize_step_l) {
  if (params_.types.empty()) throw std::invalid_argument("MatchParams has no player types (use MatchParams::build)");
}

Simulation::~Simulation() = default;

SimulationSnapshot Simulation::snapshot() const {
  return SimulationSnapshot{state_, streams_, says_, heard_, trainer_heard_, episodes_ended_};
}

void Simulation::restore(const SimulationSnapshot& s) {
  if (s.state.players.size() != state_.players.size() || s.heard.size() != heard_.size()) {
    throw std::invalid_argument("restore: the snapshot has " + std::to_string(s.state.players.size()) +
                                " players, this match " + std::to_string(state_.players.size()));
  }
  for (std::size_t i = 0; i < state_.players.size(); ++i) {
    const PlayerState& a = s.state.players[i];
    const PlayerState& b = state_.players[i];
    if (a.side != b.side || a.unum != b.unum) {
      throw std::invalid_argument("restore: player " + std::to_string(i) + " of the snapshot is another player");
    }
  }
  state_ = s.state;
  streams_ = s.streams;
  says_ = s.says;
  heard_ = s.heard;
  trainer_heard_ = s.trainer_heard;
  episodes_ended_ = s.episodes_ended;
}

PlayerId Simulation::add_player(Side side, std::string_view team, int unum, bool goalie, int type) {
  if (side != Side::kLeft && side != Side::kRight)
    throw std::invalid_argument("add_player: side must be left or right");
  if (type < 0 || static_cast<std::size_t>(type) >= params_.types.size())
    throw std::invalid_argument("add_player: unknown player type " + std::to_string(type));
  std::string& name = side == Side::kLeft ? team_left_ : team_right_;
  if (name.empty())
    name = std::string(team);
  else if (name != team)
    throw std::invalid_argument("add_player: side already taken by team " + name);
  if (unum == 0) {
    for (int u = 1; u <= 11 && unum == 0; ++u)
      if (!find_player(side, u)) unum = u;
    if (unum == 0) throw std::invalid_argument("add_player: team " + name + " is full");
  }
  if (unum < 1 || unum > 11) throw std::invalid_argument("add_player: uniform number out of range [1, 11]");
  if (find_player(side, unum)) throw std::invalid_argument("add_player: number " + std::to_string(unum) + " taken");
  if (state_.players.size() >= 22) throw std::invalid_argument("add_player: field is full");
  PlayerState p;
  p.side = side;
  p.unum = unum;
  p.goalie = goalie;
  p.type = type;
  const PlayerType& t = params_.types[static_cast<std::size_t>(type)];
  physics::recover_all(p, t, params_.server);
  // rcssserver places new players off the pitch at (-unum*3*side, -PITCH_WIDTH/2 - 3).
  const double sx = side == Side::kLeft ? 1.0 : -1.0;
  p.pos = {-3.0 * unum * sx, -37.0};
  p.body_deg = side == Side::kLeft ? 0.0 : 180.0;
  state_.players.push_back(p);
  heard_.emplace_back();
  order_.clear();
  for (std::size_t i = 0; i < state_.players.size(); ++i) order_.push_back(static_cast<std::uint8_t>(i));
  std::sort(order_.begin(), order_.end(), [this](std::uint8_t a, std::uint8_t b) {
    const auto& pa = state_.players[a];
    const auto& pb = state_.players[b];
    if (pa.side != pb.side) return pa.side == Side::kLeft;
    return pa.unum < pb.unum;
  });
  return static_cast<PlayerId>(state_.players.size() - 1);
}

void Simulation::remove_player(PlayerId id) {
  if (id < state_.players.size()) state_.players[id].enabled = false;
}

std::optional<PlayerId> Simulation::find_player(Side side, int unum) const {
  for (std::size_t i = 0; i < state_.players.size(); ++i)
    if (state_.players[i].side == side && state_.players[i].unum == unum) return static_cast<PlayerId>(i);
  return std::nullopt;
}

std::optional<Side> Simulation::team_side(std::string_view team) const {
  if (!team_left_.empty() && team == team_left_) return Side::kLeft;
  if (!team_right_.empty() && team == team_right_) return Side::kRight;
  return std::nullopt;
}

std::string_view Simulation::team_name(Side side) const {
  return side == Side::kLeft ? std::string_view(team_left_) : side == Side::kRight ? std::string_view(team_right_) : "";
}

void Simulation::clear_heard() {
  for (auto& h : heard_) h.clear();
  trainer_heard_.clear();
}

void Simulation::say_referee(std::string_view text) {
  AuralSensation a;
  a.sender = AuralSensation::Sender::kReferee;
  a.time = state_.time;
  a.message = std::string(text);
  for (std::size_t i = 0; i < heard_.size(); ++i)
    if (state_.players[i].enabled) heard_[i].push_back(a);
  trainer_heard_.push_back(std::move(a));
}

void Simulation::move_objects() {
  const ServerParams& sp = params_.server;
  auto& rng = streams_.physics;
  physics::move_object(state_.ball.pos, state_.ball.vel, state_.ball.accel, sp.ball_accel_max, sp.ball_speed_max,
                       sp.ball_rand, sp.ball_decay, rng);
  for (std::uint8_t id : order_) {
    PlayerState& p = state_.players[id];
    if (!p.enabled) continue;
    const PlayerType& t = params_.types[static_cast<std::size_t>(p.type)];
    const double randp = sp.player_rand * (p.side == Side::kLeft ? sp.prand_factor_l : sp.prand_factor_r);
    physics::move_object(p.pos, p.vel, p.accel, sp.player_accel_max, t.player_speed_max, randp, t.player_decay, rng);
  }
  physics::collisions(state_, params_, rng);
}

void Simulation::update_stamina_all() {
  for (auto& p : state_.players)
    if (p.enabled) physics::update_stamina(p, params_.types[static_cast<std::size_t>(p.type)], params_.server);
}

StepEvents Simulation::step(std::span<const PlayerCommands> commands) {
  StepEvents events;
  clear_heard();
  for (auto& p : state_.players) p.kicked = p.kick_fault = p.tackled = false;
  apply_commands(commands);
  const PlayMode pm = state_.play_mode;
  const bool stopped_mode =
      pm == PlayMode::kAfterGoalLeft || pm == PlayMode::kAfterGoalRight || pm == PlayMode::kOffSideLeft ||
      pm == PlayMode::kOffSideRight || pm == PlayMode::kFoulChargeLeft || pm == PlayMode::kFoulChargeRight ||
      pm == PlayMode::kFoulPushLeft || pm == PlayMode::kFoulPushRight || pm == PlayMode::kBackPassLeft ||
      pm == PlayMode::kBackPassRight || pm == PlayMode::kFreeKickFaultLeft || pm == PlayMode::kFreeKickFaultRight ||
      pm == PlayMode::kCatchFaultLeft || pm == PlayMode::kCatchFaultRight;
  if (pm == PlayMode::kBeforeKickOff) {
    for (auto& p : state_.players) p.accel = {};
    state_.ball.accel = {};
    ++state_.stopped;
    referee_step(events);
  } else if (stopped_mode) {
    move_objects();
    ++state_.stopped;
    referee_step(events);
    if (state_.play_mode != pm) {
      ++state_.time;
      state_.stopped = 0;
    }
  } else if (pm != PlayMode::kTimeOver) {
    move_objects();
    ++state_.time;
    state_.stopped = 0;
    referee_step(events);
  } else {
    ++state_.stopped;
  }
  update_stamina_all();
  deliver_says();
  update_vision();
  events.time = state_.time;
  return events;
}

int Simulation::vision_period_ms(PlayerId id) const {
  const PlayerState& p = state_.players[id];
  double period = params_.server.send_step;
  if (p.view_width == ViewWidth::kNarrow)
    period *= 0.5;
  else if (p.view_width == ViewWidth::kWide)
    period *= 2.0;
  if (p.view_quality == ViewQuality::kLow) period *= 0.5;
  return std::max(1, static_cast<int>(std::lround(period)));
}

void Simulation::update_vision() {
  const int step_ms = std::max(1, params_.server.simulator_step);
  for (std::size_t i = 0; i < state_.players.size(); ++i) {
    PlayerState& p = state_.players[i];
    p.sees_due = 0;
    if (!p.enabled) continue;
    if (p.synch_see) {
      p.sees_due = 1;
      continue;
    }
    const int period = vision_period_ms(static_cast<PlayerId>(i));
    p.vision_ms += step_ms;
    while (p.vision_ms >= period) {
      ++p.sees_due;
      p.vision_ms -= period;
    }
  }
}

void Simulation::deliver_says() {
  const ServerParams& sp = params_.server;
  for (const PendingSay& say : says_) {
    AuralSensation self;
    self.sender = AuralSensation::Sender::kSelf;
    self.time = state_.time;
    self.message = say.message;
    heard_[say.speaker].push_back(std::move(self));
  }
  // Each listener hears at most hear_max messages per team per cycle, chosen among speakers within audio_cut_dist
  // (its attentionto target first, otherwise at random).
  const int cap = std::max(0, sp.hear_max);
  for (std::size_t li = 0; li < state_.players.size(); ++li) {
    const PlayerState& l = state_.players[li];
    if (!l.enabled || !l.ear_on) continue;
    for (int team = 0; team < 2; ++team) {
      const Side want = team == 0 ? l.side : (l.side == Side::kLeft ? Side::kRight : Side::kLeft);
      std::size_t candidates[32];
      std::size_t n = 0;
      std::optional<std::size_t> focused;
      for (std::size_t si = 0; si < says_.size(); ++si) {
        const PendingSay& say = says_[si];
        if (say.speaker == li) continue;
        const PlayerState& s = state_.players[say.speaker];
        if (s.side != want || len(s.pos - l.pos) > sp.audio_cut_dist) continue;
        if (l.focus_side == s.side && l.focus_unum == s.unum) focused = si;
        if (n < 32) candidates[n++] = si;
      }
      for (int k = 0; k < cap && n > 0; ++k) {
        std::size_t pick;
        if (focused && k == 0) {
          pick = *focused;
          n = static_cast<std::size_t>(std::remove(candidates, candidates + n, pick) - candidates);
        } else {
          const std::size_t j = std::uniform_int_distribution<std::size_t>(0, n - 1)(streams_.sensor);
          pick = candidates[j];
          candidates[j] = candidates[--n];
        }
        const PlayerState& s = state_.players[says_[pick].speaker];
        AuralSensation a;
        a.sender = team == 0 ? AuralSensation::Sender::kTeammate : AuralSensation::Sender::kOpponent;
        a.time = state_.time;
        a.unum = s.unum;
        const double head = l.body_deg + l.neck_deg;
        a.dir_deg = std::rint(rcss::protocol::normalize_deg((s.pos - l.pos).dir_deg() - head));
        a.message = says_[pick].message;
        heard_[li].push_back(std::move(a));
      }
    }
  }
  says_.clear();
}

std::span<const AuralSensation> Simulation::aural_sensations(PlayerId id) const {
  if (id >= heard_.size()) return {};
  return heard_[id];
}

BodySensation Simulation::body_sensation(PlayerId id) const {
  const PlayerState& p = state_.players[id];
  BodySensation b;
  b.time = state_.time;
  b.view_quality = p.view_quality;
  b.view_width = p.view_width;
  b.stamina = p.stamina;
  b.effort = p.effort;
  b.capacity = p.capacity;
  b.speed_amount = std::rint(len(p.vel) / 0.01) * 0.01;
  b.speed_dir_deg = std::rint(rcss::protocol::normalize_deg(p.vel.dir_deg() - p.body_deg - p.neck_deg));
  b.head_angle_deg = std::rint(p.neck_deg);
  b.kick_count = p.counts.kick;
  b.dash_count = p.counts.dash;
  b.turn_count = p.counts.turn;
  b.say_count = p.counts.say;
  b.turn_neck_count = p.counts.turn_neck;
  b.catch_count = p.counts.catch_;
  b.move_count = p.counts.move;
  b.change_view_count = p.counts.change_view;
  b.change_focus_count = p.counts.change_focus;
  b.arm.movable = std::max(0, p.arm_movable_until - state_.time);
  b.arm.expires = p.pointing ? std::max(0, p.arm_expires_at - state_.time) : 0;
  if (p.pointing) {
    const Vec2 rel = p.point_target - p.pos;
    b.arm.target_dist = std::rint(len(rel) / 0.01) * 0.01;
    b.arm.target_dir_deg = std::rint(rcss::protocol::normalize_deg(rel.dir_deg() - p.body_deg - p.neck_deg));
  }
  b.arm.count = p.counts.pointto;
  b.focus.side = p.focus_side;
  b.focus.unum = p.focus_unum;
  b.focus.count = p.counts.attentionto;
  b.tackle.expires = std::max(0, p.tackle_until - state_.time);
  b.tackle.count = p.counts.tackle;
  b.collided_ball = p.collided_ball;
  b.collided_player = p.collided_player;
  b.collided_post = p.collided_post;
  return b;
}

GlobalSensation Simulation::global_sensation() const {
  GlobalSensation g;
  g.time = state_.time;
  g.ball_pos = state_.ball.pos;
  g.ball_vel = state_.ball.vel;
  g.players.reserve(state_.players.size());
  for (std::uint8_t id : order_) {
    const PlayerState& p = state_.players[id];
    if (!p.enabled) continue;
    GlobalSensation::Player gp;
    gp.side = p.side;
    gp.team = team_name(p.side);
    gp.unum = p.unum;
    gp.goalie = p.goalie;
    gp.pos = p.pos;
    gp.vel = p.vel;
    gp.body_deg = p.body_deg;
    gp.neck_deg = p.neck_deg;
    if (p.pointing && p.arm_expires_at > state_.time)
      gp.point_dir_deg = rcss::protocol::normalize_deg((p.point_target - p.pos).dir_deg() - p.body_deg - p.neck_deg);
    gp.tackling = p.tackle_until > state_.time;
    gp.kicking = p.kicked;
    g.players.push_back(gp);
  }
  return g;
}

}  // namespace minisim
