// SynchSchedule: rcssserver 15.0.1's synchronous loop (src/synctimer.cpp) replayed in virtual time.
#include "minisim/server/synch_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace minisim::server {
namespace {
constexpr int kPollMs = 10;  // rcssserver's TIMEDELTA
}

SynchSchedule::SynchSchedule(const rcss::protocol::ServerParams& p)
    : sim_step_(std::max(1, p.simulator_step * p.slow_down_factor)),
      sense_body_step_(std::max(1, p.sense_body_step * p.slow_down_factor)),
      vi_step_(std::max(1, p.send_vi_step * p.slow_down_factor)),
      synch_offset_(p.synch_offset * p.slow_down_factor),
      synch_see_offset_(p.synch_see_offset * p.slow_down_factor) {
  const int send_step = std::max(1, p.send_step * p.slow_down_factor);
  const int recv_step = std::max(1, p.recv_step);
  int l = std::lcm(sim_step_, send_step);
  l = std::lcm(l, recv_step);
  l = std::lcm(l, sense_body_step_);
  l = std::lcm(l, vi_step_);
  l = std::lcm(l, std::max(synch_see_offset_, 1));
  l = std::lcm(l, std::max(synch_offset_, 1));
  lcm_step_ = l;
  tick_ms_ = send_step * 0.25;
  q_simt_ = lcm_step_ / sim_step_;
  q_sent_ = lcm_step_ / send_step * 4;
  q_sbt_ = lcm_step_ / sense_body_step_;
  q_svt_ = lcm_step_ / vi_step_;
}

void SynchSchedule::until_think(std::vector<SynchEvent>& out) {
  // A guard against parameters that would never reach a think (cannot happen with lcmt wrapping, but cheap).
  for (int polls = 0; polls <= lcm_step_ / kPollMs + 1; ++polls) {
    lcmt_ += kPollMs;
    bool think = false;
    if (lcmt_ >= sim_step_ * c_simt_) {
      out.push_back(SynchEvent::kStep);
      c_simt_ = q_simt_ <= c_simt_ ? 1 : c_simt_ + 1;
      sent_synch_see_ = false;
    }
    if (lcmt_ >= sense_body_step_ * c_sbt_) {
      out.push_back(SynchEvent::kSenseBody);
      c_sbt_ = lcmt_ / sense_body_step_;
      c_sbt_ = q_sbt_ <= c_sbt_ ? 1 : c_sbt_ + 1;
    }
    if (lcmt_ >= tick_ms_ * c_sent_) {
      out.push_back(SynchEvent::kVisualTick);
      c_sent_ = static_cast<int>(std::floor(lcmt_ / tick_ms_));
      c_sent_ = q_sent_ <= c_sent_ ? 1 : c_sent_ + 1;
    }
    if (!sent_synch_see_ && lcmt_ >= sim_step_ * (c_synch_see_ - 1) + synch_see_offset_) {
      out.push_back(SynchEvent::kSynchVisual);
      ++c_synch_see_;
      sent_synch_see_ = true;
    }
    if (lcmt_ >= vi_step_ * c_svt_) {
      out.push_back(SynchEvent::kCoach);
      c_svt_ = lcmt_ / vi_step_;
      c_svt_ = q_svt_ <= c_svt_ ? 1 : c_svt_ + 1;
    }
    if (lcmt_ >= sim_step_ * (c_synch_ - 1) + synch_offset_) {
      out.push_back(SynchEvent::kThink);
      ++c_synch_;
      think = true;
    }
    if (lcmt_ >= lcm_step_) {
      lcmt_ = 0;
      c_synch_ = 1;
      c_synch_see_ = 1;
    }
    if (think) return;
  }
}

int visual_interval_ticks(bool narrow, bool wide, bool low_quality) {
  int n = narrow ? 2 : wide ? 8 : 4;
  if (low_quality) n /= 2;
  return std::max(1, n);
}

}  // namespace minisim::server
