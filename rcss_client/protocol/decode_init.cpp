// Decoders of the connection replies: a player's init / reconnect and a coach's (init ok).
// Sample: (init l 1 before_kick_off), (reconnect r 3 play_on), (init ok), (init l ok)
#include "rcss_client/protocol/decode_families.hpp"

namespace rcss::protocol::detail {

bool is_coach_init_ok(const SDocument& doc, const SNode& msg) {
  const SNode* last = doc.child(msg, msg.child_count - 1);
  return msg.child_count >= 2 && msg.child_count <= 3 && last->is_atom() && last->text == "ok";
}

Result decode_coach_init_ok(const SDocument& doc, const SNode& msg, CoachInitOk& out) {
  out.side = Side::kNeutral;
  if (msg.child_count == 3) {
    const SNode* s = doc.child(msg, 1);
    const auto side = s->is_atom() ? side_of(s->text) : std::nullopt;
    if (!side) return error_at(doc, *s, ErrorKind::kBadValue, "side must be l or r");
    out.side = *side;
  }
  return std::nullopt;
}

Result decode_init_reply(const SDocument& doc, const SNode& msg, InitReply& out) {
  out.reconnect = doc.head(msg) == "reconnect";
  if (auto e = expect_count(doc, msg, 4, doc.head(msg))) return e;
  const SNode* s = doc.child(msg, 1);
  const auto side = s->is_atom() ? side_of(s->text) : std::nullopt;
  if (!side) return error_at(doc, *s, ErrorKind::kBadValue, "side must be l or r");
  out.side = *side;
  const SNode* u = doc.next(*s);
  if (auto e = read_int_in(doc, u, msg, "uniform number", 1, 11, out.unum)) return e;
  std::string_view mode;
  if (auto e = read_atom(doc, doc.next(*u), msg, "play mode", mode)) return e;
  out.play_mode.assign(mode);
  return std::nullopt;
}

}  // namespace rcss::protocol::detail
