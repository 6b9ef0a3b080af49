// WorldModel: set-up messages, the per-cycle prediction from own commands, see/hear updates and queries.
#include "rcss_client/world/world_model.hpp"

#include <algorithm>
#include <cmath>

#include "rcss_client/world/localisation.hpp"
#include "rcss_client/world/physics.hpp"

namespace rcss::client {

using protocol::normalize_deg;

namespace {
int side_index(Side s) { return s == Side::kRight ? 1 : 0; }
const protocol::PlayerType kDefaultType{};
const PlayerState kNoPlayer{};
}  // namespace

WorldModel::WorldModel(std::string team_name, WorldModelOptions options)
    : team_name_(std::move(team_name)), options_(options) {
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < kMaxUnum; ++i) {
      players_[s][i].side = s == 0 ? Side::kLeft : Side::kRight;
      players_[s][i].unum = i + 1;
    }
}

void WorldModel::on_init(const protocol::InitReply& reply) {
  self_.side = reply.side;
  self_.unum = reply.unum;
  if (!reply.play_mode.empty()) play_mode_ = reply.play_mode;
}

void WorldModel::on_server_params(const protocol::ServerParams& params) { server_ = params; }
void WorldModel::on_player_params(const protocol::PlayerParams& params) { player_params_ = params; }

void WorldModel::on_player_type(const protocol::PlayerType& t) {
  if (t.id < 0 || t.id > 64) return;
  if (types_.size() <= static_cast<std::size_t>(t.id)) types_.resize(t.id + 1);
  types_[t.id] = t;
}

void WorldModel::on_change_player_type(const protocol::ChangePlayerType& change) {
  if (change.unum == self_.unum && change.type) self_.type_id = *change.type;
}

const protocol::PlayerType& WorldModel::type(int id) const {
  if (id >= 0 && static_cast<std::size_t>(id) < types_.size() && types_[id].id == id) return types_[id];
  return kDefaultType;
}

const PlayerState& WorldModel::player(Side side, int unum) const {
  if (side == Side::kNeutral || unum < 1 || unum > kMaxUnum) return kNoPlayer;
  return players_[side_index(side)][unum - 1];
}

PlayerState& WorldModel::slot(Side side, int unum) { return players_[side_index(side)][unum - 1]; }

void WorldModel::set_player(const PlayerState& p) {
  if (p.side == Side::kNeutral || p.unum < 1 || p.unum > kMaxUnum) return;
  slot(p.side, p.unum) = p;
}

std::vector<const PlayerState*> WorldModel::known_players(Side side) const {
  std::vector<const PlayerState*> out;
  if (side == Side::kNeutral) return out;
  for (const auto& p : players_[side_index(side)])
    if (p.known() && !(side == self_.side && p.unum == self_.unum)) out.push_back(&p);
  return out;
}

// ---------------------------------------------------------------- commands

void WorldModel::on_dash(double power, double dir_deg) {
  pending_.dash = true;
  pending_.dash_power = power;
  pending_.dash_dir_deg = dir_deg;
}
void WorldModel::on_turn(double moment_deg) {
  pending_.turn = true;
  pending_.turn_moment_deg = moment_deg;
}
void WorldModel::on_turn_neck(double angle_deg) {
  pending_.turn_neck = true;
  pending_.turn_neck_deg = angle_deg;
}
void WorldModel::on_kick(double power, double dir_deg) {
  pending_.kick = true;
  pending_.kick_power = power;
  pending_.kick_dir_deg = dir_deg;
}
void WorldModel::on_move(Vec2 target) {
  pending_.move = true;
  pending_.move_to = target;
}

// ---------------------------------------------------------------- sense_body: one step

