// The keepaway state variables: orderings by distance to K1, distances to the centre, pass-lane distances and angles.
#include "keepaway_agent/state_features.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace keepaway {

double angle_at_deg(Vec2 vertex, Vec2 a, Vec2 b) {
  const Vec2 ra = a - vertex, rb = b - vertex;
  if (ra.norm2() == 0.0 || rb.norm2() == 0.0) return 0.0;
  return rcss::protocol::angle_diff_deg(ra.dir_deg(), rb.dir_deg());
}

void compute_state_features(const StatePositions& pos, StateFeatures& out) {
  const int n = static_cast<int>(pos.keepers.size());
  const int t = static_cast<int>(pos.takers.size());
  if (n < 2) throw std::invalid_argument("keepaway state needs at least 2 keepers");
  if (t < 1) throw std::invalid_argument("keepaway state needs at least 1 taker");
  if (pos.k1 < 0 || pos.k1 >= n) throw std::invalid_argument("keepaway state: k1 index out of range");
  const Vec2 k1 = pos.keepers[static_cast<std::size_t>(pos.k1)];
  const Vec2 c = pos.center;

  out.keeper_order.resize(static_cast<std::size_t>(n));
  std::iota(out.keeper_order.begin(), out.keeper_order.end(), 0);
  std::swap(out.keeper_order[0], out.keeper_order[static_cast<std::size_t>(pos.k1)]);
  // Keep the others in input order before sorting, so ties resolve by input index.
  std::sort(out.keeper_order.begin() + 1, out.keeper_order.end());
  std::stable_sort(out.keeper_order.begin() + 1, out.keeper_order.end(), [&](int a, int b) {
    return k1.dist(pos.keepers[static_cast<std::size_t>(a)]) < k1.dist(pos.keepers[static_cast<std::size_t>(b)]);
  });
  out.taker_order.resize(static_cast<std::size_t>(t));
  std::iota(out.taker_order.begin(), out.taker_order.end(), 0);
  std::stable_sort(out.taker_order.begin(), out.taker_order.end(), [&](int a, int b) {
    return k1.dist(pos.takers[static_cast<std::size_t>(a)]) < k1.dist(pos.takers[static_cast<std::size_t>(b)]);
  });

  auto K = [&](int i) {
    return pos.keepers[static_cast<std::size_t>(out.keeper_order[static_cast<std::size_t>(i - 1)])];
  };
  auto T = [&](int j) {
    return pos.takers[static_cast<std::size_t>(out.taker_order[static_cast<std::size_t>(j - 1)])];
  };

  const FeatureLayout L{n, t};
  out.values.assign(static_cast<std::size_t>(L.size()), 0.0);
  auto at = [&](int idx) -> double& { return out.values[static_cast<std::size_t>(idx)]; };
  at(L.d_k1_center()) = k1.dist(c);
  for (int i = 2; i <= n; ++i) at(L.d_k1_k(i)) = k1.dist(K(i));
  for (int j = 1; j <= t; ++j) at(L.d_k1_t(j)) = k1.dist(T(j));
  for (int i = 2; i <= n; ++i) at(L.d_k_center(i)) = K(i).dist(c);
  for (int j = 1; j <= t; ++j) at(L.d_t_center(j)) = T(j).dist(c);
  for (int i = 2; i <= n; ++i) {
    double dmin = std::numeric_limits<double>::infinity();
    double amin = std::numeric_limits<double>::infinity();
    for (int j = 1; j <= t; ++j) {
      dmin = std::min(dmin, K(i).dist(T(j)));
      amin = std::min(amin, angle_at_deg(k1, K(i), T(j)));
    }
    at(L.min_dist_k_t(i)) = dmin;
    at(L.min_ang_k_t(i)) = amin;
  }
}

StateFeatures compute_state_features(const StatePositions& pos) {
  StateFeatures f;
  compute_state_features(pos, f);
  return f;
}

}  // namespace keepaway
