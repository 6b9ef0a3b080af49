// A player's see and sense_body as the decoder would read them from minisim's text (rcss::protocol records, every
// number as its "%g" text reads back), for in-process receivers that skip the text; encoders.hpp writes the text
// itself.
#pragma once

#include "minisim/core/sensors.hpp"
#include "rcss_client/protocol/messages.hpp"

namespace minisim::server {

/// Fills `out` with what decoding encode_see(s, version) gives; false (out unspecified) where that text would not
/// decode (a player with five values), so the caller sends the text instead.
bool decoded_see(const VisualSensation& s, int version, rcss::protocol::See& out);

/// Fills `out` with what decoding encode_sense_body(s, version) gives.
void decoded_sense_body(const BodySensation& s, int version, rcss::protocol::SenseBody& out);

}  // namespace minisim::server
