// Decoder of sense_body for v12 (stamina S E), v13+ (capacity), v14+ (foul block), v19 (change_focus, focus_point).
// Sample: (sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) ...
//          (arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) (count 0))
//          (tackle (expires 0) (count 0)) (collision none) (foul  (charged 0) (card none)))
#include <climits>

#include "rcss_client/protocol/decode_families.hpp"

namespace rcss::protocol::detail {
namespace {

Result read_count(const SDocument& doc, const SNode& item, std::string_view what, int& out) {
  if (auto e = expect_count(doc, item, 2, what)) return e;
  return read_int_in(doc, doc.child(item, 1), item, what, 0, INT_MAX, out);
}

/// Visits the (name ...) sub-lists of `block`, calling f(name, list) for each; fails on non-list members.
template <typename F>
Result for_each_sub(const SDocument& doc, const SNode& block, F&& f) {
  for (const SNode* s = doc.child(block, 1); s != nullptr; s = doc.next(*s)) {
    if (!s->is_list() || doc.head(*s).empty())
      return error_at(doc, *s, ErrorKind::kBadValue, "expected a (name value) list");
    if (auto e = f(doc.head(*s), *s)) return e;
  }
  return std::nullopt;
}

Result decode_arm(const SDocument& doc, const SNode& item, SenseBody::Arm& arm) {
  return for_each_sub(doc, item, [&](std::string_view name, const SNode& s) -> Result {
    if (name == "movable") return read_count(doc, s, "arm movable", arm.movable);
    if (name == "expires") return read_count(doc, s, "arm expires", arm.expires);
    if (name == "count") return read_count(doc, s, "arm count", arm.count);
    if (name == "target") {
      if (auto e = expect_count(doc, s, 3, "arm target")) return e;
      if (auto e = read_double(doc, doc.child(s, 1), s, "arm target distance", arm.target_dist)) return e;
      return read_double(doc, doc.child(s, 2), s, "arm target direction", arm.target_dir_deg);
    }
    return std::nullopt;
  });
}

Result decode_focus(const SDocument& doc, const SNode& item, SenseBody::Focus& focus) {
  return for_each_sub(doc, item, [&](std::string_view name, const SNode& s) -> Result {
    if (name == "count") return read_count(doc, s, "focus count", focus.count);
    if (name == "target") {
      const SNode* a = doc.child(s, 1);
      if (a != nullptr && a->is_atom() && a->text == "none" && s.child_count == 2) {
        focus.side = Side::kNeutral;
        focus.unum = 0;
        return std::nullopt;
      }
      if (auto e = expect_count(doc, s, 3, "focus target")) return e;
      const auto side = a->is_atom() ? side_of(a->text) : std::nullopt;
      if (!side) return error_at(doc, *a, ErrorKind::kBadValue, "focus target side must be l, r or none");
      focus.side = *side;
      return read_int_in(doc, doc.child(s, 2), s, "focus target number", 1, 11, focus.unum);
    }
    return std::nullopt;
  });
}

Result decode_tackle(const SDocument& doc, const SNode& item, SenseBody::Tackle& tackle) {
  return for_each_sub(doc, item, [&](std::string_view name, const SNode& s) -> Result {
    if (name == "expires") return read_count(doc, s, "tackle expires", tackle.expires);
    if (name == "count") return read_count(doc, s, "tackle count", tackle.count);
    return std::nullopt;
  });
}

Result decode_collision(const SDocument& doc, const SNode& item, SenseBody& out) {
  out.collided_ball = out.collided_player = out.collided_post = false;
  if (item.child_count < 2) return missing(doc, item, "collision value");
  for (const SNode* c = doc.child(item, 1); c != nullptr; c = doc.next(*c)) {
    std::string_view what = c->is_list() ? doc.head(*c) : (c->is_atom() ? c->text : std::string_view{});
    if (c->is_list() && c->child_count != 1) what = {};
    if (what == "none" && item.child_count == 2) continue;
    if (what == "ball")
      out.collided_ball = true;
    else if (what == "player")
      out.collided_player = true;
    else if (what == "post")
      out.collided_post = true;
    else
      return error_at(doc, *c, ErrorKind::kBadValue, "collision must be none, ball, player or post");
  }
  return std::nullopt;
}

Result decode_foul(const SDocument& doc, const SNode& item, SenseBody::Foul& foul) {
  return for_each_sub(doc, item, [&](std::string_view name, const SNode& s) -> Result {
    if (name == "charged") return read_count(doc, s, "foul charged", foul.charged);
    if (name == "card") {
      if (auto e = expect_count(doc, s, 2, "card")) return e;
      const SNode* c = doc.child(s, 1);
      if (!c->is_atom() || (c->text != "none" && c->text != "yellow" && c->text != "red"))
        return error_at(doc, *c, ErrorKind::kBadValue, "card must be none, yellow or red");
      foul.card.assign(c->text);
    }
    return std::nullopt;
  });
}

Result decode_view_mode(const SDocument& doc, const SNode& item, SenseBody& out) {
  if (auto e = expect_count(doc, item, 3, "view_mode")) return e;
  const SNode* q = doc.child(item, 1);
  const SNode* w = doc.next(*q);
  if (q->is_atom() && q->text == "high")
    out.view_quality = ViewQuality::kHigh;
  else if (q->is_atom() && q->text == "low")
    out.view_quality = ViewQuality::kLow;
  else
    return error_at(doc, *q, ErrorKind::kBadValue, "view quality must be high or low");
  if (w->is_atom() && w->text == "narrow")
    out.view_width = ViewWidth::kNarrow;
  else if (w->is_atom() && w->text == "normal")
    out.view_width = ViewWidth::kNormal;
  else if (w->is_atom() && w->text == "wide")
    out.view_width = ViewWidth::kWide;
  else
    return error_at(doc, *w, ErrorKind::kBadValue, "view width must be narrow, normal or wide");
  return std::nullopt;
}

Result decode_stamina(const SDocument& doc, const SNode& item, SenseBody& out) {
  if (item.child_count < 3) return missing(doc, item, "stamina and effort");
  if (item.child_count > 4)
    return error_at(doc, *doc.child(item, 4), ErrorKind::kBadValue, "too many values in stamina");
  const SNode* s = doc.child(item, 1);
  if (auto e = read_double(doc, s, item, "stamina", out.stamina)) return e;
  if (auto e = read_double(doc, doc.next(*s), item, "effort", out.effort)) return e;
  out.stamina_capacity.reset();
  if (item.child_count == 4) {
    double capacity = 0.0;
    if (auto e = read_double(doc, doc.child(item, 3), item, "stamina capacity", capacity)) return e;
    out.stamina_capacity = capacity;
  }
  return std::nullopt;
}

Result decode_two(const SDocument& doc, const SNode& item, std::string_view what, double& a, double& b) {
  if (auto e = expect_count(doc, item, 3, what)) return e;
  if (auto e = read_double(doc, doc.child(item, 1), item, what, a)) return e;
  return read_double(doc, doc.child(item, 2), item, what, b);
}

}  // namespace

Result decode_sense_body(const SDocument& doc, const SNode& msg, SenseBody& out) {
  out = SenseBody{};
  if (auto e = read_int_in(doc, doc.child(msg, 1), msg, "time", 0, INT_MAX, out.time)) return e;
  enum : unsigned { kViewMode = 1, kStamina = 2, kSpeed = 4, kHeadAngle = 8 };
  unsigned seen = 0;
  for (const SNode* item = doc.child(msg, 2); item != nullptr; item = doc.next(*item)) {
    if (!item->is_list() || doc.head(*item).empty())
      return error_at(doc, *item, ErrorKind::kBadValue, "expected a (name values) list in sense_body");
    const std::string_view name = doc.head(*item);
    Result r;
    if (name == "view_mode") {
      seen |= kViewMode;
      r = decode_view_mode(doc, *item, out);
    } else if (name == "stamina") {
      seen |= kStamina;
      r = decode_stamina(doc, *item, out);
    } else if (name == "speed") {
      seen |= kSpeed;
      r = decode_two(doc, *item, "speed", out.speed_amount, out.speed_dir_deg);
    } else if (name == "head_angle") {
      seen |= kHeadAngle;
      r = expect_count(doc, *item, 2, "head_angle");
      if (!r) r = read_double(doc, doc.child(*item, 1), *item, "head_angle", out.head_angle_deg);
    } else if (name == "kick")
      r = read_count(doc, *item, "kick count", out.kick_count);
    else if (name == "dash")
      r = read_count(doc, *item, "dash count", out.dash_count);
    else if (name == "turn")
      r = read_count(doc, *item, "turn count", out.turn_count);
    else if (name == "say")
      r = read_count(doc, *item, "say count", out.say_count);
    else if (name == "turn_neck")
      r = read_count(doc, *item, "turn_neck count", out.turn_neck_count);
    else if (name == "catch")
      r = read_count(doc, *item, "catch count", out.catch_count);
    else if (name == "move")
      r = read_count(doc, *item, "move count", out.move_count);
    else if (name == "change_view")
      r = read_count(doc, *item, "change_view count", out.change_view_count);
    else if (name == "change_focus") {
      int n = 0;
      r = read_count(doc, *item, "change_focus count", n);
      out.change_focus_count = n;
    } else if (name == "arm")
      r = decode_arm(doc, *item, out.arm);
    else if (name == "focus")
      r = decode_focus(doc, *item, out.focus);
    else if (name == "tackle")
      r = decode_tackle(doc, *item, out.tackle);
    else if (name == "collision")
      r = decode_collision(doc, *item, out);
    else if (name == "foul")
      r = decode_foul(doc, *item, out.foul.emplace(SenseBody::Foul{}));
    else if (name == "focus_point") {
      auto& fp = out.focus_point.emplace(SenseBody::FocusPoint{});
      r = decode_two(doc, *item, "focus_point", fp.dist, fp.dir_deg);
    }
    // Other names: fields of a newer server, skipped.
    if (r) return r;
  }
  if ((seen & kViewMode) == 0) return missing(doc, msg, "(view_mode ...)");
  if ((seen & kStamina) == 0) return missing(doc, msg, "(stamina ...)");
  if ((seen & kSpeed) == 0) return missing(doc, msg, "(speed ...)");
  if ((seen & kHeadAngle) == 0) return missing(doc, msg, "(head_angle ...)");
  return std::nullopt;
}

}  // namespace rcss::protocol::detail
