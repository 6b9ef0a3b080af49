// Decoder of a player's see: flags, goals, lines, the ball, players, and the (B) (P) (F) (G) close-behind forms.
// Sample: (see 0 ((f t 0) 3.6 -34 0 0) ((g r) 66.7 34) ((l t) 3.5 -89) ((b) 8.2 -12 0.1 0.3)
//          ((p "Keepers" 2) 9 -60 0 0 170 -170) ((p "Takers") 30 10) ((p) 60 2) ((P) 3 180))
#include <climits>

#include "rcss_client/protocol/decode_families.hpp"
#include "rcss_client/protocol/landmarks.hpp"

namespace rcss::protocol::detail {
namespace {

/// The numbers after an object's name and an optional t (tackling) or k (kicking) mark.
struct ObjectValues {
  double v[7] = {};
  int count = 0;
  char mark = 0;
};

Result read_values(const SDocument& doc, const SNode& obj, const SNode& name, ObjectValues& out) {
  for (const SNode* a = doc.next(name); a != nullptr; a = doc.next(*a)) {
    if (out.mark != 0) return error_at(doc, *a, ErrorKind::kBadValue, "values after the t/k mark");
    if (a->is_atom() && a->text.size() == 1 && (a->text[0] == 't' || a->text[0] == 'k')) {
      out.mark = a->text[0];
      continue;
    }
    if (out.count == 7) return error_at(doc, *a, ErrorKind::kBadValue, "too many values for a seen object");
    if (const auto v = to_double(*a)) {  // the common case without building a Result
      out.v[out.count++] = *v;
      continue;
    }
    if (auto e = read_double(doc, a, obj, "object value", out.v[out.count])) return e;
    ++out.count;
  }
  if (out.count == 0) return missing(doc, obj, "distance and direction");
  return std::nullopt;
}

/// Looks a flag or goal up by the words of its name list, tolerating unusual spacing.
std::optional<LandmarkId> landmark_of(const SDocument& doc, const SNode& name) {
  const std::string_view inner = name.text.substr(1, name.text.size() - 2);
  if (auto id = find_landmark(inner)) return id;
  char buf[8];
  std::size_t len = 0;
  for (const SNode* w = doc.first_child(name); w != nullptr; w = doc.next(*w)) {
    if (!w->is_atom()) return std::nullopt;
    const std::size_t need = w->text.size() + (len > 0 ? 1 : 0);
    if (len + need > sizeof buf) return std::nullopt;
    if (len > 0) buf[len++] = ' ';
    for (char c : w->text) buf[len++] = c;
  }
  return find_landmark(std::string_view(buf, len));
}

Result bad_arity(const SDocument& doc, const SNode& obj, std::string_view what) {
  return error_at(doc, obj, ErrorKind::kBadValue, "wrong number of values for a seen " + std::string(what));
}

Result add_landmark(const SDocument& doc, const SNode& obj, const SNode& name, bool behind, bool goal,
                    const ObjectValues& vals, See& out) {
  if (vals.mark != 0 || (vals.count != 1 && vals.count != 2 && vals.count != 4)) return bad_arity(doc, obj, "flag");
  SeenLandmark& l = out.landmarks.emplace_back();
  if (!behind) {
    const auto id = landmark_of(doc, name);
    if (!id) return error_at(doc, name, ErrorKind::kBadValue, "unknown flag or goal");
    l.id = id;
    goal = landmark(*id).is_goal;
  } else if (name.child_count != 1) {
    return error_at(doc, name, ErrorKind::kBadValue, "(F) and (G) take no name words");
  }
  l.is_goal = goal;
  l.dir_only = vals.count == 1;
  l.dist = l.dir_only ? 0.0 : vals.v[0];
  l.dir_deg = l.dir_only ? vals.v[0] : vals.v[1];
  if (vals.count == 4) {
    l.dist_chg = vals.v[2];
    l.dir_chg_deg = vals.v[3];
  }
  return std::nullopt;
}

Result add_line(const SDocument& doc, const SNode& obj, const SNode& name, const ObjectValues& vals, See& out) {
  if (vals.mark != 0 || vals.count > 2) return bad_arity(doc, obj, "line");
  const SNode* w = doc.child(name, 1);
  if (name.child_count != 2 || !w->is_atom() || w->text.size() != 1)
    return error_at(doc, name, ErrorKind::kBadValue, "unknown line");
  SeenLine::Which which{};
  switch (w->text[0]) {
    case 'l': which = SeenLine::Which::kLeft; break;
    case 'r': which = SeenLine::Which::kRight; break;
    case 't': which = SeenLine::Which::kTop; break;
    case 'b': which = SeenLine::Which::kBottom; break;
    default: return error_at(doc, name, ErrorKind::kBadValue, "unknown line");
  }
  SeenLine& l = out.lines.emplace_back();
  l.which = which;
  l.dir_only = vals.count == 1;
  l.dist = l.dir_only ? 0.0 : vals.v[0];
  l.dir_deg = l.dir_only ? vals.v[0] : vals.v[1];
  return std::nullopt;
}

Result add_ball(const SDocument& doc, const SNode& obj, const SNode& name, bool behind, const ObjectValues& vals,
                See& out) {
  if (vals.mark != 0 || name.child_count != 1 || (vals.count != 1 && vals.count != 2 && vals.count != 4))
    return bad_arity(doc, obj, "ball");
  if (out.ball) return error_at(doc, obj, ErrorKind::kBadValue, "a second ball");
  SeenBall& b = out.ball.emplace();
  b.behind = behind;
  b.dir_only = vals.count == 1;
  b.dist = b.dir_only ? 0.0 : vals.v[0];
  b.dir_deg = b.dir_only ? vals.v[0] : vals.v[1];
  if (vals.count == 4) {
    b.dist_chg = vals.v[2];
    b.dir_chg_deg = vals.v[3];
  }
  return std::nullopt;
}

Result add_player(const SDocument& doc, const SNode& obj, const SNode& name, bool behind, const ObjectValues& vals,
                  See& out) {
  const int n = vals.count;
  if (n == 5 || n > 7) return bad_arity(doc, obj, "player");
  SeenPlayer& p = out.players.emplace_back();
  p.behind = behind;
  const SNode* team = doc.child(name, 1);
  if (team != nullptr) {
    if (behind) return error_at(doc, name, ErrorKind::kBadValue, "(P) takes no team");
    if (!team->is_string()) return error_at(doc, *team, ErrorKind::kBadValue, "a team name must be quoted");
    p.team.assign(team->text);
    if (const SNode* unum = doc.next(*team)) {
      if (auto e = read_int_in(doc, unum, name, "uniform number", 1, 11, p.unum)) return e;
      if (const SNode* g = doc.next(*unum)) {
        if (!g->is_atom() || g->text != "goalie" || g->next != SNode::kNone)
          return error_at(doc, *g, ErrorKind::kBadValue, "expected goalie after the number");
        p.goalie = true;
      }
    }
  }
  p.dir_only = n == 1;
  p.dist = p.dir_only ? 0.0 : vals.v[0];
  p.dir_deg = p.dir_only ? vals.v[0] : vals.v[1];
  if (n == 3) p.point_dir_deg = vals.v[2];
  if (n >= 4) {
    p.dist_chg = vals.v[2];
    p.dir_chg_deg = vals.v[3];
  }
  if (n >= 6) {
    p.body_dir_deg = vals.v[4];
    p.head_dir_deg = vals.v[5];
  }
  if (n == 7) p.point_dir_deg = vals.v[6];
  p.tackling = vals.mark == 't';
  p.kicking = vals.mark == 'k';
  return std::nullopt;
}

/// Adds one seen object by the first word of its name.
Result add_object(const SDocument& doc, const SNode& obj, const SNode& name, const ObjectValues& vals, See& out) {
  const std::string_view kind = doc.first_child(name)->text;
  if (kind == "f") return add_landmark(doc, obj, name, false, false, vals, out);
  if (kind == "p") return add_player(doc, obj, name, false, vals, out);
  if (kind == "b") return add_ball(doc, obj, name, false, vals, out);
  if (kind == "l") return add_line(doc, obj, name, vals, out);
  if (kind == "g") return add_landmark(doc, obj, name, false, true, vals, out);
  if (kind == "P") return add_player(doc, obj, name, true, vals, out);
  if (kind == "B") return add_ball(doc, obj, name, true, vals, out);
  if (kind == "F") return add_landmark(doc, obj, name, true, false, vals, out);
  if (kind == "G") return add_landmark(doc, obj, name, true, true, vals, out);
  return error_at(doc, name, ErrorKind::kBadValue, "unknown object");
}

}  // namespace

Result decode_see(const SDocument& doc, const SNode& msg, See& out) {
  out.landmarks.clear();
  out.lines.clear();
  out.ball.reset();
  out.players.clear();
  const SNode* t = doc.child(msg, 1);
  if (auto e = read_int_in(doc, t, msg, "time", 0, INT_MAX, out.time)) return e;
  for (const SNode* obj = doc.next(*t); obj != nullptr; obj = doc.next(*obj)) {
    if (!obj->is_list()) return error_at(doc, *obj, ErrorKind::kBadValue, "expected ((name) values...)");
    const SNode* name = doc.first_child(*obj);
    if (name == nullptr || !name->is_list() || name->child_count == 0 || !doc.first_child(*name)->is_atom())
      return error_at(doc, *obj, ErrorKind::kBadValue, "expected an object name such as (b) or (f c)");
    ObjectValues vals;
    if (auto e = read_values(doc, *obj, *name, vals)) return e;
    if (auto r = add_object(doc, *obj, *name, vals, out)) return r;
  }
  return std::nullopt;
}

}  // namespace rcss::protocol::detail
