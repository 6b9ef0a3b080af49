// What a keepaway role reads from the world model: self, confident teammates and opponents, the region.
#pragma once

#include <vector>

#include "rcss_client/world/world_model.hpp"

namespace keepaway {

using rcss::client::WorldModel;
using rcss::protocol::Vec2;

/// A player position with its identity.
struct PlayerSpot {
  int unum = 0;
  Vec2 pos;
  double conf = 0.0;
};

/// The keepaway region (rcssserver centres it on the field origin).
struct Region {
  Vec2 center;
  double length_m = 20.0;  ///< keepaway_length
  double width_m = 20.0;   ///< keepaway_width
};

/// Region from the server's keepaway_length and keepaway_width.
Region region_from(const WorldModel& wm);

/// Teammates (self excluded) with confidence at least `min_conf`.
std::vector<PlayerSpot> confident_teammates(const WorldModel& wm, double min_conf);
/// Opponents with confidence at least `min_conf`.
std::vector<PlayerSpot> confident_opponents(const WorldModel& wm, double min_conf);
/// Just the positions.
std::vector<Vec2> positions(const std::vector<PlayerSpot>& spots);

/// The get-open point: the least congested of a 5 x 5 grid with a 15 % border whose pass cone from `pass_from` has
/// no opponent (lateral distance < 0.3 x distance along the line); the least congested overall when every cone is
/// blocked.
Vec2 get_open_point(const Region& region, Vec2 pass_from, const std::vector<Vec2>& others,
                    const std::vector<Vec2>& opponents);

/// True when an opponent lies in the cone from `from` to `to` (lateral distance < 0.3 x distance along the line).
bool pass_cone_blocked(Vec2 from, Vec2 to, const std::vector<Vec2>& opponents);

}  // namespace keepaway
