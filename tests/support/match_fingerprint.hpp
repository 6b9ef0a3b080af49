// The fingerprint of an in-process match: an FNV-1a hash of the server state and of every agent's beliefs and
// counters after each turn, for determinism tests against committed values and speed_fingerprint.
#pragma once

#include <cstdint>
#include <string_view>

#include "trainer/inprocess/in_process_match.hpp"

namespace ka::test {

struct Fnv {
  std::uint64_t h = 1469598103934665603ULL;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ULL;
  }
  void d(double x) { bytes(&x, sizeof x); }
  void v(rcss::protocol::Vec2 p) {
    d(p.x);
    d(p.y);
  }
  void text(std::string_view s) { bytes(s.data(), s.size()); }
};

/// Adds the match's state after a turn: the server's state hash, then per agent its self, ball and player beliefs
/// and its counters.
inline void add_turn(Fnv& f, const trainer::inprocess::InProcessMatch& m) {
  const std::uint64_t s = m.server().simulation().state_hash();
  f.bytes(&s, sizeof s);
  for (int i = 0; i < m.player_count(); ++i) {
    const auto& w = m.player(i).client.world();
    f.v(w.self().pos);
    f.v(w.self().vel);
    f.d(w.self().body_deg);
    f.d(w.self().neck_deg);
    f.d(w.self().pos_conf);
    f.d(w.self().stamina);
    f.v(w.ball().pos);
    f.v(w.ball().vel);
    f.d(w.ball().pos_conf);
    f.d(w.ball().vel_conf);
    for (auto side : {rcss::protocol::Side::kLeft, rcss::protocol::Side::kRight}) {
      for (int u = 1; u <= 11; ++u) {
        const auto& p = w.player(side, u);
        f.v(p.pos);
        f.v(p.vel);
        f.d(p.conf);
        f.d(p.body_deg);
      }
    }
    const auto& cs = m.player(i).client.stats();
    const auto& as = m.player(i).agent.stats();
    for (long v : {cs.datagrams, cs.decode_errors, cs.server_errors, cs.decisions, as.episodes, as.episode_cycles,
                   as.heard_fused})
      f.bytes(&v, sizeof v);
  }
}

}  // namespace ka::test
