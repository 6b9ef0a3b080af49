// Decoders of the short replies: think, ok, error, warning and change_player_type.
// Sample: (think), (ok eye on), (error illegal_command_form), (warning message_not_null_terminated),
// (change_player_type 2 5),
//         (score 3000 1 0)
#include <climits>

#include "rcss_client/protocol/decode_families.hpp"

namespace rcss::protocol::detail {

Result decode_think(const SDocument& doc, const SNode& msg, Think&) { return expect_count(doc, msg, 1, "think"); }

Result decode_ok(const SDocument& doc, const SNode& msg, Ok& out) {
  std::string_view what;
  const SNode* w = doc.child(msg, 1);
  if (auto e = read_atom(doc, w, msg, "what the ok confirms", what)) return e;
  out.what.assign(what);
  const SNode* rest = doc.next(*w);
  if (rest != nullptr)
    out.rest.assign(rest_text(doc, *rest, msg));
  else
    out.rest.clear();
  return std::nullopt;
}

namespace {
Result decode_text_reply(const SDocument& doc, const SNode& msg, std::string& out, std::string_view what) {
  const SNode* first = doc.child(msg, 1);
  if (first == nullptr) return missing(doc, msg, what);
  if (first->is_string() && first->next == SNode::kNone)
    out.assign(first->text);
  else
    out.assign(rest_text(doc, *first, msg));
  return std::nullopt;
}
}  // namespace

Result decode_error_msg(const SDocument& doc, const SNode& msg, Error& out) {
  return decode_text_reply(doc, msg, out.what, "error name");
}

Result decode_warning(const SDocument& doc, const SNode& msg, Warning& out) {
  return decode_text_reply(doc, msg, out.what, "warning name");
}

Result decode_change_player_type(const SDocument& doc, const SNode& msg, ChangePlayerType& out) {
  if (msg.child_count > 3) return error_at(doc, *doc.child(msg, 3), ErrorKind::kBadValue, "too many values");
  const SNode* u = doc.child(msg, 1);
  if (auto e = read_int_in(doc, u, msg, "uniform number", 1, 11, out.unum)) return e;
  out.type.reset();
  if (const SNode* t = doc.next(*u)) {
    int type = 0;
    if (auto e = read_int_in(doc, t, msg, "player type", 0, 1000, type)) return e;
    out.type = type;
  }
  return std::nullopt;
}

Result decode_score(const SDocument& doc, const SNode& msg, Score& out) {
  if (auto e = expect_count(doc, msg, 4, "score")) return e;
  if (auto e = read_int_in(doc, doc.child(msg, 1), msg, "time", 0, INT_MAX, out.time)) return e;
  if (auto e = read_int_in(doc, doc.child(msg, 2), msg, "our score", 0, INT_MAX, out.ours)) return e;
  return read_int_in(doc, doc.child(msg, 3), msg, "their score", 0, INT_MAX, out.theirs);
}

}  // namespace rcss::protocol::detail