void WorldModel::predict_step(const protocol::SenseBody* body) {
  const auto& t = self_type();
  // A command took effect when its counter moved (the server drops some); without counters, assume it did.
  auto executed = [&](bool pending, int before, int now) { return pending && (before < 0 || now > before); };
  const bool did_turn = executed(pending_.turn, counters_.turn, body ? body->turn_count : -1);
  const bool did_dash = executed(pending_.dash, counters_.dash, body ? body->dash_count : -1);
  const bool did_kick = executed(pending_.kick, counters_.kick, body ? body->kick_count : -1);
  const bool did_move = executed(pending_.move, counters_.move, body ? body->move_count : -1);

  // Ball: own kick, then the movement step.
  kicked_last_step_ = did_kick;
  if (ball_.known()) {
    advance_ball(ball_, did_kick);
    const double drift = 0.5 * server_.ball_rand * ball_.vel.norm();
    ball_var_ += drift * drift + (did_kick ? 0.01 : 0.0);
    ball_.pos_conf *= options_.conf_decay;
    ball_.vel_conf *= options_.conf_decay;
  }

  // Self: turn or dash (one body command per cycle), then the step.
  const double speed_before = self_.vel.norm();
  if (did_turn)
    self_.body_deg =
        normalize_deg(self_.body_deg + physics::turn_actual_deg(server_, t, pending_.turn_moment_deg, speed_before));
  Vec2 accel;
  if (did_dash)
    accel = physics::dash_accel(server_, t, pending_.dash_power, pending_.dash_dir_deg, self_.body_deg, self_.effort);
  if (did_move) {
    self_.pos = self_.side == Side::kRight ? -pending_.move_to : pending_.move_to;
    self_.vel = {};
  } else {
    Vec2 pred_pos = self_.pos, pred_vel = self_.vel;
    physics::step_object(pred_pos, pred_vel, accel, server_.player_accel_max, t.player_speed_max, t.player_decay);
    const bool collided = body && (body->collided_ball || body->collided_player || body->collided_post);
    if (body && !collided && t.player_decay > 0.0) {
      // The reported speed is the post-step velocity; undoing the decay gives this step's displacement exactly.
      const double head = normalize_deg(self_.body_deg + body->head_angle_deg);
      const Vec2 vel = Vec2::polar_deg(body->speed_amount, head + body->speed_dir_deg);
      self_.pos += vel / t.player_decay;
      self_.vel = vel;
    } else {
      self_.pos = pred_pos;
      self_.vel = pred_vel;
    }
  }
  if (body && body->collided_ball && ball_.known()) {
    // rcssserver pushed ball and self apart around their midpoint until they touch and reversed the ball (x -0.1):
    // without this a ball arriving fast is believed to run on through the body.
    const double touch = t.player_size + server_.ball_size;
    const Vec2 mid = (ball_.pos + self_.pos) / 2.0;
    Vec2 half = ball_.pos - self_.pos;
    half = half.norm() > 1e-6 ? half * (0.5 * touch / half.norm()) : Vec2::polar_deg(0.5 * touch, self_.body_deg);
    ball_.pos = mid + half;
    self_.pos = mid - half;
    ball_.vel *= -0.1;
    ball_var_ += 0.01;
  }
  self_var_ += did_dash ? 0.0008 : 0.0004;  // player_rand noise of the step, m^2
  self_.pos_conf *= options_.conf_decay;

  // Others drift with the default decay.
  for (auto& side : players_)
    for (auto& p : side) {
      if (!p.known()) continue;
      p.pos += p.vel;
      p.vel *= server_.player_decay;
      p.conf *= options_.conf_decay;
      if (p.conf < options_.forget_below) p.conf = 0.0;
    }

  if (body) {
    counters_ = {body->kick_count, body->dash_count, body->turn_count, body->move_count, body->turn_neck_count};
  }
  pending_ = Pending{};
}

void WorldModel::advance_ball(BallState& ball, bool kick) const {
  Vec2 accel;
  if (kick && ball.known()) {
    accel = physics::kick_accel(server_, self_type(), self_.pos, self_.body_deg, ball.pos, pending_.kick_power,
                                pending_.kick_dir_deg);
  }
  physics::step_object(ball.pos, ball.vel, accel, server_.ball_accel_max, server_.ball_speed_max, server_.ball_decay);
}

BallState WorldModel::predicted_ball() const {
  BallState b = ball_;
  if (b.known()) advance_ball(b, pending_.kick);
  return b;
}

Vec2 WorldModel::predicted_self_pos() const {
  const auto& t = self_type();
  Vec2 accel;
  if (pending_.dash)
    accel = physics::dash_accel(server_, t, pending_.dash_power, pending_.dash_dir_deg, self_.body_deg, self_.effort);
  Vec2 pos = self_.pos, vel = self_.vel;
  physics::step_object(pos, vel, accel, server_.player_accel_max, t.player_speed_max, t.player_decay);
  return pos;
}

