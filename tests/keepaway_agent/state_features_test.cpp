// Tests of the state variables on constructed 3v2 and 4v3 positions, every number checked by hand.
#include "keepaway_agent/state_features.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace keepaway {
namespace {

TEST(StateFeatures, ThirteenVariablesFor3v2) {
  // K1 = (2,0); A = (2,6) at 6 m is K2; B = (-6,0) at 8 m is K3. P = (2,-3) at 3 m is T1; Q = (6,3) at 5 m is T2.
  StatePositions pos;
  pos.keepers = {{-6, 0}, {2, 0}, {2, 6}};
  pos.k1 = 1;
  pos.takers = {{6, 3}, {2, -3}};
  pos.center = {0, 0};
  const StateFeatures f = compute_state_features(pos);
  ASSERT_EQ(f.values.size(), 13u);
  EXPECT_EQ(f.keeper_order, (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(f.taker_order, (std::vector<int>{1, 0}));
  const double ang_k2 = 90.0 - std::atan2(3.0, 4.0) * 180.0 / std::acos(-1.0);  // 53.13 degrees, to Q
  const std::vector<double> expected = {
      2, 6, 8, 3, 5, std::sqrt(40.0), 6, std::sqrt(13.0), std::sqrt(45.0), 5, std::sqrt(73.0), ang_k2, 90};
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(f.values[i], expected[i], 1e-9) << "variable " << i;
}

TEST(StateFeatures, NineteenVariablesFor4v3) {
  StatePositions pos;
  pos.keepers = {{0, 4}, {-5, 0}, {0, 0}, {3, 0}};
  pos.k1 = 2;
  pos.takers = {{-3, -3}, {1, 1}, {0, -2}};
  pos.center = {1, 0};
  const StateFeatures f = compute_state_features(pos);
  ASSERT_EQ(f.values.size(), 19u);
  EXPECT_EQ(f.keeper_order, (std::vector<int>{2, 3, 0, 1}));
  EXPECT_EQ(f.taker_order, (std::vector<int>{1, 2, 0}));
  const double s2 = std::sqrt(2.0), s18 = std::sqrt(18.0);
  const std::vector<double> expected = {1,
                                        3,
                                        4,
                                        5,  // d(K1,Ki)
                                        s2,
                                        2,
                                        s18,  // d(K1,Tj)
                                        2,
                                        std::sqrt(17.0),
                                        6,  // d(Ki,C)
                                        1,
                                        std::sqrt(5.0),
                                        5,  // d(Tj,C)
                                        std::sqrt(5.0),
                                        std::sqrt(10.0),
                                        std::sqrt(13.0),  // min d(Ki,Tj)
                                        45,
                                        45,
                                        45};  // min ang(Ki,K1,Tj)
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(f.values[i], expected[i], 1e-9) << "variable " << i;
  const FeatureLayout L{4, 3};
  EXPECT_EQ(L.d_t_center(1), 10);
  EXPECT_EQ(L.min_dist_k_t(2), 13);
  EXPECT_EQ(L.min_ang_k_t(4), 18);
}

TEST(StateFeatures, AngleAtVertexIsWithin0And180) {
  EXPECT_NEAR(angle_at_deg({0, 0}, {1, 0}, {-1, 0}), 180.0, 1e-12);
  EXPECT_NEAR(angle_at_deg({0, 0}, {1, 0}, {-1, -0.0001}), 179.9943, 1e-3);
  EXPECT_NEAR(angle_at_deg({1, 1}, {2, 1}, {1, 3}), 90.0, 1e-12);
  EXPECT_EQ(angle_at_deg({1, 1}, {1, 1}, {1, 3}), 0.0);
}

TEST(StateFeatures, ReusesBuffersAndRefusesBadInput) {
  StatePositions pos;
  pos.keepers = {{0, 0}, {1, 0}};
  pos.takers = {{0, 1}};
  StateFeatures f;
  compute_state_features(pos, f);
  EXPECT_EQ(f.values.size(), 7u);
  pos.k1 = 2;
  EXPECT_THROW(compute_state_features(pos, f), std::invalid_argument);
  pos.k1 = 0;
  pos.takers.clear();
  EXPECT_THROW(compute_state_features(pos, f), std::invalid_argument);
}

}  // namespace
}  // namespace keepaway
