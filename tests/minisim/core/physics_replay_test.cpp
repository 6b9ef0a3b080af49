// Per-step replay of rcssserver 15.0.1 (tests/data/rcssserver15/physics_replay): minisim, noise off, steps each
// play_on show with the commands the five players sent and must land on the next show within rcssserver's noise.
// The move is compared before the collisions (undone on both sides), the collisions by running minisim's resolution
// on rcssserver's own pre-collision positions. KA_PHYSICS_REPLAY_DIR=DIR replays another recording
// (scripts/dev/record_physics_replay.sh); KA_PHYSICS_REPLAY_VERBOSE=1 lists every residual out of bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "minisim/core/physics.hpp"
#include "minisim/core/show_state.hpp"
#include "minisim/core/simulation.hpp"
#include "minisim/server/command_parser.hpp"
#include "rcss_client/protocol/game_log_reader.hpp"

namespace minisim {
namespace {

namespace rp = rcss::protocol;

/// The recording: tests/data/rcssserver15/physics_replay, or KA_PHYSICS_REPLAY_DIR (a longer one, for analysis).
std::string data_dir() {
  if (const char* d = std::getenv("KA_PHYSICS_REPLAY_DIR"); d && *d) return std::string(d) + "/";
  return std::string(KA_TEST_DATA_DIR) + "/rcssserver15/physics_replay/";
}
bool verbose() {
  const char* v = std::getenv("KA_PHYSICS_REPLAY_VERBOSE");
  return v && *v && std::string(v) != "0";
}

template <typename T, typename Variant>
struct IsAlternative;
template <typename T, typename... Ts>
struct IsAlternative<T, std::variant<Ts...>> : std::bool_constant<(std::is_same_v<T, Ts> || ...)> {};

/// One datagram a player sent for a cycle.
struct Sent {
  Side side;
  int unum;
  std::string datagram;
};

/// Which body command rcssserver executed for a player in a step, from the show's counters.
enum class Body { kNone, kDash, kTurn, kKick, kOther };

const char* body_name(Body b) {
  switch (b) {
    case Body::kNone: return "none";
    case Body::kDash: return "dash";
    case Body::kTurn: return "turn";
    case Body::kKick: return "kick";
    default: return "other";
  }
}

/// One compared quantity of one step: |minisim - rcssserver| per axis (the larger one) against its noise bound.
struct Residual {
  int time = 0;            ///< T (the step T -> T+1)
  std::string who;         ///< "b" or "l 1"
  std::string quantity;    ///< pos, vel, body, neck
  std::string situation;   ///< e.g. "ball kick1", "player dash", "body turn moving"
  bool collision = false;  ///< rcssserver or minisim resolved a collision involving it
  double value = 0.0, bound = 0.0;
  bool within() const { return value <= bound; }
};

/// Summary of a replay.
struct Replay {
  std::vector<Residual> residuals;
  int steps = 0;           ///< steps compared
  int skipped_resets = 0;  ///< T+1 was a keepaway reset
  int kicks = 0, double_kicks = 0, dashes = 0, turns = 0, turns_moving = 0;
  int ball_collisions = 0, player_collisions = 0;  ///< steps with a ball collision; players marked collided
  int collision_steps = 0;                         ///< steps with any collision (rcssserver's or minisim's)
  int multi_collision_steps = 0;                   ///< steps where rcssserver marked three or more objects collided
  int collision_flips = 0;                         ///< players that collided on one server only (the noise decided)
  int collisions_decided_by_rounding = 0;     ///< collision steps reproduced only from positions moved within rounding
  std::vector<std::string> count_mismatches;  ///< body commands minisim executed differently from rcssserver
  std::vector<std::string> collision_mark_mismatches;        ///< rcssserver's collision marks not reproduced
  std::vector<double> noise_ratio_ball, noise_ratio_player;  ///< |residual| / (rand |v'|), free moves
};

constexpr double kPosQuant = 3.0e-4;  ///< m: the show rounds positions and velocities to 1e-4 (input and output)
constexpr double kDegQuant = 2.0e-3;  ///< deg: angles rounded to 1e-3
constexpr double kRelMargin = 0.02;   ///< 2 % on every noise bound

double axis_max(Vec2 d) { return std::max(std::fabs(d.x), std::fabs(d.y)); }

class PhysicsReplay {
 public:
  PhysicsReplay() {
    rp::GameLogReader reader;
    const auto err = reader.read_file(data_dir() + "game.rcg", log_);
    if (err) throw std::runtime_error("game.rcg: " + err->to_string());
    if (!log_.server_params || log_.player_types.empty()) throw std::runtime_error("game.rcg has no parameters");
    read_commands();
    read_episode_ends();
    noisy_.server = *log_.server_params;
    noisy_.types = log_.player_types;
    if (log_.player_params) noisy_.player = *log_.player_params;
    quiet_ = noisy_;
    quiet_.server.player_rand = quiet_.server.ball_rand = quiet_.server.kick_rand = 0.0;
    for (auto& t : quiet_.types) t.kick_rand = 0.0;
    quiet_.server.keepaway = false;  // rcssserver's resets are skipped; minisim's referee must not act
    quiet_.server.drop_ball_time = 0;
    quiet_.server.half_time = -1;
  }

