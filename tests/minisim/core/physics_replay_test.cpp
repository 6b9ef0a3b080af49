// Per-step replay of rcssserver 15.0.1 (tests/data/rcssserver15/physics_replay): minisim, noise off, steps each
// play_on show with the commands the five players sent and must land on the next show within rcssserver's noise.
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
  int time = 0;              ///< T (the step T -> T+1)
  std::string who;           ///< "b" or "l 1"
  std::string quantity;      ///< pos, vel, body, neck
  std::string situation;     ///< e.g. "ball kick1", "player dash", "body turn moving"
  bool collision = false;    ///< rcssserver or minisim resolved a collision involving it
  double value = 0.0, bound = 0.0;
  bool within() const { return value <= bound; }
};

/// Summary of a replay.
struct Replay {
  std::vector<Residual> residuals;
  int steps = 0;             ///< steps compared
  int skipped_resets = 0;    ///< T+1 was a keepaway reset
  int kicks = 0, double_kicks = 0, dashes = 0, turns = 0, turns_moving = 0;
  int ball_collisions = 0, player_collisions = 0;
  std::vector<std::string> count_mismatches;  ///< body commands minisim executed differently from rcssserver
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
      commands_.emplace(t, Sent{side == "r" ? Side::kRight : Side::kLeft, unum, b == std::string::npos ? "" : rest.substr(b)});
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
    auto d = [&](std::size_t i) { return (i < b.counts.size() ? b.counts[i] : 0) - (i < a.counts.size() ? a.counts[i] : 0); };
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

  void compare(int t, const rp::GameLogShow& show, const rp::GameLogShow& next, const WorldState& before,
               const std::map<PlayerId, std::vector<PlayerCommand>>& sent, const Simulation& sim, Replay& r) const {
    const WorldState& after = sim.state();
    const ServerParams& sp = noisy_.server;
    // Kick noise bound of every kick rcssserver executed (kick_rand x power/max_power x (pos_rate + speed_rate)).
    double kick_noise = 0.0;
    int kicks = 0;
    bool ball_col_rcss = false, ball_col_sim = false;
    for (std::size_t i = 0; i < before.players.size(); ++i) {
      const PlayerState& p = before.players[i];
      const rp::GameLogPlayer* a = show.player(p.side, p.unum);
      const rp::GameLogPlayer* b = next.player(p.side, p.unum);
      if (!a || !b) continue;
      if (b->state & 0x400u) ball_col_rcss = true;
      if (after.players[i].collided_ball) ball_col_sim = true;
      if (executed(*a, *b) != Body::kKick) continue;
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
    const bool ball_col = ball_col_rcss || ball_col_sim;
    if (ball_col) ++r.ball_collisions;
    {
      // Ball: v' (after the accel, before noise and decay) from minisim's result; noise <= ball_rand |v'| per axis.
      const double vnext = std::sqrt(after.ball.vel.norm2());
      const double vprime = vnext / (sp.ball_decay * (ball_col_sim ? 0.1 : 1.0)) + kick_noise;
      const double noise = sp.ball_rand * vprime + kick_noise;
      const double vel_factor = sp.ball_decay;
      std::string situation = kicks == 0 ? "ball free" : kicks == 1 ? "ball kick1" : "ball kick2+";
      if (kicks > 0 && std::sqrt(before.ball.vel.norm2()) > 1.0) situation += " fast";
      add(r, t, "b", "pos", situation, ball_col, axis_max(after.ball.pos - next.ball_pos),
          noise * (1.0 + kRelMargin) + kPosQuant);
      add(r, t, "b", "vel", situation, ball_col, axis_max(after.ball.vel - next.ball_vel),
          vel_factor * noise * (1.0 + kRelMargin) + kPosQuant);
    }
    for (std::size_t i = 0; i < before.players.size(); ++i) {
      const PlayerState& p0 = before.players[i];
      const PlayerState& p1 = after.players[i];
      const rp::GameLogPlayer* a = show.player(p0.side, p0.unum);
      const rp::GameLogPlayer* b = next.player(p0.side, p0.unum);
      if (!a || !b) continue;
      const std::string who = std::string(p0.side == Side::kLeft ? "l " : "r ") + std::to_string(p0.unum);
      const Body body = executed(*a, *b);
      const Body body_sim = executed_sim(p0.counts, p1.counts);
      if (body != body_sim)
        r.count_mismatches.push_back(std::to_string(t) + " " + who + ": rcssserver " + body_name(body) + ", minisim " +
                                     body_name(body_sim));
      const bool pcol_rcss = (b->state & 0x800u) != 0, pcol_sim = p1.collided_player;
      const bool bcol = (b->state & 0x400u) != 0 || p1.collided_ball;
      const bool col = pcol_rcss || pcol_sim || bcol;
      if (pcol_rcss || pcol_sim) ++r.player_collisions;
      const PlayerType& type = noisy_.types[static_cast<std::size_t>(p0.type)];
      const double speed0 = std::sqrt(p0.vel.norm2());
      if (body == Body::kDash) ++r.dashes;
      if (body == Body::kTurn) {
        ++r.turns;
        if (speed0 > 0.05) ++r.turns_moving;
      }
      const double vprime = std::sqrt(p1.vel.norm2()) / (type.player_decay * (p1.collided_player || p1.collided_ball ? 0.1 : 1.0));
      const double noise = sp.player_rand * vprime;
      const std::string situation = std::string("player ") + body_name(body);
      add(r, t, who, "pos", situation, col, axis_max(p1.pos - b->pos), noise * (1.0 + kRelMargin) + kPosQuant);
      add(r, t, who, "vel", situation, col, axis_max(p1.vel - b->vel),
          type.player_decay * noise * (1.0 + kRelMargin) + kPosQuant);
      // Body: a turn's noise is player_rand x the moment actually turned; d(moment/(1+I v))/dv x the rounding of v.
      double turn_bound = kDegQuant;
      std::string body_situation = "body no turn";
      if (body == Body::kTurn) {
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
  std::printf("physics replay: %d steps, %d resets skipped, %d kicks (%d cycles with 2+), %d dashes, %d turns (%d moving), "
              "%d ball and %d player collisions\n",
              r.steps, r.skipped_resets, r.kicks, r.double_kicks, r.dashes, r.turns, r.turns_moving, r.ball_collisions,
              r.player_collisions);
  std::printf("%-5s %-22s %-4s %7s %5s %8s\n", "qty", "situation", "col", "n", "out", "max/bnd");
  for (const auto& [k, v] : rows)
    std::printf("%-5s %-22s %-4s %7d %5d %8.3f\n", std::get<0>(k).c_str(), std::get<1>(k).c_str(),
                std::get<2>(k) ? "yes" : "no", std::get<0>(v), std::get<1>(v), std::get<2>(v));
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
  EXPECT_GE(r.ball_collisions + r.player_collisions, 1);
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
