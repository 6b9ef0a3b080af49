// Copies a game log show (ball, players' kinematics, stamina and counters) into a WorldState, for replays.
#include "minisim/core/show_state.hpp"

namespace minisim {

int set_state_from_show(WorldState& w, const rcss::protocol::GameLogShow& show) {
  w.time = show.time;
  w.ball.pos = show.ball_pos;
  w.ball.vel = show.ball_vel;
  w.ball.accel = {};
  int missing = 0;
  for (const rcss::protocol::GameLogPlayer& sp : show.players) {
    if (!sp.enabled()) continue;
    PlayerState* p = nullptr;
    for (PlayerState& q : w.players)
      if (q.side == sp.side && q.unum == sp.unum) p = &q;
    if (!p) {
      ++missing;
      continue;
    }
    p->type = sp.type;
    p->goalie = (sp.state & 0x8u) != 0;
    p->pos = sp.pos;
    p->vel = sp.vel;
    p->accel = {};
    p->body_deg = sp.body_deg;
    p->neck_deg = sp.neck_deg;
    p->stamina = sp.stamina;
    p->effort = sp.effort;
    p->recovery = sp.recovery;
    if (sp.stamina_capacity) p->capacity = *sp.stamina_capacity;
    p->view_quality = sp.view_high ? ViewQuality::kHigh : ViewQuality::kLow;
    // (c kick dash turn catch move turn_neck change_view say tackle pointto attentionto)
    const auto& c = sp.counts;
    auto at = [&](std::size_t i) { return i < c.size() ? c[i] : 0; };
    p->counts.kick = at(0);
    p->counts.dash = at(1);
    p->counts.turn = at(2);
    p->counts.catch_ = at(3);
    p->counts.move = at(4);
    p->counts.turn_neck = at(5);
    p->counts.change_view = at(6);
    p->counts.say = at(7);
    p->counts.tackle = at(8);
    p->counts.pointto = at(9);
    p->counts.attentionto = at(10);
    p->kicked = p->kick_fault = p->tackled = false;
    p->collided_ball = p->collided_player = p->collided_post = false;
  }
  return missing;
}

}  // namespace minisim
