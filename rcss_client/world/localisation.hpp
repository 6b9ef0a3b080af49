// Self-localisation from one see: a weighted 2-D Procrustes fit of head direction and position to every identified
// flag and goal, with the closest line's head reading (or a predicted head) as a prior on the direction.
#pragma once

#include <optional>

#include "rcss_client/protocol/geometry.hpp"
#include "rcss_client/protocol/messages.hpp"

namespace rcss::client {

/// The result of localising from one see.
struct Localisation {
  protocol::Vec2 pos;           ///< m, field frame
  double head_deg = 0.0;        ///< head (view) direction, field frame
  double pos_var = 0.0;         ///< estimated variance of each coordinate, m^2
  int landmarks_used = 0;       ///< identified flags and goals that went into the position
  bool head_from_line = false;  ///< false when no line was seen and the head hint was used
};

/// The absolute head direction implied by one seen line (deg), for a player inside the field.
double head_from_line(const protocol::SeenLine& line);

/// Localises from `see`. `head_hint_deg` (the predicted head direction) is used when no line is seen.
/// nullopt when no identified landmark is seen (or neither a line nor a hint gives the head direction).
std::optional<Localisation> localise(const protocol::See& see, std::optional<double> head_hint_deg);

}  // namespace rcss::client
