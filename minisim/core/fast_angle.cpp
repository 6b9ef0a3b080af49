// fast_atan2_deg: octant reduction, a table of atan at 16 centres on [0, 1] and a 5-term series around the centre.
#include "minisim/core/fast_angle.hpp"

namespace minisim {
namespace {

constexpr int kCentres = 16;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

struct AtanTable {
  std::array<double, kCentres> c{};
  std::array<double, kCentres> atan_c{};
  AtanTable() {
    for (int k = 0; k < kCentres; ++k) {
      c[k] = (k + 0.5) / kCentres;
      atan_c[k] = std::atan(c[k]);
    }
  }
};

const AtanTable& table() {
  static const AtanTable t;
  return t;
}

}  // namespace

double fast_atan2_deg(double y, double x) {
  if (x == 0.0 && y == 0.0) return 0.0;
  const double ax = std::fabs(x), ay = std::fabs(y);
  const bool swap = ay > ax;
  const double t = swap ? ax / ay : ay / ax;  // [0, 1]
  const AtanTable& tab = table();
  int k = static_cast<int>(t * kCentres);
  if (k >= kCentres) k = kCentres - 1;
  const double c = tab.c[k];
  const double u = (t - c) / (1.0 + t * c);  // |u| <= 1/32
  const double u2 = u * u;
  const double series = u * (1.0 + u2 * (-1.0 / 3 + u2 * (1.0 / 5 + u2 * (-1.0 / 7 + u2 * (1.0 / 9)))));
  double a = tab.atan_c[k] + series;  // atan(t) in [0, pi/4]
  if (swap) a = std::numbers::pi / 2 - a;
  if (x < 0.0) a = std::numbers::pi - a;
  if (y < 0.0) a = -a;
  return a * kDegPerRad;
}

}  // namespace minisim
