// The field's fixed landmarks as rcssserver places them: 53 flags, 2 goals and 4 lines, in its field frame.
// Sample names as a see writes them: (f c), (f p l t), (f t r 10), (f l 0), (g l), (l t).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "rcss_client/protocol/geometry.hpp"

namespace rcss::protocol {

/// A landmark's identity: an index into landmarks(), the table of every flag and goal.
using LandmarkId = std::uint8_t;

inline constexpr double kPitchLength = 105.0;       ///< m, rcssserver PITCH_LENGTH
inline constexpr double kPitchWidth = 68.0;         ///< m, rcssserver PITCH_WIDTH
inline constexpr double kPitchMargin = 5.0;         ///< m, outer flags stand this far outside the lines
inline constexpr double kPenaltyAreaLength = 16.5;  ///< m, rcssserver PENALTY_AREA_LENGTH
inline constexpr double kPenaltyAreaWidth = 40.32;  ///< m, rcssserver PENALTY_AREA_WIDTH
inline constexpr double kGoalWidth = 14.02;         ///< m, rcssserver goal_width default

/// A flag or goal: its name as in a see without parentheses ("f t r 10", "g l") and its position in metres.
struct Landmark {
  std::string_view name;
  Vec2 pos;
  bool is_goal = false;
};

inline constexpr std::size_t kLandmarkCount = 55;  ///< 53 flags and 2 goals
inline constexpr std::size_t kFlagCount = 53;

/// Every flag and goal, flags first (ids 0-52), then (g l) = 53 and (g r) = 54.
std::span<const Landmark> landmarks();

/// The landmark of an id from landmarks(); id must be below kLandmarkCount.
const Landmark& landmark(LandmarkId id);

/// The id of a flag or goal from its name with single spaces ("f t r 10", "g l"), or nullopt.
std::optional<LandmarkId> find_landmark(std::string_view name);

inline constexpr LandmarkId kGoalLeft = 53;   ///< (g l) at (-52.5, 0)
inline constexpr LandmarkId kGoalRight = 54;  ///< (g r) at (52.5, 0)

/// A field boundary line: name ("l t"), its two end points (m). Order: l l, l r, l t, l b (as SeenLine::Which).
struct FieldLine {
  std::string_view name;
  Vec2 a, b;
  bool vertical = false;  ///< l l and l r run along y (x fixed)
};

/// The four boundary lines in the order left, right, top, bottom.
std::span<const FieldLine> field_lines();

/// Packs a name of at most 8 bytes into a key (first byte lowest); 0 when longer or empty. For fast lookups.
constexpr std::uint64_t landmark_key(std::string_view name) {
  if (name.empty() || name.size() > 8) return 0;
  std::uint64_t key = 0;
  for (std::size_t i = 0; i < name.size(); ++i)
    key |= static_cast<std::uint64_t>(static_cast<unsigned char>(name[i])) << (8 * i);
  return key;
}

/// The id of a landmark from its packed key (see landmark_key), or nullopt.
std::optional<LandmarkId> find_landmark_key(std::uint64_t key);

}  // namespace rcss::protocol