  Replay run() {
    Replay r;
    Simulation sim(quiet_, 1);
    const rp::GameLogShow* first = log_.shows.empty() ? nullptr : &log_.shows.front();
    if (!first) return r;
    for (Side side : {Side::kLeft, Side::kRight})
      for (const auto& p : first->players)
        if (p.enabled() && p.side == side)
          sim.add_player(side, side == Side::kLeft ? "keepers" : "takers", p.unum, false, p.type);
    WorldState base = sim.state();
    base.play_mode = PlayMode::kPlayOn;
    server::CommandParser parser;
    server::ParsedCommands parsed;
    for (const rp::GameLogShow& show : log_.shows) {
      const int t = show.time;
      if (&show != log_.show_at(t)) continue;  // the clock stood: only the last show of a time counts
      const rp::GameLogShow* next = log_.show_at(t + 1);
      if (!next || !play_on_at(t) || !play_on_at(t + 1)) continue;
      if (episode_ends_.count(t + 1)) {
        ++r.skipped_resets;
        continue;
      }
      WorldState w = base;
      if (set_state_from_show(w, show) != 0) throw std::runtime_error("show " + std::to_string(t) + ": unknown player");
      sim.set_state(w);
      // The commands each player sent for T, in its sending order.
      std::vector<PlayerCommands> batch;
      std::map<PlayerId, std::vector<PlayerCommand>> by_player;
      auto [lo, hi] = commands_.equal_range(t);
      for (auto it = lo; it != hi; ++it) {
        const auto id = sim.find_player(it->second.side, it->second.unum);
        if (!id) continue;
        parser.parse(server::ClientKind::kPlayer, it->second.datagram, parsed);
        for (const auto& c : parsed.commands)
          std::visit(
              [&](const auto& x) {
                using T = std::decay_t<decltype(x)>;
                if constexpr (IsAlternative<T, PlayerCommand>::value) by_player[*id].push_back(x);
              },
              c);
      }
      for (auto& [id, cmds] : by_player) batch.push_back({id, cmds});
      sim.step(batch);
      compare(t, show, *next, w, by_player, sim, r);
      ++r.steps;
    }
    return r;
  }

