// rcssserver's synchronous timer in virtual time: the order of steps, sense_bodies, visual ticks and thinks of a cycle.
#pragma once

#include <vector>

#include "rcss_client/protocol/params.hpp"

namespace minisim::server {

/// What the synchronous loop does at one of its 10 ms polls (rcssserver 15.0.1, src/synctimer.cpp).
enum class SynchEvent {
  kStep,         ///< the simulation step
  kSenseBody,    ///< sense_body to every player, then the says heard
  kVisualTick,   ///< a quarter of send_step: every player's see counter advances, a see goes out when it is due
  kSynchVisual,  ///< the see of v18+ players in synch_see mode (at synch_see_offset)
  kCoach,        ///< the trainer's and coaches' visual messages (every send_vi_step)
  kThink,        ///< (think) to every player, then the server waits for their (done)
};

/// Replays rcssserver's SyncTimer loop: virtual time advances by 10 ms per poll and wraps at the least common
/// multiple of the periods; events at one poll come in the loop's order. Because a cycle's think lies at
/// synch_offset and the visual ticks fall every 37.5 ms, some ticks come after the think, before the next step:
/// a player whose see counter fires there gets that see after it has answered (done).
class SynchSchedule {
 public:
  explicit SynchSchedule(const rcss::protocol::ServerParams& params);
  /// Appends the events after the last think up to and including the next one.
  void until_think(std::vector<SynchEvent>& out);
  /// Virtual ms within the loop's period (tests).
  int lcm_time_ms() const { return lcmt_; }
  /// The loop's period: lcm of the steps and offsets, ms.
  int lcm_step_ms() const { return lcm_step_; }

 private:
  int sim_step_, sense_body_step_, vi_step_, synch_offset_, synch_see_offset_, lcm_step_;
  double tick_ms_;
  int lcmt_ = 0;
  int c_simt_ = 1, c_sent_ = 1, c_sbt_ = 1, c_svt_ = 1, c_synch_ = 1, c_synch_see_ = 1;
  int q_simt_, q_sent_, q_sbt_, q_svt_;
  bool sent_synch_see_ = false;
};

/// A player's visual interval in quarter-send_step ticks, as rcssserver counts it: normal width 4, narrow 2,
/// wide 8, halved at low quality (never below 1).
int visual_interval_ticks(bool narrow, bool wide, bool low_quality);

}  // namespace minisim::server
