// Self-localisation: the head reading of the closest line, then a weighted Procrustes fit to the identified flags.
#include "rcss_client/world/localisation.hpp"

#include <array>
#include <cmath>

#include "rcss_client/protocol/landmarks.hpp"

namespace rcss::client {

using protocol::normalize_deg;
using protocol::SeenLine;
using protocol::Vec2;

namespace {

/// Direction (deg, field frame) of the outward normal of each line: left, right, top, bottom.
double line_normal_deg(SeenLine::Which which) {
  switch (which) {
    case SeenLine::Which::kLeft: return 180.0;
    case SeenLine::Which::kRight: return 0.0;
    case SeenLine::Which::kTop: return -90.0;
    case SeenLine::Which::kBottom: return 90.0;
  }
  return 0.0;
}

/// The per-landmark standard deviation of a position reading at distance d (m): quantisation of the distance
/// (quantize_step_l 0.01 in log space) and of the direction (1 degree).
double reading_sigma(double dist) { return 0.006 * dist + 0.01; }

/// Weight of the closest line's head reading (1 / variance in rad^2): directions are rounded to whole degrees.
constexpr double kLinePriorWeight = 1.0 / (0.005 * 0.005);
/// Weight of a predicted head direction when no line is seen (about 5 degrees of doubt).
constexpr double kHintPriorWeight = 1.0 / (0.09 * 0.09);

/// cos/sin of whole degrees from a table (the server rounds directions to whole degrees), else computed.
Vec2 unit_deg(double deg) {
  struct Table {
    std::array<Vec2, 721> v;
    Table() {
      for (int i = 0; i <= 720; ++i) v[i] = Vec2::polar_deg(1.0, i - 360.0);
    }
  };
  static const Table table;
  if (deg >= -360.0 && deg <= 360.0) {
    const int r = static_cast<int>(deg);
    const int index = r + 360;
    if (r == deg) return table.v[static_cast<std::size_t>(index)];
  }
  return Vec2::polar_deg(1.0, deg);
}

}  // namespace

double head_from_line(const SeenLine& line) {
  // The line's direction relative to the head is reported within (-90, 90]: the foot of the normal is at
  // dir - 90 (dir > 0) or dir + 90 (dir < 0) from the view direction.
  const double rel_normal = line.dir_deg < 0.0 ? line.dir_deg + 90.0 : line.dir_deg - 90.0;
  return normalize_deg(line_normal_deg(line.which) - rel_normal);
}

std::optional<Localisation> localise(const protocol::See& see, std::optional<double> head_hint_deg) {
  // Weighted 2-D Procrustes: find the head rotation h and position p minimising sum w_i |L_i - p - R(h) r_i|^2,
  // with r_i the reading in the head frame and L_i the landmark. The line (or the hint) enters as a prior on h.
  Localisation out;
  double prior_deg = 0.0, kappa = 0.0;
  if (!see.lines.empty()) {
    const SeenLine* closest = &see.lines.front();
    for (const auto& l : see.lines)
      if (l.dist < closest->dist) closest = &l;
    prior_deg = head_from_line(*closest);
    kappa = kLinePriorWeight;
    out.head_from_line = true;
  } else if (head_hint_deg) {
    prior_deg = *head_hint_deg;
    kappa = kHintPriorWeight;
  }

  const auto& table = protocol::landmarks();
  double W = 0.0;
  Vec2 lsum, rsum;
  int used = 0;
  for (const auto& lm : see.landmarks) {
    if (!lm.id || *lm.id >= table.size()) continue;
    const double s = reading_sigma(lm.dist);
    const double w = 1.0 / (s * s);
    W += w;
    lsum += table[*lm.id].pos * w;
    rsum += unit_deg(lm.dir_deg) * (lm.dist * w);
    ++used;
  }
  if (used == 0 || (used == 1 && kappa == 0.0)) return std::nullopt;
  const Vec2 lbar = lsum / W, rbar = rsum / W;
  double A = 0.0, B = 0.0;
  if (used > 1) {
    for (const auto& lm : see.landmarks) {
      if (!lm.id || *lm.id >= table.size()) continue;
      const double s = reading_sigma(lm.dist);
      const double w = 1.0 / (s * s);
      const Vec2 l = table[*lm.id].pos - lbar;
      const Vec2 r = unit_deg(lm.dir_deg) * lm.dist - rbar;
      A += w * (r.x * l.x + r.y * l.y);
      B += w * (r.x * l.y - r.y * l.x);
    }
  }
  const double pr = prior_deg * protocol::kRadPerDeg;
  A += kappa * std::cos(pr);
  B += kappa * std::sin(pr);
  const double h = std::atan2(B, A);
  const double c = std::cos(h), sn = std::sin(h);
  const Vec2 rot_rbar{rbar.x * c - rbar.y * sn, rbar.x * sn + rbar.y * c};
  out.pos = lbar - rot_rbar;
  out.head_deg = normalize_deg(h * protocol::kDegPerRad);
  const double head_var = 1.0 / std::max(std::hypot(A, B), 1e-9);  // rad^2
  out.pos_var = 1.0 / W + rbar.norm2() * head_var;
  out.landmarks_used = used;
  return out;
}

}  // namespace rcss::client
