// Test helper: transcript replay through the world model against the trainer's see_global.
#include "tests/rcss_client/world/transcript_replay.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "rcss_client/protocol/decoder.hpp"
#include "rcss_client/protocol/sexpr.hpp"

namespace rcss::client::test {

using protocol::Vec2;

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const auto idx = static_cast<std::size_t>(std::clamp(p, 0.0, 1.0) * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(idx, v.size() - 1)];
}

static std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::map<int, protocol::SeeGlobal> load_trainer(const std::string& path) {
  std::map<int, protocol::SeeGlobal> out;
  protocol::MessageDecoder decoder;
  protocol::Message msg;
  for (const auto& line : read_lines(path)) {
    if (line.rfind("(see_global", 0) != 0) continue;
    if (decoder.decode(line, msg)) continue;
    const auto& g = std::get<protocol::SeeGlobal>(msg);
    if (g.time > 0) out[g.time] = g;
  }
  return out;
}

void apply_sent(WorldModel& wm, std::string_view commands) {
  protocol::SParser parser;
  protocol::SDocument doc;
  if (parser.parse(commands, doc)) return;
  for (const protocol::SNode* n = doc.first(); n; n = doc.next(*n)) {
    if (!n->is_list()) continue;
    const auto head = doc.head(*n);
    std::vector<double> args;
    const protocol::SNode* c = doc.first_child(*n);
    for (c = c ? doc.next(*c) : nullptr; c; c = doc.next(*c))
      if (auto v = protocol::to_double(*c)) args.push_back(*v);
    const auto arg = [&](std::size_t i) { return i < args.size() ? args[i] : 0.0; };
    if (head == "dash")
      wm.on_dash(arg(0), arg(1));
    else if (head == "turn")
      wm.on_turn(arg(0));
    else if (head == "turn_neck")
      wm.on_turn_neck(arg(0));
    else if (head == "kick")
      wm.on_kick(arg(0), arg(1));
    else if (head == "move")
      wm.on_move({arg(0), arg(1)});
  }
}

namespace {

const protocol::SeeGlobal::Player* find_truth(const protocol::SeeGlobal& g, Side side, int unum,
                                              const std::string& left_team_lower) {
  for (const auto& p : g.players) {
    std::string t = p.team;
    std::transform(t.begin(), t.end(), t.begin(), [](unsigned char ch) { return std::tolower(ch); });
    const Side s = t == left_team_lower ? Side::kLeft : Side::kRight;
    if (s == side && p.unum == unum) return &p;
  }
  return nullptr;
}

void compare(const WorldModel& wm, const std::map<int, protocol::SeeGlobal>& truth, const std::string& left_team,
             ReplayErrors& err) {
  ++err.thinks;
  const auto it = truth.find(wm.time());
  if (it == truth.end() || wm.self().side == Side::kNeutral) return;
  const auto& g = it->second;
  std::string left = left_team;
  std::transform(left.begin(), left.end(), left.begin(), [](unsigned char ch) { return std::tolower(ch); });
  const auto* me = find_truth(g, wm.self().side, wm.self().unum, left);
  if (!me) return;
  ++err.compared;
  err.self_pos.push_back(wm.self().pos.dist(me->pos));
  err.self_vel.push_back(wm.self().vel.dist(me->vel));
  err.self_body_deg.push_back(protocol::angle_diff_deg(wm.self().body_deg, me->body_deg));
  if (g.ball && wm.ball().known()) {
    err.ball_pos.push_back(wm.ball().pos.dist(g.ball->pos));
    err.ball_vel.push_back(wm.ball().vel.dist(g.ball->vel));
  }
  for (const Side side : {Side::kLeft, Side::kRight})
    for (int u = 1; u <= kMaxUnum; ++u) {
      const auto& p = wm.player(side, u);
      if (!p.known() || (side == wm.self().side && u == wm.self().unum)) continue;
      if (const auto* t = find_truth(g, side, u, left)) {
        err.others_pos.push_back(p.pos.dist(t->pos));
        err.others_vel.push_back(p.vel.dist(t->vel));
        if (p.conf >= 0.85) err.others_recent_pos.push_back(p.pos.dist(t->pos));
      }
    }
}

}  // namespace

ReplayErrors replay_split(const std::string& received, const std::string& sent, const std::string& team,
                          const std::map<int, protocol::SeeGlobal>& truth) {
  // Group the sent commands by (done): group i answers the i-th (think).
  std::vector<std::string> groups(1);
  for (const auto& line : read_lines(sent)) {
    const auto tab = line.find('\t');
    if (tab == std::string::npos || line.compare(0, tab, "-") == 0) continue;
    const std::string cmd = line.substr(tab + 1);
    if (cmd == "(done)")
      groups.emplace_back();
    else
      groups.back() += cmd;
  }
  WorldModel wm(team);
  protocol::MessageDecoder decoder;
  protocol::Message msg;
  ReplayErrors err;
  std::size_t think = 0;
  std::string left_team;
  for (const auto& line : read_lines(received)) {
    if (decoder.decode(line, msg)) {
      ++err.decode_errors;
      continue;
    }
    if (const auto* init = std::get_if<protocol::InitReply>(&msg))
      left_team = init->side == Side::kLeft ? team : std::string(team == "Keepers" ? "Takers" : "Keepers");
    if (std::holds_alternative<protocol::Think>(msg)) {
      compare(wm, truth, left_team, err);
      if (think < groups.size()) apply_sent(wm, groups[think]);
      ++think;
      continue;
    }
    wm.on_message(msg);
  }
  return err;
}

ReplayErrors replay_proxy(const std::string& proxy, const std::map<int, protocol::SeeGlobal>& truth) {
  std::unique_ptr<WorldModel> wm;
  protocol::MessageDecoder decoder;
  protocol::Message msg;
  ReplayErrors err;
  std::string team, left_team;
  for (const auto& line : read_lines(proxy)) {
    if (line.size() < 4) continue;
    const auto sp = line.find(' ', 2);
    if (sp == std::string::npos) continue;
    const std::string body = line.substr(sp + 1);
    if (line[0] == '>') {
      if (body.rfind("(init ", 0) == 0) {
        std::istringstream is(body.substr(6));
        is >> team;
        wm = std::make_unique<WorldModel>(team);
      } else if (wm) {
        apply_sent(*wm, body);
      }
      continue;
    }
    if (!wm) continue;
    if (decoder.decode(body, msg)) {
      ++err.decode_errors;
      continue;
    }
    if (const auto* init = std::get_if<protocol::InitReply>(&msg))
      left_team = init->side == Side::kLeft ? team : std::string(team == "keepers" ? "takers" : "keepers");
    if (std::holds_alternative<protocol::Think>(msg)) {
      compare(*wm, truth, left_team, err);
      continue;
    }
    wm->on_message(msg);
  }
  return err;
}

}  // namespace rcss::client::test
