// Belief lines parsed and compared with a game log's shows: per player and overall error statistics, text and CSV.
// Sample: belief 100 r 1 self -7.18 -3.16 -75 ball -3.37 -6.39 1.00 players l1:7.23:7.96 r2:-6.71:-2.79 cmd (turn 180)
#include "keepaway_agent/belief_errors.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <tuple>

namespace keepaway {
namespace {

namespace proto = rcss::protocol;

/// Splits off the next space-separated token of `s`.
std::string_view next_token(std::string_view& s) {
  const auto b = s.find_first_not_of(' ');
  if (b == std::string_view::npos) {
    s = {};
    return {};
  }
  s.remove_prefix(b);
  const auto e = s.find(' ');
  const std::string_view t = s.substr(0, e);
  s.remove_prefix(e == std::string_view::npos ? s.size() : e);
  return t;
}

std::optional<double> number(std::string_view t) {
  double v = 0.0;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int> integer(std::string_view t) {
  int v = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) return std::nullopt;
  return v;
}

std::optional<Side> side_of(std::string_view t) {
  if (t == "l") return Side::kLeft;
  if (t == "r") return Side::kRight;
  return std::nullopt;
}

char side_char(Side s) { return s == Side::kRight ? 'r' : 'l'; }
int side_index(Side s) { return s == Side::kRight ? 1 : 0; }
std::string player_name(Side s, int unum) { return fmt::format("{}{}", side_char(s), unum); }

/// Where the belief starts: at the line's start or after a log prefix ending in "] ".
std::optional<std::size_t> belief_start(std::string_view line) {
  constexpr std::string_view kWord = "belief ";
  if (line.substr(0, kWord.size()) == kWord) return 0;
  const auto at = line.find("] belief ");
  if (at == std::string_view::npos) return std::nullopt;
  return at + 2;
}

}  // namespace

std::optional<std::string> parse_belief_line(std::string_view line, std::optional<BeliefLine>& out) {
  out.reset();
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  const auto start = belief_start(line);
  if (!start) return std::nullopt;
  std::string_view s = line.substr(*start);
  BeliefLine b;
  next_token(s);  // "belief"
  auto fail = [&](std::string_view what) {
    return std::optional<std::string>(fmt::format("malformed belief ({}) in '{}'", what, line.substr(*start, 60)));
  };
  const auto time = integer(next_token(s));
  const auto side = side_of(next_token(s));
  const auto unum = integer(next_token(s));
  if (!time || !side || !unum || *unum < 1 || *unum > 11) return fail("expected TIME l|r UNUM");
  b.time = *time;
  b.side = *side;
  b.unum = *unum;
  if (next_token(s) != "self") return fail("expected 'self'");
  const auto sx = number(next_token(s)), sy = number(next_token(s)), body = number(next_token(s));
  if (!sx || !sy || !body) return fail("expected self X Y BODY");
  b.self_pos = {*sx, *sy};
  b.self_body_deg = *body;
  if (next_token(s) != "ball") return fail("expected 'ball'");
  const auto bx = number(next_token(s)), by = number(next_token(s)), conf = number(next_token(s));
  if (!bx || !by || !conf) return fail("expected ball X Y CONF");
  b.ball_pos = {*bx, *by};
  b.ball_conf = *conf;
  if (next_token(s) != "players") return fail("expected 'players'");
  for (;;) {
    const std::string_view t = next_token(s);
    if (t.empty()) return fail("expected 'cmd'");
    if (t == "cmd") break;
    // [l|r]UNUM:X:Y
    const auto c1 = t.find(':');
    const auto c2 = c1 == std::string_view::npos ? c1 : t.find(':', c1 + 1);
    if (c2 == std::string_view::npos || c1 < 2) return fail("expected [l|r]UNUM:X:Y");
    BelievedPlayer p;
    const auto ps = side_of(t.substr(0, 1));
    const auto pu = integer(t.substr(1, c1 - 1));
    const auto px = number(t.substr(c1 + 1, c2 - c1 - 1));
    const auto py = number(t.substr(c2 + 1));
    if (!ps || !pu || *pu < 1 || *pu > 11 || !px || !py) return fail("expected [l|r]UNUM:X:Y");
    p.side = *ps;
    p.unum = *pu;
    p.pos = {*px, *py};
    b.players.push_back(p);
  }
  if (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  b.commands = std::string(s);
  out = std::move(b);
  return std::nullopt;
}

std::vector<BeliefLine> read_belief_log(std::istream& in, const std::string& name) {
  std::vector<BeliefLine> out;
  std::size_t number = 0;
  std::optional<BeliefLine> b;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (auto err = parse_belief_line(line, b)) throw std::runtime_error(fmt::format("{}:{}: {}", name, number, *err));
    if (b) out.push_back(std::move(*b));
  }
  if (in.bad()) throw std::runtime_error(fmt::format("{}: read error after line {}", name, number));
  return out;
}

BeliefLine belief_of(const rcss::client::WorldModel& wm, std::string commands) {
  BeliefLine b;
  b.time = wm.time();
  b.side = wm.self().side;
  b.unum = wm.self().unum;
  b.self_pos = wm.self().pos;
  b.self_body_deg = wm.self().body_deg;
  b.ball_pos = wm.ball().pos;
  b.ball_conf = wm.ball().pos_conf;
  for (const auto side : {Side::kLeft, Side::kRight})
    for (const auto* p : wm.known_players(side)) b.players.push_back({side, p->unum, p->pos});
  b.commands = std::move(commands);
  return b;
}

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const auto idx = static_cast<std::size_t>(std::lround(std::clamp(p, 0.0, 1.0) * static_cast<double>(v.size() - 1)));
  return v[std::min(idx, v.size() - 1)];
}

