// Reads players and the region off the world model; the keepers' get-open point.
#include "keepaway_agent/team_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace keepaway {

Region region_from(const WorldModel& wm) {
  Region r;
  r.length_m = wm.server_params().keepaway_length;
  r.width_m = wm.server_params().keepaway_width;
  return r;
}

namespace {

std::vector<PlayerSpot> confident(const std::vector<const rcss::client::PlayerState*>& players, double min_conf) {
  std::vector<PlayerSpot> out;
  for (const auto* p : players) {
    if (p->conf >= min_conf) out.push_back({p->unum, p->pos, p->conf});
  }
  return out;
}

}  // namespace

std::vector<PlayerSpot> confident_teammates(const WorldModel& wm, double min_conf) {
  auto out = confident(wm.teammates(), min_conf);
  std::erase_if(out, [&](const PlayerSpot& s) { return s.unum == wm.self().unum; });
  return out;
}

std::vector<PlayerSpot> confident_opponents(const WorldModel& wm, double min_conf) {
  return confident(wm.opponents(), min_conf);
}

std::vector<Vec2> positions(const std::vector<PlayerSpot>& spots) {
  std::vector<Vec2> out;
  out.reserve(spots.size());
  for (const auto& s : spots) out.push_back(s.pos);
  return out;
}

bool pass_cone_blocked(Vec2 from, Vec2 to, const std::vector<Vec2>& opponents) {
  const Vec2 d = to - from;
  const double len = d.norm();
  if (len < 1e-9) return false;
  const Vec2 u = d / len;
  for (const Vec2& o : opponents) {
    const Vec2 r = o - from;
    const double along = r.x * u.x + r.y * u.y;
    if (along <= 0.0 || along > len) continue;
    const double lateral = std::fabs(r.x * u.y - r.y * u.x);
    if (lateral < 0.3 * along) return true;
  }
  return false;
}

Vec2 get_open_point(const Region& region, Vec2 pass_from, const std::vector<Vec2>& others,
                    const std::vector<Vec2>& opponents) {
  constexpr double kBorder = 0.15;
  const double hx = region.length_m * (0.5 - kBorder), hy = region.width_m * (0.5 - kBorder);
  Vec2 best_open, best_any;
  double open_score = std::numeric_limits<double>::infinity(), any_score = open_score;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      const Vec2 p{region.center.x - hx + i * hx / 2.0, region.center.y - hy + j * hy / 2.0};
      double congestion = 0.0;
      for (const Vec2& o : others) congestion += 1.0 / std::max(p.dist(o), 0.1);
      if (congestion < any_score) {
        any_score = congestion;
        best_any = p;
      }
      if (congestion < open_score && !pass_cone_blocked(pass_from, p, opponents)) {
        open_score = congestion;
        best_open = p;
      }
    }
  }
  return open_score < std::numeric_limits<double>::infinity() ? best_open : best_any;
}

}  // namespace keepaway
