// Sensor records -> rcssserver text per protocol version: sense_body, see, hear, see_global, (think).
// Sample: (see 2 ((f c) 11.1 41 0 0) ((b) 2.7 39 0 0) ((p "Keepers" 2) 16.4 -9 -0.328 0.5 135 135) ((l r) 60.3 87))
#pragma once

#include <string>
#include <string_view>

#include "minisim/core/sensors.hpp"

namespace minisim::server {

/// Appends a number as rcssserver's ostreams print it (%g: 6 significant digits, "-0" kept).
void append_number(std::string& out, double value);

/// Appends (sense_body T ...) in the form of `version` (v12 no capacity; v14-v17 15.0.1's "(foul  (charged"; v18+
/// focus).
void encode_sense_body(const BodySensation& s, int version, std::string& out);
/// Appends (see T ...): landmarks, ball, players, lines in rcssserver's order.
void encode_see(const VisualSensation& s, int version, std::string& out);
/// Appends a player's (hear ...): (hear T referee MSG), (hear T self "m"), (hear T DIR our UNUM "m"), (hear T DIR opp
/// "m").
void encode_player_hear(const AuralSensation& s, std::string& out);
/// Appends a trainer's referee hear: (hear referee T MSG); an online coach's is the player form (hear T referee MSG).
void encode_trainer_referee_hear(int time, std::string_view message, std::string& out);
/// Appends a coach's hear of a player's say: (hear T (p "TEAM" UNUM) "MSG").
void encode_coach_hear_say(int time, std::string_view team, int unum, std::string_view message, std::string& out);
/// Appends (see_global T ...) or, with `head` "ok look", (ok look T ...) for the trainer and coaches.
void encode_see_global(const GlobalSensation& s, int version, std::string& out, std::string_view head = "see_global");

}  // namespace minisim::server
