// WorldState: the copyable state of a match (ball, players, play mode, time, referee counters), snapshot-friendly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "minisim/core/play_mode.hpp"
#include "rcss_client/protocol/geometry.hpp"
#include "rcss_client/protocol/messages.hpp"

namespace minisim {

using rcss::protocol::Side;
using rcss::protocol::Vec2;
using rcss::protocol::ViewQuality;
using rcss::protocol::ViewWidth;

/// Index of a player in WorldState::players (order of add_player).
using PlayerId = std::uint8_t;

/// The ball: position (m), velocity (m/cycle) and the acceleration queued for the next move (m/cycle^2).
struct BallState {
  Vec2 pos, vel, accel;
};

/// Counters of executed commands, as sense_body reports them.
struct CommandCounts {
  int kick = 0, dash = 0, turn = 0, say = 0, turn_neck = 0, catch_ = 0, move = 0, change_view = 0;
  int tackle = 0, pointto = 0, attentionto = 0, change_focus = 0;
};

/// One player.
struct PlayerState {
  Side side = Side::kLeft;
  int unum = 0;
  int type = 0;
  bool goalie = false;
  bool enabled = true;    ///< false after (bye)
  Vec2 pos, vel, accel;   ///< m, m/cycle, m/cycle^2 (accel queued by dash for the next move)
  double body_deg = 0.0;  ///< field frame
  double neck_deg = 0.0;  ///< relative to the body
  double stamina = 8000.0;
  double effort = 1.0;
  double recovery = 1.0;
  double capacity = 130600.0;
  ViewWidth view_width = ViewWidth::kNormal;
  ViewQuality view_quality = ViewQuality::kHigh;
  CommandCounts counts;
  bool pointing = false;
  Vec2 point_target;          ///< m, field frame
  int arm_movable_until = 0;  ///< time from which the arm can move again
  int arm_expires_at = 0;     ///< time at which pointing ends
  Side focus_side = Side::kNeutral;
  int focus_unum = 0;
  int tackle_until = 0;     ///< time until which the player is frozen by a tackle
  bool kicked = false;      ///< kicked in the last step (the see's k mark)
  bool kick_fault = false;  ///< that kick missed: ball not kickable or a stopped play mode (the game log's 0x4)
  bool tackled = false;     ///< tackled in the last step (the see's t mark)
  bool collided_ball = false, collided_player = false, collided_post = false;
  int vision_ms = 0;  ///< ms accumulated towards the next see
  int sees_due = 0;   ///< sees to send for the current cycle
  bool ear_on = true;
  bool synch_see = false;
};

/// The keepaway referee's counters.
struct KeepawayState {
  bool counted = false;  ///< keepers and takers counted, header written
  int keepers = 0, takers = 0;
  int episode = 0;         ///< current episode number (1-based once started)
  int episode_start = 0;   ///< cycle
  int takeover_count = 0;  ///< cycles with a taker in kickable range (not necessarily consecutive)
};

/// The whole match state; copy it to snapshot, assign it back to restore.
struct WorldState {
  int time = 0;     ///< cycle
  int stopped = 0;  ///< cycles spent stopped (before_kick_off etc.) at this time
  PlayMode play_mode = PlayMode::kBeforeKickOff;
  int score_left = 0, score_right = 0;
  BallState ball;
  std::vector<PlayerState> players;
  KeepawayState keepaway;
  int ball_stuck_cycles = 0;  ///< drop_ball_time rule: cycles the ball stayed within ball_stuck_area
  Vec2 ball_stuck_anchor;     ///< m
  bool kick_off_pending = false;
};

}  // namespace minisim
