// The taker role: the benchmark's hand-coded chasers and markers.
#pragma once

#include "keepaway_agent/actions.hpp"
#include "keepaway_agent/team_view.hpp"

namespace keepaway {

/// Hand-coded taker: search, hold a kickable ball, mark (beyond the 2 closest), wait, or intercept.
class Taker {
 public:
  explicit Taker(double min_conf = 0.3) : min_conf_(min_conf) {}
  /// One cycle's commands.
  CycleCommands act(const WorldModel& wm) const;

 private:
  double min_conf_;
};

}  // namespace keepaway
