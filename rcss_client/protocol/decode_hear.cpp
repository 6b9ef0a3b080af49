// Decoder of hear in every form a player, trainer or online coach receives.
// Sample: (hear 12 referee training Keepaway 1), (hear 29 56 our 1 "hello"), (hear 2 113 opp "1EHAA"),
//         (hear 2 self "0y0"), (hear 5 online_coach_left "x"), (hear 0 (p "Keepers" 1) "hello"),
//         the trainer's (hear referee 136 training Keepaway 1)
#include <climits>

#include "rcss_client/protocol/decode_families.hpp"

namespace rcss::protocol::detail {
namespace {

/// The message part: one string's contents, or the verbatim text of the remaining elements.
Result read_message(const SDocument& doc, const SNode* first, const SNode& msg, std::string& out) {
  if (first == nullptr) return missing(doc, msg, "heard message");
  if (first->is_string() && first->next == SNode::kNone)
    out.assign(first->text);
  else
    out.assign(rest_text(doc, *first, msg));
  return std::nullopt;
}

}  // namespace

Result decode_hear(const SDocument& doc, const SNode& msg, Hear& out) {
  out.dir_deg.reset();
  out.unum = 0;
  out.team.clear();
  const SNode* a = doc.child(msg, 1);
  if (a == nullptr) return missing(doc, msg, "time");
  if (a->is_atom() && a->text == "referee") {  // the trainer's order: (hear referee T msg)
    out.sender = HearSender::kReferee;
    const SNode* t = doc.next(*a);
    if (auto e = read_int_in(doc, t, msg, "time", 0, INT_MAX, out.time)) return e;
    return read_message(doc, doc.next(*t), msg, out.message);
  }
  if (auto e = read_int_in(doc, a, msg, "time", 0, INT_MAX, out.time)) return e;
  const SNode* s = doc.next(*a);
  if (s == nullptr) return missing(doc, msg, "sender");
  if (s->is_list()) {  // a trainer or coach hearing a player: (p "TEAM" N)
    if (doc.head(*s) != "p") return error_at(doc, *s, ErrorKind::kBadValue, "expected (p \"TEAM\" N) as the speaker");
    out.sender = HearSender::kPlayer;
    const SNode* team = doc.child(*s, 1);
    if (team != nullptr) {
      if (!team->is_string()) return error_at(doc, *team, ErrorKind::kBadValue, "a team name must be quoted");
      out.team.assign(team->text);
      if (const SNode* u = doc.next(*team)) {
        if (auto e = read_int_in(doc, u, *s, "uniform number", 1, 11, out.unum)) return e;
        if (u->next != SNode::kNone) return error_at(doc, *doc.next(*u), ErrorKind::kBadValue, "unexpected value");
      }
    }
    return read_message(doc, doc.next(*s), msg, out.message);
  }
  if (!s->is_atom()) return error_at(doc, *s, ErrorKind::kBadValue, "expected the sender");
  const std::string_view who = s->text;
  if (who == "referee")
    out.sender = HearSender::kReferee;
  else if (who == "self")
    out.sender = HearSender::kSelf;
  else if (who == "online_coach_left")
    out.sender = HearSender::kOnlineCoachLeft;
  else if (who == "online_coach_right")
    out.sender = HearSender::kOnlineCoachRight;
  else if (who == "coach")
    out.sender = HearSender::kCoach;
  else {
    // A player: (hear T DIR our UNUM "msg"), (hear T DIR opp "msg"), or the old (hear T DIR "msg").
    double dir = 0.0;
    if (auto e = read_double(doc, s, msg, "speaker direction", dir)) return e;
    if (dir < -180.0 || dir > 180.0)
      return error_at(doc, *s, ErrorKind::kBadValue, "speaker direction outside [-180, 180]");
    out.dir_deg = dir;
    out.sender = HearSender::kPlayer;
    const SNode* m = doc.next(*s);
    if (m != nullptr && m->is_atom() && (m->text == "our" || m->text == "opp")) {
      out.sender = m->text == "our" ? HearSender::kTeammate : HearSender::kOpponent;
      const SNode* n = doc.next(*m);
      if (n != nullptr && n->is_atom()) {
        if (auto e = read_int_in(doc, n, msg, "uniform number", 1, 11, out.unum)) return e;
        m = doc.next(*n);
      } else {
        m = n;
      }
      return read_message(doc, m, msg, out.message);
    }
    return read_message(doc, m, msg, out.message);
  }
  return read_message(doc, doc.next(*s), msg, out.message);
}

}  // namespace rcss::protocol::detail
