// The 10-character say message keepers exchange: the ball predicted for the next cycle, how fresh it is, and the
// speaker's position.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "rcss_client/protocol/geometry.hpp"
#include "rcss_client/protocol/messages.hpp"
#include "rcss_client/world/world_model.hpp"

namespace keepaway {

using rcss::protocol::Vec2;

/// What one player tells its teammates each cycle, predicted for the cycle in which they hear it.
struct SayInfo {
  Vec2 ball_pos;     ///< m, clamped to +-60 (x) and +-40 (y); resolution about 3 cm
  Vec2 ball_vel;     ///< m/cycle, clamped to +-3; resolution about 0.1
  Vec2 self_pos;     ///< m, the speaker's position; resolution about 0.25 m
  int ball_age = 0;  ///< cycles since the speaker last saw the ball, 0..30 (clamped; with the flag it fills one digit)
  bool kicked = false;  ///< the speaker kicked the ball in the cycle it spoke
};

inline constexpr std::size_t kSayLength = 10;  ///< characters of an encoded message
inline constexpr int kMaxSayBallAge = 30;

/// Encodes as 10 alphanumeric characters (safe unquoted in (say ...)): ball x, y (2 digits each), ball vx, vy
/// (1 each), the speaker's x and y together (3), and age * 2 + kicked (1), in base 62.
std::string encode_say(const SayInfo& info);
/// Decodes a message of encode_say; nullopt for anything else (wrong length or alphabet).
std::optional<SayInfo> decode_say(std::string_view text);
/// A teammate's (hear ...) of this codec as the world model takes it; nullopt for anything else.
std::optional<rcss::client::TeammateReport> teammate_report(const rcss::protocol::Hear& hear);

}  // namespace keepaway
