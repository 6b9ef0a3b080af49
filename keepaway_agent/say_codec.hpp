// The 10-character say message keepers exchange: ball position and velocity and the speaker's position.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "rcss_client/protocol/geometry.hpp"

namespace keepaway {

using rcss::protocol::Vec2;

/// What one player tells its teammates each cycle.
struct SayInfo {
  Vec2 ball_pos;  ///< m, clamped to +-60 (x) and +-40 (y); resolution about 3 cm
  Vec2 ball_vel;  ///< m/cycle, clamped to +-3; resolution about 0.1
  Vec2 self_pos;  ///< m, the speaker's position
};

inline constexpr std::size_t kSayLength = 10;  ///< characters of an encoded message

/// Encodes as 10 alphanumeric characters (safe unquoted in (say ...)).
std::string encode_say(const SayInfo& info);
/// Decodes a message of encode_say; nullopt for anything else (wrong length or alphabet).
std::optional<SayInfo> decode_say(std::string_view text);

}  // namespace keepaway