 private:
  void read_commands() {
    std::ifstream in(data_dir() + "commands.txt");
    if (!in) throw std::runtime_error("cannot open commands.txt");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ls(line);
      int t = 0, unum = 0;
      std::string side;
      if (!(ls >> t >> side >> unum)) throw std::runtime_error("commands.txt: bad line " + line);
      std::string rest;
      std::getline(ls, rest);
      const auto b = rest.find('(');
      const Side s = side == "r" ? Side::kRight : Side::kLeft;
      commands_.emplace(t, Sent{s, unum, b == std::string::npos ? "" : rest.substr(b)});
    }
  }
  void read_episode_ends() {
    std::ifstream in(data_dir() + "episodes.kwy");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ls(line);
      int ep = 0, start = 0, end = 0;
      if (ls >> ep >> start >> end) episode_ends_.insert(end);
    }
  }
  bool play_on_at(int t) const {
    std::string mode;
    for (const auto& pm : log_.play_modes)
      if (pm.time <= t) mode = pm.mode;
    return mode == "play_on";
  }
  static Body executed(const rp::GameLogPlayer& a, const rp::GameLogPlayer& b) {
    auto count = [](const rp::GameLogPlayer& p, std::size_t i) { return i < p.counts.size() ? p.counts[i] : 0; };
    auto d = [&](std::size_t i) { return count(b, i) - count(a, i); };
    if (d(0) > 0) return Body::kKick;
    if (d(1) > 0) return Body::kDash;
    if (d(2) > 0) return Body::kTurn;
    if (d(3) > 0 || d(4) > 0 || d(8) > 0) return Body::kOther;
    return Body::kNone;
  }
  static Body executed_sim(const CommandCounts& a, const CommandCounts& b) {
    if (b.kick > a.kick) return Body::kKick;
    if (b.dash > a.dash) return Body::kDash;
    if (b.turn > a.turn) return Body::kTurn;
    if (b.catch_ > a.catch_ || b.move > a.move || b.tackle > a.tackle) return Body::kOther;
    return Body::kNone;
  }

  /// One object's state before the collisions of a step (after the move and the decay): position and velocity.
  struct PreCollision {
    Vec2 pos, vel;
  };
  /// Undoes the collision of a step: rcssserver (and minisim) set v *= -0.1 on a collided object after the decay, so
  /// the velocity before it is vel / -0.1 and the position before it pos_T + vel / (-0.1 decay).
  static PreCollision undo_collision(Vec2 pos_before, Vec2 pos_after, Vec2 vel_after, double decay, bool collided) {
    if (!collided) return {pos_after, vel_after};
    const Vec2 v = vel_after / -0.1;
    return {pos_before + v / decay, v};
  }

