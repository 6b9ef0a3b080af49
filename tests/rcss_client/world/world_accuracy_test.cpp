// World-model accuracy on real rcssserver 15.0.1 games: keeper 1 / taker 1 replayed against the trainer's see_global.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/rcss_client/world/transcript_replay.hpp"

namespace rcss::client::test {
namespace {

const std::string kGt = std::string(KA_TEST_DATA_DIR) + "/transcripts/rcssserver15/ground_truth/";
const std::string kUt = std::string(KA_TEST_DATA_DIR) + "/transcripts/rcssserver15/ground_truth_ut/";

void report(const char* name, const ReplayErrors& e) {
  auto line = [&](const char* what, const std::vector<double>& v) {
    std::printf("%-22s %-12s n=%5zu median=%.3f p90=%.3f\n", name, what, v.size(), quantile(v, 0.5), quantile(v, 0.9));
  };
  line("self_pos_m", e.self_pos);
  line("self_vel_m/c", e.self_vel);
  line("self_body_deg", e.self_body_deg);
  line("ball_pos_m", e.ball_pos);
  line("ball_vel_m/c", e.ball_vel);
  line("others_pos_m", e.others_pos);
  line("others_vel_m/c", e.others_vel);
  line("others_recent_pos_m", e.others_recent_pos);
}

// Bounds about 1.5-2x the measured figures: a broken localiser (a wrong head sign, flags ignored, no prediction
// between sees) gives errors of metres and fails them.
struct Bounds {
  double self_median, self_p90, body_p90_deg, ball_p90, recent_p90;
};

void check(const ReplayErrors& e, const Bounds& b) {
  EXPECT_EQ(e.decode_errors, 0);
  ASSERT_GT(e.compared, 1400);
  EXPECT_LT(quantile(e.self_pos, 0.5), b.self_median);
  EXPECT_LT(quantile(e.self_pos, 0.9), b.self_p90);
  EXPECT_LT(quantile(e.self_body_deg, 0.5), 1.0);
  EXPECT_LT(quantile(e.self_body_deg, 0.9), b.body_p90_deg);
  EXPECT_LT(quantile(e.self_vel, 0.9), 0.02);
  EXPECT_LT(quantile(e.ball_pos, 0.5), b.ball_p90 / 3.0);
  EXPECT_LT(quantile(e.ball_pos, 0.9), b.ball_p90);
  EXPECT_LT(quantile(e.ball_vel, 0.5), 0.1);
  EXPECT_LT(quantile(e.others_recent_pos, 0.5), b.recent_p90 / 2.0);
  EXPECT_LT(quantile(e.others_recent_pos, 0.9), b.recent_p90);
}

// 90-degree vision (two sees in three cycles): turns between sees carry rcssserver's turn noise.
constexpr Bounds kNarrow{0.08, 0.2, 6.0, 0.8, 2.0};
// The classic set-up: 360-degree vision.
constexpr Bounds kWide{0.05, 0.1, 2.5, 1.2, 1.2};

TEST(ClientWorldAccuracy, V15Keeper1) {
  const auto truth = load_trainer(kGt + "gt_v15_trainer.txt");
  const auto e = replay_split(kGt + "gt_v15_keeper1.txt", kGt + "gt_v15_keeper1_sent.txt", "Keepers", truth);
  report("v15_keeper1", e);
  check(e, kNarrow);
}

TEST(ClientWorldAccuracy, V15Taker1) {
  const auto truth = load_trainer(kGt + "gt_v15_trainer.txt");
  const auto e = replay_split(kGt + "gt_v15_taker1.txt", kGt + "gt_v15_taker1_sent.txt", "Takers", truth);
  report("v15_taker1", e);
  check(e, kNarrow);
}

TEST(ClientWorldAccuracy, V12Keeper1) {
  const auto truth = load_trainer(kGt + "gt_v12_trainer.txt");
  const auto e = replay_split(kGt + "gt_v12_keeper1.txt", kGt + "gt_v12_keeper1_sent.txt", "Keepers", truth);
  report("v12_keeper1", e);
  check(e, kNarrow);
}

TEST(ClientWorldAccuracy, UtKeeper1Proxy) {
  const auto truth = load_trainer(kUt + "ut_trainer.txt");
  const auto e = replay_proxy(kUt + "ut_keeper1_proxy.txt", truth);
  report("ut_keeper1", e);
  check(e, kWide);
}

}  // namespace
}  // namespace rcss::client::test
