// The 4n+2t-3 keepaway state variables (Stone, Sutton, Kuhlmann 2005) from plain player positions.
#pragma once

#include <span>
#include <vector>

#include "keepaway_agent/policy_file.hpp"
#include "rcss_client/protocol/geometry.hpp"

namespace keepaway {

using rcss::protocol::Vec2;

/// Positions the state is computed from (metres, field frame). keepers[k1] is the keeper with the ball.
struct StatePositions {
  std::vector<Vec2> keepers;  ///< every keeper, any order
  std::vector<Vec2> takers;   ///< every taker, any order
  Vec2 center;                ///< centre of the keepaway region
  int k1 = 0;                 ///< index in `keepers` of the keeper with the ball
};

/// The state vector and the player orderings it was built from.
struct StateFeatures {
  std::vector<double> values;     ///< 4n+2t-3 numbers, metres and degrees, order as in policies/FORMAT.md
  std::vector<int> keeper_order;  ///< keeper_order[i] = index in StatePositions::keepers of K(i+1); [0] = k1
  std::vector<int> taker_order;   ///< taker_order[j] = index in StatePositions::takers of T(j+1)
};

/// Angle at `vertex` between the rays to `a` and to `b`, degrees in [0, 180] (0 when a ray has no length).
double angle_at_deg(Vec2 vertex, Vec2 a, Vec2 b);

/// Computes the state variables; throws std::invalid_argument with fewer than 2 keepers, no taker or k1 out of range.
StateFeatures compute_state_features(const StatePositions& pos);
/// Same, reusing `out`'s storage (no allocation once it has grown: for the agent's cycle).
void compute_state_features(const StatePositions& pos, StateFeatures& out);

/// Index layout of the state vector for n keepers and t takers (all zero-based offsets into values).
struct FeatureLayout {
  int keepers = 3;
  int takers = 2;
  int size() const { return state_size(keepers, takers); }
  int d_k1_center() const { return 0; }
  /// d(K1, Ki), i in 2..n
  int d_k1_k(int i) const { return 1 + (i - 2); }
  /// d(K1, Tj), j in 1..t
  int d_k1_t(int j) const { return keepers + (j - 1); }
  /// d(Ki, C), i in 2..n
  int d_k_center(int i) const { return keepers + takers + (i - 2); }
  /// d(Tj, C), j in 1..t
  int d_t_center(int j) const { return 2 * keepers + takers - 1 + (j - 1); }
  /// min_j d(Ki, Tj), i in 2..n
  int min_dist_k_t(int i) const { return 2 * keepers + 2 * takers - 1 + (i - 2); }
  /// min_j ang(Ki, K1, Tj), i in 2..n
  int min_ang_k_t(int i) const { return 3 * keepers + 2 * takers - 2 + (i - 2); }
};

}  // namespace keepaway