  void compare(int t, const rp::GameLogShow& show, const rp::GameLogShow& next, const WorldState& before,
               const std::map<PlayerId, std::vector<PlayerCommand>>& sent, const Simulation& sim, Replay& r) const {
    const WorldState& after = sim.state();
    const ServerParams& sp = noisy_.server;
    const std::size_t n = before.players.size();
    // Kick noise bound of every kick rcssserver executed (kick_rand x power/max_power x (pos_rate + speed_rate)).
    double kick_noise = 0.0;
    int kicks = 0;
    bool ball_col_rcss = false;
    std::vector<Body> body(n, Body::kNone);
    for (std::size_t i = 0; i < n; ++i) {
      const PlayerState& p = before.players[i];
      const rp::GameLogPlayer* a = show.player(p.side, p.unum);
      const rp::GameLogPlayer* b = next.player(p.side, p.unum);
      if (!a || !b) continue;
      if (b->state & 0x400u) ball_col_rcss = true;
      body[i] = executed(*a, *b);
      if (body[i] != Body::kKick) continue;
      ++kicks;
      const PlayerType& type = noisy_.types[static_cast<std::size_t>(p.type)];
      double power = 0.0;
      if (auto it = sent.find(static_cast<PlayerId>(i)); it != sent.end())
        for (const auto& c : it->second)
          if (const auto* k = std::get_if<cmd::Kick>(&c)) {
            power = std::clamp(k->power, sp.minpower, sp.maxpower);
            break;
          }
      const Vec2 rpos = before.ball.pos - p.pos;
      const double dir_diff = rp::angle_diff_deg(rpos.dir_deg(), p.body_deg);
      const double dist_ball = std::sqrt(rpos.norm2()) - type.player_size - sp.ball_size;
      const double pos_rate = 0.5 + 0.25 * (dir_diff / 180.0 + dist_ball / type.kickable_margin);
      const double speed_rate = 0.5 + 0.5 * std::sqrt(before.ball.vel.norm2()) / (sp.ball_speed_max * sp.ball_decay);
      kick_noise += type.kick_rand * (power / sp.maxpower) * (pos_rate + speed_rate);
    }
    r.kicks += kicks;
    if (kicks >= 2) ++r.double_kicks;
    bool ball_col_sim = false, any_col = ball_col_rcss;
    for (const auto& p : after.players) {
      ball_col_sim = ball_col_sim || p.collided_ball;
      any_col = any_col || p.collided_ball || p.collided_player;
    }
    for (std::size_t i = 0; i < n; ++i)
      if (const auto* b = next.player(before.players[i].side, before.players[i].unum); b && (b->state & 0xC00u))
        any_col = true;
    if (ball_col_rcss || ball_col_sim) ++r.ball_collisions;

    // 1. The move (commands, accel, speed caps, decay), compared before the collisions: positions within the noise.
    const double bq = 5.0e-5 / 0.1;  // the show's velocity rounding, seen through an undone collision
    const PreCollision ball_sim =
        undo_collision(before.ball.pos, after.ball.pos, after.ball.vel, sp.ball_decay, ball_col_sim);
    const PreCollision ball_rcss =
        undo_collision(before.ball.pos, next.ball_pos, next.ball_vel, sp.ball_decay, ball_col_rcss);
    {
      const double vprime = std::sqrt(ball_sim.vel.norm2()) / sp.ball_decay + kick_noise;
      const double noise = sp.ball_rand * vprime + kick_noise;
      std::string situation = kicks == 0 ? "ball free" : kicks == 1 ? "ball kick1" : "ball kick2+";
      if (kicks > 0 && std::sqrt(before.ball.vel.norm2()) > 1.0) situation += " fast";
      const bool col = ball_col_rcss || ball_col_sim;
      const double q = (ball_col_rcss || ball_col_sim ? bq / sp.ball_decay : 0.0);
      add(r, t, "b", "pos", situation, col, axis_max(ball_sim.pos - ball_rcss.pos),
          noise * (1.0 + kRelMargin) + kPosQuant + q);
      add(r, t, "b", "vel", situation, col, axis_max(ball_sim.vel - ball_rcss.vel),
          sp.ball_decay * noise * (1.0 + kRelMargin) + kPosQuant + (col ? bq : 0.0));
      if (kicks == 0 && !col && sp.ball_rand * vprime > 0.01)
        r.noise_ratio_ball.push_back(std::sqrt((ball_sim.pos - ball_rcss.pos).norm2()) / (sp.ball_rand * vprime));
    }
    std::vector<PreCollision> pre_rcss(n);
    for (std::size_t i = 0; i < n; ++i) {
      const PlayerState& p0 = before.players[i];
      const PlayerState& p1 = after.players[i];
      const rp::GameLogPlayer* a = show.player(p0.side, p0.unum);
      const rp::GameLogPlayer* b = next.player(p0.side, p0.unum);
      if (!a || !b) continue;
      const std::string who = std::string(p0.side == Side::kLeft ? "l " : "r ") + std::to_string(p0.unum);
      const Body body_sim = executed_sim(p0.counts, p1.counts);
      if (body[i] != body_sim)
        r.count_mismatches.push_back(std::to_string(t) + " " + who + ": rcssserver " + body_name(body[i]) +
                                     ", minisim " + body_name(body_sim));
      const PlayerType& type = noisy_.types[static_cast<std::size_t>(p0.type)];
      const bool col_rcss = (b->state & 0xC00u) != 0;
      const bool col_sim = p1.collided_player || p1.collided_ball;
      if (col_rcss && (b->state & 0x800u)) ++r.player_collisions;
      if (col_rcss != col_sim) ++r.collision_flips;
      const PreCollision sim_pre = undo_collision(p0.pos, p1.pos, p1.vel, type.player_decay, col_sim);
      pre_rcss[i] = undo_collision(p0.pos, b->pos, b->vel, type.player_decay, col_rcss);
      const double speed0 = std::sqrt(p0.vel.norm2());
      if (body[i] == Body::kDash) ++r.dashes;
      if (body[i] == Body::kTurn) {
        ++r.turns;
        if (speed0 > 0.05) ++r.turns_moving;
      }
      const double vprime = std::sqrt(sim_pre.vel.norm2()) / type.player_decay;
      const double noise = sp.player_rand * vprime;
      const bool col = col_rcss || col_sim;
      const std::string situation = std::string("player ") + body_name(body[i]);
      add(r, t, who, "pos", situation, col, axis_max(sim_pre.pos - pre_rcss[i].pos),
          noise * (1.0 + kRelMargin) + kPosQuant + (col ? bq / type.player_decay : 0.0));
      add(r, t, who, "vel", situation, col, axis_max(sim_pre.vel - pre_rcss[i].vel),
          type.player_decay * noise * (1.0 + kRelMargin) + kPosQuant + (col ? bq : 0.0));
      if (!col && noise > 0.01)
        r.noise_ratio_player.push_back(std::sqrt((sim_pre.pos - pre_rcss[i].pos).norm2()) / noise);
      // Body: a turn's noise is player_rand x the moment actually turned; d(moment/(1+I v))/dv x the rounding of v.
      double turn_bound = kDegQuant;
      std::string body_situation = "body no turn";
      if (body[i] == Body::kTurn) {
        double moment = 0.0;
        if (auto it = sent.find(static_cast<PlayerId>(i)); it != sent.end())
          for (const auto& c : it->second)
            if (const auto* k = std::get_if<cmd::Turn>(&c)) {
              moment = std::clamp(k->moment_deg, sp.minmoment, sp.maxmoment);
              break;
            }
        const double denom = 1.0 + type.inertia_moment * speed0;
        turn_bound += sp.player_rand * std::fabs(moment) / denom * (1.0 + kRelMargin) +
                      type.inertia_moment * std::fabs(moment) / (denom * denom) * 1.0e-4;
        body_situation = speed0 > 0.05 ? "body turn moving" : "body turn still";
      }
      add(r, t, who, "body", body_situation, false, rp::angle_diff_deg(p1.body_deg, b->body_deg), turn_bound);
      add(r, t, who, "neck", "neck", false, std::fabs(p1.neck_deg - b->neck_deg), kDegQuant);
    }

    // 2. The collisions: minisim's resolution applied to rcssserver's own pre-collision positions (noise included)
    //    must give rcssserver's positions and collision marks (hence velocities). Those positions are known only to
    //    the log's rounding (an undone collision divides the velocity's 5e-5 by 0.1 x decay: 1.25 mm for a player),
    //    which decides contacts at the edge and is magnified where two objects overlap deeply; so the resolution is
    //    also run from pre-collision positions moved within that rounding, and the best run is kept.
    if (!any_col) return;
    ++r.collision_steps;
    const double q_pos = 5.0e-5;  // the show's rounding of positions
    auto q_of = [&](bool collided, double decay) { return q_pos + (collided ? q_pos / (0.1 * decay) : 0.0); };
    WorldState pre = before;
    pre.play_mode = PlayMode::kPlayOn;
    pre.ball.pos = ball_rcss.pos;
    pre.ball.vel = ball_rcss.vel;
    for (std::size_t i = 0; i < n; ++i) {
      pre.players[i].pos = pre_rcss[i].pos;
      pre.players[i].vel = pre_rcss[i].vel;
    }
    std::vector<double> q(n + 1);
    q[n] = q_of(ball_col_rcss, sp.ball_decay);
    for (std::size_t i = 0; i < n; ++i) {
      const rp::GameLogPlayer* b = next.player(pre.players[i].side, pre.players[i].unum);
      q[i] = q_of(b && (b->state & 0xC00u), noisy_.types[static_cast<std::size_t>(pre.players[i].type)].player_decay);
    }
    struct Run {
      WorldState w;
      double score = 0.0;  ///< worst residual / bound, +10 per collision mark minisim does not reproduce
    };
    auto bound_of = [&](std::size_t i) { return 2.0 * q[i] + kPosQuant; };
    auto resolve = [&](const WorldState& start) {
      Run run{start, 0.0};
      std::mt19937_64 rng(1);
      physics::collisions(run.w, quiet_, rng);
      run.score = axis_max(run.w.ball.pos - next.ball_pos) / bound_of(n);
      for (std::size_t i = 0; i < n; ++i) {
        const PlayerState& p = run.w.players[i];
        const rp::GameLogPlayer* b = next.player(p.side, p.unum);
        if (!b) continue;
        run.score = std::max(run.score, axis_max(p.pos - b->pos) / bound_of(i));
        if (p.collided_ball != ((b->state & 0x400u) != 0) || p.collided_player != ((b->state & 0x800u) != 0))
          run.score += 10.0;
      }
      return run;
    };
    Run best = resolve(pre);
    std::mt19937_64 jitter(static_cast<std::uint64_t>(t));
    auto shake = [&](double qi) { return std::uniform_real_distribution<double>(-qi, qi)(jitter); };
    for (int k = 0; k < 64 && best.score > 1.0; ++k) {
      WorldState start = pre;
      start.ball.pos += Vec2{shake(q[n]), shake(q[n])};
      for (std::size_t i = 0; i < n; ++i) start.players[i].pos += Vec2{shake(q[i]), shake(q[i])};
      Run run = resolve(start);
      if (run.score < best.score) {
        best = std::move(run);
        if (best.score <= 1.0) ++r.collisions_decided_by_rounding;
      }
    }
    const WorldState& w = best.w;
    int ball_hits = 0, players_hit = 0;  // rcssserver's marks
    for (std::size_t i = 0; i < n; ++i) {
      const rp::GameLogPlayer* b = next.player(w.players[i].side, w.players[i].unum);
      if (b && (b->state & 0x400u)) ++ball_hits;
      if (b && (b->state & 0xC00u)) ++players_hit;
    }
    const int objects = (ball_hits > 0 ? 1 : 0) + players_hit;
    const std::string kind = objects < 2     ? "collision minisim only"
                             : objects >= 3  ? "collision multi"
                             : ball_hits > 0 ? "collision ball-player"
                                             : "collision player-player";
    if (objects >= 3) ++r.multi_collision_steps;
    add(r, t, "b", "pos", kind, true, axis_max(w.ball.pos - next.ball_pos), bound_of(n));
    add(r, t, "b", "vel", kind, true, axis_max(w.ball.vel - next.ball_vel), 2.0 * kPosQuant);
    for (std::size_t i = 0; i < n; ++i) {
      const PlayerState& p = w.players[i];
      const rp::GameLogPlayer* b = next.player(p.side, p.unum);
      if (!b) continue;
      const std::string who = std::string(p.side == Side::kLeft ? "l " : "r ") + std::to_string(p.unum);
      if (p.collided_ball != ((b->state & 0x400u) != 0) || p.collided_player != ((b->state & 0x800u) != 0))
        r.collision_mark_mismatches.push_back(std::to_string(t) + " " + who);
      add(r, t, who, "pos", kind, true, axis_max(p.pos - b->pos), bound_of(i));
      add(r, t, who, "vel", kind, true, axis_max(p.vel - b->vel), 2.0 * kPosQuant);
    }
  }
  static void add(Replay& r, int t, const std::string& who, const std::string& q, const std::string& situation,
                  bool collision, double value, double bound) {
    r.residuals.push_back({t, who, q, situation, collision, value, bound});
  }

