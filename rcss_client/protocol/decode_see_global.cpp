// Decoder of the trainer's and online coach's see_global: exact positions and velocities of the ball and players.
// Sample: (see_global 1 ((g r) 52.5 0) ((g l) -52.5 0) ((b) -6 -6 0 0) ((p "Keepers" 1) 9.83 -7.82 0 0 0 0) ...)
#include <climits>

#include "rcss_client/protocol/decode_families.hpp"

namespace rcss::protocol::detail {
namespace {

Result read_values(const SDocument& doc, const SNode& obj, double* v, int max, int& count, char& mark) {
  count = 0;
  mark = 0;
  for (const SNode* a = doc.child(obj, 1); a != nullptr; a = doc.next(*a)) {
    if (mark != 0) return error_at(doc, *a, ErrorKind::kBadValue, "values after the t/k mark");
    if (a->is_atom() && a->text.size() == 1 && (a->text[0] == 't' || a->text[0] == 'k')) {
      mark = a->text[0];
      continue;
    }
    if (count == max) return error_at(doc, *a, ErrorKind::kBadValue, "too many values for a seen object");
    if (auto e = read_double(doc, a, obj, "object value", v[count])) return e;
    ++count;
  }
  return std::nullopt;
}

}  // namespace

Result decode_see_global(const SDocument& doc, const SNode& msg, SeeGlobal& out) {
  out.ball.reset();
  out.players.clear();
  const SNode* t = doc.child(msg, 1);
  if (auto e = read_int_in(doc, t, msg, "time", 0, INT_MAX, out.time)) return e;
  for (const SNode* obj = doc.next(*t); obj != nullptr; obj = doc.next(*obj)) {
    const SNode* name = obj->is_list() ? doc.first_child(*obj) : nullptr;
    if (name == nullptr || !name->is_list() || name->child_count == 0 || !doc.first_child(*name)->is_atom())
      return error_at(doc, *obj, ErrorKind::kBadValue, "expected ((name) values...)");
    double v[7];
    int n = 0;
    char mark = 0;
    if (auto e = read_values(doc, *obj, v, 7, n, mark)) return e;
    const std::string_view kind = doc.first_child(*name)->text;
    if (kind == "g" || kind == "f") {
      if (n != 2 || mark != 0) return error_at(doc, *obj, ErrorKind::kBadValue, "a goal or flag takes x y");
    } else if (kind == "b") {
      if (n != 4 || mark != 0 || name->child_count != 1)
        return error_at(doc, *obj, ErrorKind::kBadValue, "the ball takes x y vx vy");
      if (out.ball) return error_at(doc, *obj, ErrorKind::kBadValue, "a second ball");
      out.ball = SeeGlobal::Ball{{v[0], v[1]}, {v[2], v[3]}};
    } else if (kind == "p") {
      if (n != 6 && n != 7)
        return error_at(doc, *obj, ErrorKind::kBadValue, "a player takes x y vx vy body neck [point]");
      const SNode* team = doc.child(*name, 1);
      const SNode* unum = team != nullptr ? doc.next(*team) : nullptr;
      if (team == nullptr || !team->is_string())
        return error_at(doc, *name, ErrorKind::kBadValue, "expected a quoted team");
      SeeGlobal::Player& p = out.players.emplace_back();
      p.team.assign(team->text);
      if (auto e = read_int_in(doc, unum, *name, "uniform number", 1, 11, p.unum)) return e;
      if (const SNode* g = doc.next(*unum)) {
        if (!g->is_atom() || g->text != "goalie" || g->next != SNode::kNone)
          return error_at(doc, *g, ErrorKind::kBadValue, "expected goalie after the number");
        p.goalie = true;
      }
      p.pos = {v[0], v[1]};
      p.vel = {v[2], v[3]};
      p.body_deg = v[4];
      p.neck_deg = v[5];
      if (n == 7) p.point_dir_deg = v[6];
      p.tackling = mark == 't';
      p.kicking = mark == 'k';
    } else {
      return error_at(doc, *name, ErrorKind::kBadValue, "unknown object");
    }
  }
  return std::nullopt;
}

}  // namespace rcss::protocol::detail
