// Helpers of the world-model tests: a keeper's model after (init), and a see of the landmarks around a position.
#pragma once

#include <cmath>

#include "rcss_client/protocol/landmarks.hpp"
#include "rcss_client/world/world_model.hpp"

namespace rcss::client::test {

/// The model of keeper 1 (left side, team "Keepers") just after the server's (init) reply.
inline WorldModel keeper_model() {
  WorldModel wm("Keepers");
  protocol::InitReply init;
  init.side = protocol::Side::kLeft;
  init.unum = 1;
  wm.on_init(init);
  return wm;
}

/// A see of every landmark within `range` m of a player at `pos` with head `head_deg`, 360-degree vision,
/// distances rounded to 0.1 m and directions to 1 degree, as the server quantises them.
inline protocol::See landmarks_seen_from(protocol::Vec2 pos, double head_deg, double range = 60.0) {
  protocol::See see;
  const auto table = protocol::landmarks();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const protocol::Vec2 rel = table[i].pos - pos;
    if (rel.norm() > range) continue;
    protocol::SeenLandmark lm;
    lm.id = static_cast<protocol::LandmarkId>(i);
    lm.dist = std::round(rel.norm() * 10.0) / 10.0;
    lm.dir_deg = std::round(protocol::normalize_deg(rel.dir_deg() - head_deg));
    see.landmarks.push_back(lm);
  }
  return see;
}

}  // namespace rcss::client::test