  rp::GameLog log_;
  std::multimap<int, Sent> commands_;
  std::set<int> episode_ends_;
  MatchParams noisy_, quiet_;
};

const Replay& replay() {
  static const Replay r = PhysicsReplay().run();
  return r;
}

/// Per (quantity, situation, collision): count, out of bound, largest value / bound.
void print_summary(const Replay& r) {
  std::map<std::tuple<std::string, std::string, bool>, std::tuple<int, int, double>> rows;
  for (const Residual& x : r.residuals) {
    auto& [n, out, worst] = rows[{x.quantity, x.situation, x.collision}];
    ++n;
    if (!x.within()) ++out;
    worst = std::max(worst, x.bound > 0 ? x.value / x.bound : 0.0);
  }
  std::printf(
      "physics replay: %d steps, %d resets skipped, %d kicks (%d cycles with 2+), %d dashes, "
      "%d turns (%d moving), %d ball and %d player collisions\n",
      r.steps, r.skipped_resets, r.kicks, r.double_kicks, r.dashes, r.turns, r.turns_moving, r.ball_collisions,
      r.player_collisions);
  std::printf(
      "%d steps with collisions (%d of 3+ objects; %d reproduced only within the log's rounding), %d players "
      "collided on one server only (noise), %zu collision marks differ\n",
      r.collision_steps, r.multi_collision_steps, r.collisions_decided_by_rounding, r.collision_flips,
      r.collision_mark_mismatches.size());
  auto stats = [](const char* what, const std::vector<double>& v) {
    if (v.empty()) return;
    double sum = 0.0, worst = 0.0;
    for (double x : v) {
      sum += x;
      worst = std::max(worst, x);
    }
    std::printf("noise |residual| / (rand |v'|), %s: n %zu, mean %.3f, max %.3f (polar noise: mean 0.5, max 1)\n", what,
                v.size(), sum / static_cast<double>(v.size()), worst);
  };
  stats("ball", r.noise_ratio_ball);
  stats("players", r.noise_ratio_player);
  std::printf("%-5s %-22s %-4s %7s %5s %8s\n", "qty", "situation", "col", "n", "out", "max/bnd");
  for (const auto& [k, v] : rows)
    std::printf("%-5s %-22s %-4s %7d %5d %8.3f\n", std::get<0>(k).c_str(), std::get<1>(k).c_str(),
                std::get<2>(k) ? "yes" : "no", std::get<0>(v), std::get<1>(v), std::get<2>(v));
  if (verbose())
    for (const auto& m : r.collision_mark_mismatches) std::printf("  collision marks differ: %s\n", m.c_str());
  if (verbose())
    for (const Residual& x : r.residuals)
      if (!x.within())
        std::printf("  out: %d %s %s %s%s: %.6f > %.6f\n", x.time, x.who.c_str(), x.quantity.c_str(),
                    x.situation.c_str(), x.collision ? " (collision)" : "", x.value, x.bound);
}

