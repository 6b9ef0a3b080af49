// What one picture of a keepaway match shows: the region, the players, the ball and its trail, and optionally one
// player's belief next to the truth. Built from game logs (scene_builder.hpp), painted by field_painter.hpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rcss_client/protocol/geometry.hpp"

namespace render {

using rcss::protocol::Vec2;

/// One player as the picture shows it.
struct ScenePlayer {
  bool keeper = true;  ///< left side (keepers) or right (takers)
  int unum = 0;
  Vec2 pos;  ///< m, field frame (y down)
  double body_deg = 0.0;
};

/// What a player believed at this cycle (drawn hollow, joined to the truth).
struct SceneBelief {
  bool keeper = true;
  int unum = 0;                      ///< whose belief
  std::optional<Vec2> ball;          ///< believed ball (none when unknown)
  std::vector<ScenePlayer> players;  ///< believed others (and self)
};

/// One picture.
struct Scene {
  int cycle = 0;
  double region_length_m = 20.0;  ///< the keepaway region, centred on the origin
  double region_width_m = 20.0;
  Vec2 ball;
  std::vector<Vec2> ball_trail;  ///< earlier ball positions of the episode, oldest first
  std::vector<ScenePlayer> players;
  std::optional<SceneBelief> belief;
  std::string caption;  ///< e.g. "episode 4  cycle 1234  (12.3 s)"
  std::string ended;    ///< set on an episode's last picture: "taken" or "out"
};

}  // namespace render