ErrorSummary summarize(const std::vector<double>& v) { return {v.size(), quantile(v, 0.5), quantile(v, 0.9)}; }

void BeliefErrors::add(const proto::GameLog& log, const std::vector<BeliefLine>& beliefs) {
  // The last decision of each (player, time): while the clock stands the show describes the latest state.
  std::map<std::tuple<int, int, int>, std::size_t> last;
  for (std::size_t i = 0; i < beliefs.size(); ++i)
    last[{side_index(beliefs[i].side), beliefs[i].unum, beliefs[i].time}] = i;
  for (std::size_t i = 0; i < beliefs.size(); ++i) {
    const BeliefLine& b = beliefs[i];
    auto& pe = players_[{side_index(b.side), b.unum}];
    pe.side = b.side;
    pe.unum = b.unum;
    ++pe.decisions;
    if (last[{side_index(b.side), b.unum, b.time}] != i) {
      ++pe.clock_stood;
      continue;
    }
    const proto::GameLogShow* show = log.show_at(b.time);
    const proto::GameLogPlayer* me = show ? show->player(b.side, b.unum) : nullptr;
    if (!me || !me->enabled()) {
      ++pe.no_show;
      continue;
    }
    ++pe.compared;
    const bool mirror = b.side == Side::kRight && right_frame_ == RightFrame::kMirrored;
    const auto frame = [&](Vec2 v) { return mirror ? -v : v; };
    auto sample = [&](const char* kind, std::string target, double e) {
      samples_.push_back({b.side, b.unum, b.time, kind, std::move(target), e});
    };
    const double self_e = frame(b.self_pos).dist(me->pos);
    pe.self_m.push_back(self_e);
    sample("self", {}, self_e);
    if (b.side == Side::kRight) {
      right_self_.push_back(self_e);
      right_self_other_frame_.push_back((mirror ? b.self_pos : -b.self_pos).dist(me->pos));
    }
    if (b.ball_conf > 0.0) {
      const double e = frame(b.ball_pos).dist(show->ball_pos);
      pe.ball_m.push_back(e);
      sample("ball", {}, e);
    } else {
      ++pe.ball_unknown;
    }
    for (const auto& p : b.players) {
      const proto::GameLogPlayer* t = show->player(p.side, p.unum);
      if (!t || !t->enabled()) {
        ++pe.others_absent;
        continue;
      }
      const double e = frame(p.pos).dist(t->pos);
      pe.others_m.push_back(e);
      sample("player", player_name(p.side, p.unum), e);
    }
  }
}

std::vector<double> BeliefErrors::overall(std::string_view kind) const {
  std::vector<double> out;
  for (const auto& [key, pe] : players_) {
    const auto& v = kind == "self" ? pe.self_m : kind == "ball" ? pe.ball_m : pe.others_m;
    out.insert(out.end(), v.begin(), v.end());
  }
  return out;
}

std::optional<std::pair<double, double>> BeliefErrors::right_self_medians() const {
  if (right_self_.empty()) return std::nullopt;
  return std::make_pair(quantile(right_self_, 0.5), quantile(right_self_other_frame_, 0.5));
}

std::string BeliefErrors::format_text() const {
  std::string out = fmt::format("{:<7}{:<8}{:>7}{:>11}{:>9}\n", "player", "kind", "count", "median_m", "p90_m");
  auto rows = [&](const std::string& who, const std::vector<double>& self, const std::vector<double>& ball,
                  const std::vector<double>& others) {
    for (const auto& [kind, v] :
         {std::pair<const char*, const std::vector<double>*>{"self", &self}, {"ball", &ball}, {"others", &others}}) {
      const auto s = summarize(*v);
      out += fmt::format("{:<7}{:<8}{:>7}{:>11.3f}{:>9.3f}\n", who, kind, s.count, s.median, s.p90);
    }
  };
  for (const auto& [key, pe] : players_) rows(player_name(pe.side, pe.unum), pe.self_m, pe.ball_m, pe.others_m);
  rows("all", overall("self"), overall("ball"), overall("others"));
  for (const auto& [key, pe] : players_)
    out += fmt::format(
        "{}: {} decisions, {} compared, {} while the clock stood, {} without a show, {} without a ball, "
        "{} believed players not on the field\n",
        player_name(pe.side, pe.unum), pe.decisions, pe.compared, pe.clock_stood, pe.no_show, pe.ball_unknown,
        pe.others_absent);
  return out;
}

void BeliefErrors::write_csv(std::ostream& out) const {
  out << "player,kind,count,median_m,p90_m\n";
  auto rows = [&](const std::string& who, const std::vector<double>& self, const std::vector<double>& ball,
                  const std::vector<double>& others) {
    for (const auto& [kind, v] :
         {std::pair<const char*, const std::vector<double>*>{"self", &self}, {"ball", &ball}, {"others", &others}}) {
      const auto s = summarize(*v);
      out << fmt::format("{},{},{},{:.4f},{:.4f}\n", who, kind, s.count, s.median, s.p90);
    }
  };
  for (const auto& [key, pe] : players_) rows(player_name(pe.side, pe.unum), pe.self_m, pe.ball_m, pe.others_m);
  rows("all", overall("self"), overall("ball"), overall("others"));
}

void BeliefErrors::write_samples_csv(std::ostream& out) const {
  out << "side,unum,time,kind,target,error_m\n";
  for (const auto& s : samples_)
    out << fmt::format("{},{},{},{},{},{:.4f}\n", side_char(s.side), s.unum, s.time, s.kind, s.target, s.error_m);
}

}  // namespace keepaway