TEST(PhysicsReplayTest, TheRecordingCoversKicksDashesTurnsAndCollisions) {
  const Replay& r = replay();
  print_summary(r);
  EXPECT_GE(r.steps, 300);
  EXPECT_GE(r.kicks, 20);
  EXPECT_GE(r.dashes, 500);
  EXPECT_GE(r.turns, 100);
  EXPECT_GE(r.turns_moving, 20);
  EXPECT_GE(r.double_kicks, 5);
  EXPECT_GE(r.ball_collisions, 5);
  EXPECT_GE(r.player_collisions, 50);
  EXPECT_GE(r.multi_collision_steps, 10);
}

// rcssserver's MPObject::noise is a vector of length U(0, rand |v'|) in a uniform direction: |residual| / (rand |v'|)
// is uniform on [0, 1] (mean 0.5). minisim draws it the same way; the per-axis square it drew before gives mean 0.77
// and up to 1.41.
TEST(PhysicsReplayTest, RcssserversMoveNoiseIsAVectorOfUniformLength) {
  const Replay& r = replay();
  ASSERT_GE(r.noise_ratio_player.size(), 1000u);
  ASSERT_GE(r.noise_ratio_ball.size(), 100u);
  for (const auto* v : {&r.noise_ratio_player, &r.noise_ratio_ball}) {
    double sum = 0.0, worst = 0.0;
    for (double x : *v) {
      sum += x;
      worst = std::max(worst, x);
    }
    EXPECT_NEAR(sum / static_cast<double>(v->size()), 0.5, v->size() > 1000 ? 0.03 : 0.06);
    EXPECT_LE(worst, 1.03);
  }
}

TEST(PhysicsReplayTest, MinisimExecutesTheBodyCommandsRcssserverExecuted) {
  const Replay& r = replay();
  for (const auto& m : r.count_mismatches) ADD_FAILURE() << m;
}

TEST(PhysicsReplayTest, EveryResidualIsWithinRcssserversNoise) {
  const Replay& r = replay();
  int out = 0;
  for (const Residual& x : r.residuals)
    if (!x.within() && ++out <= 20)
      ADD_FAILURE() << "T=" << x.time << " " << x.who << " " << x.quantity << " (" << x.situation
                    << (x.collision ? ", collision" : "") << "): |minisim - rcssserver| " << x.value << " > bound "
                    << x.bound;
  EXPECT_EQ(out, 0);
}

}  // namespace
}  // namespace minisim
