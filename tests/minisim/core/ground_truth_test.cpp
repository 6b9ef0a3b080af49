// Replays rcssserver 15.0.1's ground-truth run (see_global every cycle + every command sent) through minisim's
// physics one step at a time, and checks predictions against the next see_global and keeper 1's sense_body.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/minisim/core/test_support.hpp"

namespace minisim {
namespace {

const std::string kDir = std::string(KA_TEST_DATA_DIR) + "/transcripts/rcssserver15/ground_truth/";

struct GlobalPlayer {
  Vec2 pos, vel;
  double body = 0, neck = 0;
};
struct Global {
  Vec2 ball, ball_vel;
  std::map<std::pair<int, int>, GlobalPlayer> players;  // (side 0/1, unum)
};

std::map<int, Global> read_globals() {
  std::map<int, Global> out;
  std::ifstream in(kDir + "gt_v15_trainer.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("(see_global ", 0) != 0) continue;
    const int t = std::stoi(line.substr(12));
    Global g;
    if (const auto b = line.find("((b) "); b != std::string::npos)
      std::sscanf(line.c_str() + b, "((b) %lf %lf %lf %lf)", &g.ball.x, &g.ball.y, &g.ball_vel.x, &g.ball_vel.y);
    for (std::size_t at = line.find("((p \""); at != std::string::npos; at = line.find("((p \"", at + 1)) {
      char team[32] = {};
      int unum = 0;
      GlobalPlayer p;
      if (std::sscanf(line.c_str() + at, "((p \"%31[^\"]\" %d) %lf %lf %lf %lf %lf %lf", team, &unum, &p.pos.x,
                      &p.pos.y, &p.vel.x, &p.vel.y, &p.body, &p.neck) == 8)
        g.players[{std::string(team) == "Keepers" ? 0 : 1, unum}] = p;
    }
    out[t] = g;  // the last see_global of a cycle wins
  }
  return out;
}

/// Commands sent during each cycle by one client ("CYCLE<TAB>(cmd ...)").
std::map<int, std::vector<PlayerCommand>> read_sent(const std::string& file) {
  std::map<int, std::vector<PlayerCommand>> out;
  std::ifstream in(kDir + file);
  std::string line;
  while (std::getline(in, line)) {
    const auto tab = line.find('\t');
    if (tab == std::string::npos || line[0] == '-') continue;
    const int t = std::stoi(line.substr(0, tab));
    const char* c = line.c_str() + tab + 1;
    char name[16] = {};
    double a = 0.0, b = 0.0;
    const int n = std::sscanf(c, "(%15[a-z_] %lf %lf)", name, &a, &b);
    if (n < 2) continue;
    const std::string cmd_name = name;
    if (n == 2) b = 0.0;
    if (cmd_name == "turn")
      out[t].push_back(cmd::Turn{a});
    else if (cmd_name == "dash")
      out[t].push_back(cmd::Dash{a, b});
    else if (cmd_name == "kick")
      out[t].push_back(cmd::Kick{a, b});
    else if (cmd_name == "turn_neck")
      out[t].push_back(cmd::TurnNeck{a});
  }
  return out;
}

/// keeper 1's stamina per cycle from its sense_body.
std::map<int, double> read_stamina() {
  std::map<int, double> out;
  std::ifstream in(kDir + "gt_v15_keeper1.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("(sense_body ", 0) != 0) continue;
    const auto at = line.find("(stamina ");
    if (at == std::string::npos) continue;
    out[std::stoi(line.substr(12))] = std::stod(line.substr(at + 9));
  }
  return out;
}

TEST(GroundTruth, OneStepPredictionsMatchRcssserverWithinItsNoise) {
  const auto globals = read_globals();
  ASSERT_GT(globals.size(), 1000u);
  const char* files[5] = {"gt_v15_keeper1_sent.txt", "gt_v15_keeper2_sent.txt", "gt_v15_keeper3_sent.txt",
                          "gt_v15_taker1_sent.txt", "gt_v15_taker2_sent.txt"};
  std::vector<std::map<int, std::vector<PlayerCommand>>> sent;
  for (const char* f : files) sent.push_back(read_sent(f));
  MatchParams mp = test::make_params(true, true);
  Simulation sim(mp, 1);
  test::add_keepaway_players(sim);
  ASSERT_TRUE(sim.apply_trainer(trainer_cmd::Start{}));
  const auto stamina = read_stamina();
  std::set<int> resets;  // episode ends from the run's .kwy: the field is reset in those steps
  {
    std::ifstream kwy(kDir + "gt_v15.kwy");
    std::string line;
    while (std::getline(kwy, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream f(line);
      int ep = 0, start = 0, end = 0;
      f >> ep >> start >> end;
      resets.insert(end);
    }
  }
  ASSERT_GT(resets.size(), 10u);
  int stamina_checks = 0, stamina_ok = 0;
  int ball_checks = 0, ball_ok = 0, player_checks = 0, player_ok = 0, turn_checks = 0, turn_ok = 0;
  for (const auto& [t, g] : globals) {
    const auto next = globals.find(t + 1);
    if (t < 1 || next == globals.end()) continue;
    const Global& g1 = next->second;
    if (resets.count(t + 1) || (g1.ball == Vec2{-6.0, -6.0} && !(g.ball == Vec2{-6.0, -6.0}))) {  // a reset
      sim.apply_trainer(trainer_cmd::Recover{});
      continue;
    }
    WorldState w = sim.state();
    w.ball.pos = g.ball;
    w.ball.vel = g.ball_vel;
    w.ball.accel = {};
    for (auto& p : w.players) {
      const auto it = g.players.find({p.side == Side::kLeft ? 0 : 1, p.unum});
      if (it == g.players.end()) continue;
      p.pos = it->second.pos;
      p.vel = it->second.vel;
      p.accel = {};
      p.body_deg = it->second.body;
      p.neck_deg = it->second.neck;
      p.tackle_until = 0;
    }
    w.keepaway.takeover_count = 0;
    sim.set_state(w);
    std::vector<PlayerCommands> cmds;
    bool kicked = false;
    for (std::size_t i = 0; i < 5; ++i) {
      const auto it = sent[i].find(t);
      if (it == sent[i].end()) continue;
      cmds.push_back({static_cast<PlayerId>(i), it->second});
      for (const auto& c : it->second) kicked |= std::holds_alternative<cmd::Kick>(c);
    }
    sim.step(cmds);
    const WorldState& s = sim.state();
    if (const auto st = stamina.find(t + 1); st != stamina.end()) {
      ++stamina_checks;
      if (std::fabs(s.players[0].stamina - st->second) <= 1e-4 * st->second + 0.5)
        ++stamina_ok;
      else if (std::getenv("KA_GT_DEBUG"))
        std::printf("t=%d sim=%g server=%g\n", t + 1, s.players[0].stamina, st->second);
    }
    auto near_anything = [&](Vec2 pos, double r) {
      for (const auto& [key, p] : g1.players)
        if (p.pos.dist(pos) < r) return true;
      return false;
    };
    if (!kicked && !near_anything(g1.ball, 1.2)) {
      ++ball_checks;
      const double tol = 0.05 * g.ball_vel.norm() * std::sqrt(2.0) + 2e-4;
      if (s.ball.pos.dist(g1.ball) <= tol) ++ball_ok;
    }
    for (std::size_t i = 0; i < s.players.size(); ++i) {
      const PlayerState& p = s.players[i];
      const auto it1 = g1.players.find({p.side == Side::kLeft ? 0 : 1, p.unum});
      const auto it0 = g.players.find({p.side == Side::kLeft ? 0 : 1, p.unum});
      if (it1 == g1.players.end() || it0 == g.players.end()) continue;
      bool crowded = g1.ball.dist(it1->second.pos) < 0.6;
      for (const auto& [key, q] : g1.players)
        if (&q != &it1->second && q.pos.dist(it1->second.pos) < 0.8) crowded = true;
      if (crowded) continue;
      ++player_checks;
      // Noise per axis up to player_rand * |v before decay|; dash directions use a body rounded to 1 degree.
      const double v_pre = (it1->second.pos - it0->second.pos).norm();
      const double tol = 0.1 * v_pre * std::sqrt(2.0) + 0.01 * v_pre + 2e-4;
      if (p.pos.dist(it1->second.pos) <= tol) ++player_ok;
      const auto c = sent[i].find(t);
      if (c != sent[i].end() && !c->second.empty() && std::holds_alternative<cmd::Turn>(c->second.front())) {
        ++turn_checks;
        const double moment = std::clamp(std::get<cmd::Turn>(c->second.front()).moment_deg, -180.0, 180.0);
        const double expected = moment / (1.0 + 5.0 * it0->second.vel.norm());
        const double got = rcss::protocol::normalize_deg(it1->second.body - it0->second.body);
        if (std::fabs(rcss::protocol::normalize_deg(got - expected)) <= 0.1 * std::fabs(expected) + 1.01) ++turn_ok;
      }
    }
  }
  std::printf("ground truth: stamina %d/%d, ball %d/%d, players %d/%d, turns %d/%d\n", stamina_ok, stamina_checks,
              ball_ok, ball_checks, player_ok, player_checks, turn_ok, turn_checks);
  EXPECT_GT(stamina_checks, 1000);
  EXPECT_GE(stamina_ok, stamina_checks * 99 / 100) << stamina_ok << "/" << stamina_checks;
  EXPECT_GT(ball_checks, 300);
  EXPECT_GT(player_checks, 3000);
  EXPECT_GT(turn_checks, 1000);
  EXPECT_GE(ball_ok, ball_checks * 99 / 100) << ball_ok << "/" << ball_checks;
  EXPECT_GE(player_ok, player_checks * 99 / 100) << player_ok << "/" << player_checks;
  EXPECT_GE(turn_ok, turn_checks * 99 / 100) << turn_ok << "/" << turn_checks;
}

}  // namespace
}  // namespace minisim