void WorldModel::on_sense_body(const protocol::SenseBody& body) {
  if (cycle_ > 0)
    predict_step(&body);
  else
    counters_ = {body.kick_count, body.dash_count, body.turn_count, body.move_count, body.turn_neck_count};
  ++cycle_;
  time_ = body.time;
  seen_this_cycle_ = false;
  reset_this_cycle_ = false;
  self_.neck_deg = body.head_angle_deg;
  self_.stamina = body.stamina;
  self_.effort = body.effort;
  if (body.stamina_capacity) self_.stamina_capacity = *body.stamina_capacity;
  speed_amount_ = body.speed_amount;
  speed_dir_deg_ = body.speed_dir_deg;
  have_speed_ = true;
  self_.vel = Vec2::polar_deg(speed_amount_, self_.head_deg() + speed_dir_deg_);
  if (reset_pending_) {
    // The referee moved everybody and stopped the ball; only the next see tells where players are.
    reset_pending_ = false;
    reset_this_cycle_ = true;
    self_.pos_conf = 0.0;
    self_var_ = 1.0e6;
    if (server_.keepaway) {
      ball_.pos = {-server_.keepaway_length / 2.0 + 4.0, -server_.keepaway_width / 2.0 + 4.0};
      ball_var_ = 0.0;
      ball_.pos_conf = std::max(ball_.pos_conf, 0.9);
    } else {
      ball_var_ = 1.0e6;
      ball_.pos_conf = 0.0;
    }
    ball_.vel = {};
    ball_.vel_conf = 1.0;
    ball_prev_seen_cycle_ = -1;
    for (auto& side : players_)
      for (auto& p : side) {
        p.vel = {};
        p.conf = std::min(p.conf, 0.1);
      }
  }
}

// ---------------------------------------------------------------- see

Vec2 WorldModel::seen_to_field(double dist, double dir_deg) const {
  return self_.pos + Vec2::polar_deg(dist, self_.head_deg() + dir_deg);
}

Vec2 WorldModel::seen_rel_vel(double dist, double dir_deg, double dist_chg, double dir_chg_deg) const {
  // rcssserver: distchg = v_rel . e, dirchg = (v_rel . e_perp) / dist in degrees.
  const double a = self_.head_deg() + dir_deg;
  const Vec2 e = Vec2::polar_deg(1.0, a), n = Vec2::polar_deg(1.0, a + 90.0);
  return e * dist_chg + n * (dir_chg_deg * protocol::kRadPerDeg * dist);
}

void WorldModel::on_see(const protocol::See& see) {
  time_ = see.time;
  seen_this_cycle_ = true;
  const auto loc = localise(see, self_.head_deg());
  if (loc) {
    self_.body_deg = normalize_deg(loc->head_deg - self_.neck_deg);
    // Blend the localisation with the prediction by their variances; a jump far outside both (a referee's
    // move, a collision) resets the prediction.
    const double gate = 3.0 * std::sqrt(self_var_ + loc->pos_var) + 0.5;
    if ((loc->pos - self_.pos).norm() > gate) self_var_ = 1.0e6;
    const double w = self_var_ / (self_var_ + loc->pos_var);
    self_.pos = self_.pos + (loc->pos - self_.pos) * w;
    self_var_ = self_var_ * loc->pos_var / (self_var_ + loc->pos_var);
    self_.pos_conf = 1.0;
    self_.last_localised_time = see.time;
    if (have_speed_) self_.vel = Vec2::polar_deg(speed_amount_, self_.head_deg() + speed_dir_deg_);
  }
  update_ball(see);
  update_players(see);
}

void WorldModel::update_ball(const protocol::See& see) {
  if (!see.ball) return;
  const auto& b = *see.ball;
  const Vec2 seen = seen_to_field(b.dist, b.dir_deg);
  // Distance quantisation of movable objects: log steps of quantize_step (about +-5 % of the distance).
  const double sigma = 0.5 * (std::exp(server_.quantize_step) - 1.0) * b.dist / 1.7 + 0.02;
  const double seen_var = sigma * sigma + self_var_;
  std::optional<Vec2> seen_vel;
  if (b.dist_chg && b.dir_chg_deg) seen_vel = self_.vel + seen_rel_vel(b.dist, b.dir_deg, *b.dist_chg, *b.dir_chg_deg);
  // Somebody kicked or stopped the ball when its seen velocity departs from the predicted one: start afresh.
  const double vel_tol = 0.2 + 0.1 * b.dist * 0.1;
  const bool vel_jump = seen_vel && (*seen_vel - ball_.vel).norm() > vel_tol;
  const bool consistent =
      ball_.known() && !vel_jump && (seen - ball_.pos).norm() < 3.0 * std::sqrt(seen_var + ball_var_) + 0.3;
  if (consistent) {
    const double w = ball_var_ / (ball_var_ + seen_var);
    ball_.pos = ball_.pos + (seen - ball_.pos) * w;
    ball_var_ = ball_var_ * seen_var / (ball_var_ + seen_var);
  } else {
    ball_.pos = seen;
    ball_var_ = seen_var;
  }
  if (seen_vel) {
    ball_.vel = *seen_vel;
    ball_.vel_conf = 1.0;
  } else if (ball_prev_seen_cycle_ >= 0 && !consistent) {
    // The ball went elsewhere than predicted (a kick): velocity from the two sightings.
    const int k = cycle_ - ball_prev_seen_cycle_;
    if (k > 0 && k < 5) {
      const double d = server_.ball_decay;
      const double v0_scale = (1.0 - d) / (1.0 - std::pow(d, k));
      ball_.vel = (seen - ball_prev_seen_pos_) * (v0_scale * std::pow(d, k));
      ball_.vel_conf = 0.5;
    }
  }
  ball_prev_seen_pos_ = seen;
  ball_prev_seen_cycle_ = cycle_;
  ball_.pos_conf = 1.0;
  ball_.last_seen_time = see.time;
  ball_.last_seen_cycle = cycle_;
}

