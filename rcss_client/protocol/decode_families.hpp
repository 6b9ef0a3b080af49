// Internal: the per-family decoders MessageDecoder dispatches to, one .cpp file per family.
// Sample: decode_see(doc, (see 0 ((f c) 37 20)), see) fills See::landmarks.
#pragma once

#include "rcss_client/protocol/decode_util.hpp"

namespace rcss::protocol::detail {

/// (init l 1 before_kick_off), (reconnect l 1 play_on).
Result decode_init_reply(const SDocument& doc, const SNode& msg, InitReply& out);
/// (init ok), (init l ok).
Result decode_coach_init_ok(const SDocument& doc, const SNode& msg, CoachInitOk& out);
/// True when an (init ...) message is a coach's (init ok) / (init l ok).
bool is_coach_init_ok(const SDocument& doc, const SNode& msg);
/// (server_param (name value) ...).
Result decode_server_param(const SDocument& doc, const SNode& msg, ServerParamMsg& out);
/// (player_param (name value) ...).
Result decode_player_param(const SDocument& doc, const SNode& msg, PlayerParamMsg& out);
/// (player_type (id N) (name value) ...).
Result decode_player_type(const SDocument& doc, const SNode& msg, PlayerTypeMsg& out);
/// (sense_body T (view_mode high normal) (stamina S E C) ...).
Result decode_sense_body(const SDocument& doc, const SNode& msg, SenseBody& out);
/// (see T ((f c) 37 20) ((b) 5 0 0 0) ((p "K" 1) 3 4 0 0 10 20) ...).
Result decode_see(const SDocument& doc, const SNode& msg, See& out);
/// (hear T referee play_on), (hear T 30 our 2 "msg"), (hear referee T training Keepaway 1) ...
Result decode_hear(const SDocument& doc, const SNode& msg, Hear& out);
/// (see_global T ((g r) 52.5 0) ((b) x y vx vy) ((p "K" 1) x y vx vy body neck) ...).
Result decode_see_global(const SDocument& doc, const SNode& msg, SeeGlobal& out);
/// (think).
Result decode_think(const SDocument& doc, const SNode& msg, Think& out);
/// (ok eye on).
Result decode_ok(const SDocument& doc, const SNode& msg, Ok& out);
/// (error illegal_command_form).
Result decode_error_msg(const SDocument& doc, const SNode& msg, Error& out);
/// (warning message_not_null_terminated).
Result decode_warning(const SDocument& doc, const SNode& msg, Warning& out);
/// (change_player_type 3 5) or (change_player_type 3).
Result decode_change_player_type(const SDocument& doc, const SNode& msg, ChangePlayerType& out);
/// (score 3000 1 0).
Result decode_score(const SDocument& doc, const SNode& msg, Score& out);

}  // namespace rcss::protocol::detail
