// The landmark table against the real server: flag distances and directions keeper 1 saw match the table positions
// and the trainer's exact see_global of the same cycles (rcssserver 15.0.1 ground-truth run).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "rcss_client/protocol/decoder.hpp"
#include "rcss_client/protocol/landmarks.hpp"

namespace rcss::protocol {
namespace {

struct Pose {
  Vec2 pos;
  double head_deg = 0.0;  // body + neck, field frame
};

std::map<int, Pose> keeper1_poses(const std::string& path) {
  std::ifstream in(path);
  MessageDecoder d;
  Message m;
  std::map<int, Pose> out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.starts_with("(see_global") || d.decode(line, m)) continue;
    const auto& g = std::get<SeeGlobal>(m);
    for (const auto& p : g.players)
      if (p.team == "Keepers" && p.unum == 1) out[g.time] = Pose{p.pos, p.body_deg + p.neck_deg};
  }
  return out;
}

TEST(LandmarksTruth, SeenFlagsMatchTablePositions) {
  const std::string dir = std::string(KA_TEST_DATA_DIR) + "/transcripts/rcssserver15/ground_truth/";
  const auto poses = keeper1_poses(dir + "gt_v15_trainer.txt");
  ASSERT_GT(poses.size(), 1000u);
  std::ifstream in(dir + "gt_v15_keeper1.txt");
  MessageDecoder d;
  Message m;
  std::string line;
  int checked = 0;
  double worst_dist = 0.0, worst_dir = 0.0;
  std::map<int, int> seen_ids;
  while (std::getline(in, line)) {
    if (!line.starts_with("(see ")) continue;
    ASSERT_FALSE(d.decode(line, m).has_value());
    const auto& see = std::get<See>(m);
    const auto pose = poses.find(see.time);
    if (pose == poses.end()) continue;
    for (const auto& l : see.landmarks) {
      if (!l.id || l.dir_only) continue;
      const Vec2 rel = landmark(*l.id).pos - pose->second.pos;
      const double true_dist = rel.norm();
      const double true_dir = normalize_deg(rel.dir_deg() - pose->second.head_deg);
      // Landmark distances are quantised in log space (quantize_step_l 0.01) then to 0.1 m; directions to 1 degree.
      const double dist_err = std::fabs(l.dist - true_dist);
      const double dir_err = angle_diff_deg(l.dir_deg, true_dir);
      EXPECT_LE(dist_err, 0.006 * true_dist + 0.06) << landmark(*l.id).name << " at cycle " << see.time;
      EXPECT_LE(dir_err, 1.0) << landmark(*l.id).name << " at cycle " << see.time;
      worst_dist = std::max(worst_dist, dist_err / (true_dist + 1e-9));
      worst_dir = std::max(worst_dir, dir_err);
      ++seen_ids[*l.id];
      ++checked;
    }
  }
  std::cout << "  checked " << checked << " flag sightings of " << seen_ids.size() << " landmarks; worst relative "
            << "distance error " << worst_dist << ", worst direction error " << worst_dir << " deg\n";
  EXPECT_GT(checked, 5000);
  EXPECT_GE(seen_ids.size(), 50u);
}

}  // namespace
}  // namespace rcss::protocol