void WorldModel::update_players(const protocol::See& see) {
  anonymous_.clear();
  std::array<std::array<bool, kMaxUnum>, 2> updated{};
  auto apply = [&](PlayerState& p, const protocol::SeenPlayer& s, Vec2 pos) {
    const int gap = p.last_seen_cycle >= 0 ? cycle_ - p.last_seen_cycle : 0;
    if (s.dist_chg && s.dir_chg_deg) {
      p.vel = self_.vel + seen_rel_vel(s.dist, s.dir_deg, *s.dist_chg, *s.dir_chg_deg);
    } else if (p.known() && gap == 1) {
      p.vel = p.vel * 0.5 + (pos - p.pos) * (0.5 * server_.player_decay);
    }
    p.pos = pos;
    if (s.body_dir_deg) {
      p.body_deg = normalize_deg(self_.head_deg() + *s.body_dir_deg);
      p.neck_deg = s.head_dir_deg ? normalize_deg(*s.head_dir_deg - *s.body_dir_deg) : 0.0;
      p.body_known = true;
    }
    p.goalie = p.goalie || s.goalie;
    p.conf = 1.0;
    p.last_seen_time = see.time;
    p.last_seen_cycle = cycle_;
  };
  auto side_of = [&](const std::string& team) {
    if (team.empty() || self_.side == Side::kNeutral) return Side::kNeutral;
    if (team == team_name_) return self_.side;
    if (opponent_team_.empty() && !team_name_.empty()) opponent_team_ = team;
    return opponent_side();
  };
  std::vector<std::pair<const protocol::SeenPlayer*, Side>> anonymous;
  for (const auto& s : see.players) {
    const Side side = side_of(s.team);
    if (side != Side::kNeutral && s.unum >= 1 && s.unum <= kMaxUnum && !(side == self_.side && s.unum == self_.unum)) {
      apply(slot(side, s.unum), s, seen_to_field(s.dist, s.dir_deg));
      updated[side_index(side)][s.unum - 1] = true;
    } else {
      anonymous.emplace_back(&s, side);
    }
  }
  // Sightings without a number update tracked players not yet updated (of the team, when given): all pairs within
  // the gate, closest pairs first, so that a crowd of nameless (P)s is shared out as a whole.
  struct Pair {
    double d;
    std::size_t anon;
    int side, index;
  };
  std::vector<Pair> pairs;
  std::vector<Vec2> anon_pos(anonymous.size());
  for (std::size_t k = 0; k < anonymous.size(); ++k) {
    const auto& [s, side] = anonymous[k];
    anon_pos[k] = seen_to_field(s->dist, s->dir_deg);
    for (int si = 0; si < 2; ++si) {
      const Side ss = si == 0 ? Side::kLeft : Side::kRight;
      if (side != Side::kNeutral && ss != side) continue;
      for (int i = 0; i < kMaxUnum; ++i) {
        const auto& p = players_[si][i];
        if (!p.known() || updated[si][i] || (ss == self_.side && p.unum == self_.unum)) continue;
        const int gap = std::max(1, cycle_ - p.last_seen_cycle);
        const double gate = options_.match_gate_m + std::min(gap, 20) * 0.5;
        const double d = p.pos.dist(anon_pos[k]);
        if (d < gate) pairs.push_back({d, k, si, i});
      }
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.d < y.d; });
  std::vector<bool> placed(anonymous.size(), false);
  for (const auto& pr : pairs) {
    if (placed[pr.anon] || updated[pr.side][pr.index]) continue;
    apply(players_[pr.side][pr.index], *anonymous[pr.anon].first, anon_pos[pr.anon]);
    updated[pr.side][pr.index] = true;
    placed[pr.anon] = true;
  }
  for (std::size_t k = 0; k < anonymous.size(); ++k)
    if (!placed[k]) anonymous_.push_back(anon_pos[k]);
}

