// state_hash(): FNV-1a over every field of WorldState (doubles by bit pattern) for determinism tests.
#include <bit>
#include <cstring>

#include "minisim/core/simulation.hpp"

namespace minisim {
namespace {

struct Hasher {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 0x100000001b3ULL;
    }
  }
  void d(double v) {
    const auto bits = std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v);
    bytes(&bits, sizeof bits);
  }
  void i(long long v) { bytes(&v, sizeof v); }
  void v(Vec2 x) {
    d(x.x);
    d(x.y);
  }
};

}  // namespace

std::uint64_t Simulation::state_hash() const {
  Hasher h;
  const WorldState& w = state_;
  h.i(w.time);
  h.i(w.stopped);
  h.i(static_cast<int>(w.play_mode));
  h.i(w.score_left);
  h.i(w.score_right);
  h.v(w.ball.pos);
  h.v(w.ball.vel);
  h.v(w.ball.accel);
  for (const PlayerState& p : w.players) {
    h.i(static_cast<int>(p.side));
    h.i(p.unum);
    h.i(p.type);
    h.i(p.goalie);
    h.i(p.enabled);
    h.v(p.pos);
    h.v(p.vel);
    h.v(p.accel);
    h.d(p.body_deg);
    h.d(p.neck_deg);
    h.d(p.stamina);
    h.d(p.effort);
    h.d(p.recovery);
    h.d(p.capacity);
    h.i(static_cast<int>(p.view_width));
    h.i(static_cast<int>(p.view_quality));
    const CommandCounts& c = p.counts;
    for (int x : {c.kick, c.dash, c.turn, c.say, c.turn_neck, c.catch_, c.move, c.change_view, c.tackle, c.pointto,
                  c.attentionto, c.change_focus})
      h.i(x);
    h.i(p.pointing);
    h.v(p.point_target);
    h.i(p.arm_movable_until);
    h.i(p.arm_expires_at);
    h.i(static_cast<int>(p.focus_side));
    h.i(p.focus_unum);
    h.i(p.tackle_until);
    h.i(p.kicked);
    h.i(p.tackled);
    h.i(p.collided_ball);
    h.i(p.collided_player);
    h.i(p.vision_ms);
    h.i(p.sees_due);
    h.i(p.ear_on);
    h.i(p.synch_see);
  }
  const KeepawayState& k = w.keepaway;
  h.i(k.counted);
  h.i(k.keepers);
  h.i(k.takers);
  h.i(k.episode);
  h.i(k.episode_start);
  h.i(k.takeover_count);
  h.i(w.ball_stuck_cycles);
  h.v(w.ball_stuck_anchor);
  return h.h;
}

}  // namespace minisim