// ---------------------------------------------------------------- hear and dispatch

void WorldModel::on_hear(const protocol::Hear& hear) {
  if (hear.sender != protocol::HearSender::kReferee) return;
  if (hear.message.rfind("training Keepaway", 0) == 0) {
    reset_pending_ = true;
    ++episode_resets_;
    return;
  }
  // The keepaway referee resets the field silently on the first change to play_on.
  if (server_.keepaway && hear.message == "play_on" && play_mode_ == "before_kick_off") reset_pending_ = true;
  play_mode_ = hear.message;
}

bool WorldModel::on_teammate_report(const TeammateReport& r) {
  if (r.unum < 1 || r.unum > kMaxUnum || r.unum == self_.unum || self_.side == Side::kNeutral) return false;
  if (reset_this_cycle_) return false;
  bool used = false;
  // Said last cycle, predicted for this one: as good as a sighting one cycle old.
  constexpr double kReportConf = 0.95;
  PlayerState& mate = slot(self_.side, r.unum);
  if (mate.conf < kReportConf) {
    mate.pos = r.speaker_pos;
    mate.vel = {};
    mate.conf = kReportConf;
    mate.last_seen_time = time_;
    mate.last_seen_cycle = cycle_;
    used = true;
  }
  // The ball as the classic players take it: a report replaces what this player saw only when its own view is
  // stale, or when the report is newer and says the ball moves otherwise (a kick not seen yet), and never when the
  // ball is near enough to see well.
  const int report_info_time = time_ - 1 - r.ball_age;
  const bool newer = report_info_time > ball_info_time();
  const bool far = ball_.pos.dist(self_.pos) > options_.report_near_m;
  const bool stale = time_ - ball_info_time() > options_.report_stale_cycles;
  const bool moves_otherwise = r.speaker_kicked || r.ball_vel.dist(ball_.vel) > options_.report_vel_change;
  if (!kicked_last_step_ && (!ball_.known() || (far && (stale || (newer && moves_otherwise))))) {
    ball_.pos = r.ball_pos;
    ball_.vel = r.ball_vel;
    ball_var_ = 0.05 + 0.05 * r.ball_age;  // the codec's resolution and the speaker's own error, m^2
    ball_.pos_conf = std::max(ball_.pos_conf, kReportConf);
    ball_.vel_conf = 0.5;
    if (!ball_.known()) ball_.last_seen_time = report_info_time;
    ball_prev_seen_cycle_ = -1;
    ball_report_time_ = report_info_time;
    used = true;
  }
  return used;
}

void WorldModel::on_message(const protocol::Message& message) {
  std::visit(
      [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, protocol::InitReply>)
          on_init(m);
        else if constexpr (std::is_same_v<T, protocol::ServerParamMsg>)
          on_server_params(m.params);
        else if constexpr (std::is_same_v<T, protocol::PlayerParamMsg>)
          on_player_params(m.params);
        else if constexpr (std::is_same_v<T, protocol::PlayerTypeMsg>)
          on_player_type(m.type);
        else if constexpr (std::is_same_v<T, protocol::ChangePlayerType>)
          on_change_player_type(m);
        else if constexpr (std::is_same_v<T, protocol::SenseBody>)
          on_sense_body(m);
        else if constexpr (std::is_same_v<T, protocol::See>)
          on_see(m);
        else if constexpr (std::is_same_v<T, protocol::Hear>)
          on_hear(m);
      },
      message);
}

// ---------------------------------------------------------------- queries

Vec2 WorldModel::ball_pos_after(int n) const {
  const double d = server_.ball_decay;
  return ball_.pos + ball_.vel * ((1.0 - std::pow(d, n)) / (1.0 - d));
}

Vec2 WorldModel::ball_vel_after(int n) const { return ball_.vel * std::pow(server_.ball_decay, n); }

Vec2 WorldModel::self_pos_after(int n) const {
  const double d = self_type().player_decay;
  return self_.pos + self_.vel * ((1.0 - std::pow(d, n)) / (1.0 - d));
}

double WorldModel::kickable_distance() const { return kickable_distance(self_type()); }

double WorldModel::kickable_distance(const protocol::PlayerType& t) const {
  return physics::kickable_distance(server_, t);
}

bool WorldModel::ball_kickable() const { return ball_.known() && ball_.pos.dist(self_.pos) <= kickable_distance(); }

bool WorldModel::ball_kickable_by(const PlayerState& p) const {
  return ball_.known() && p.known() && ball_.pos.dist(p.pos) <= kickable_distance(kDefaultType);
}

}  // namespace rcss::client
