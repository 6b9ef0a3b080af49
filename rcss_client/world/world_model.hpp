// The agent's belief about the field: self, ball and players, updated by explicit calls from sense_body, see,
// hear and the commands the agent sent. A plain copyable value; no clocks, no I/O, no randomness.
#pragma once

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rcss_client/protocol/geometry.hpp"
#include "rcss_client/protocol/messages.hpp"
#include "rcss_client/protocol/params.hpp"

namespace rcss::client {

using protocol::Side;
using protocol::Vec2;

inline constexpr int kMaxUnum = 11;  ///< players per side

/// What the agent knows about itself. Angles in degrees in the field frame (rcssserver's: x right, y down).
struct SelfState {
  Side side = Side::kNeutral;          ///< from the init reply
  int unum = 0;                        ///< from the init reply
  int type_id = 0;                     ///< heterogeneous player type in force
  Vec2 pos;                            ///< m
  Vec2 vel;                            ///< m/cycle, after this cycle's decay (what sense_body reports)
  double body_deg = 0.0;               ///< body direction, field frame
  double neck_deg = 0.0;               ///< neck angle relative to the body (sense_body head_angle)
  double stamina = 8000.0;             ///< stamina points
  double effort = 1.0;                 ///< dash effort in [effort_min, effort_max]
  double stamina_capacity = 130600.0;  ///< v13+ capacity
  double pos_conf = 0.0;               ///< 1 just after a localisation from landmarks, decays while predicting
  int last_localised_time = -1;        ///< game time of the last localisation
  /// Head (view) direction in the field frame, degrees.
  double head_deg() const { return protocol::normalize_deg(body_deg + neck_deg); }
};

/// The ball as believed.
struct BallState {
  Vec2 pos;                  ///< m
  Vec2 vel;                  ///< m/cycle (after decay)
  double pos_conf = 0.0;     ///< 1 when seen this cycle, decays while unseen; 0 when never seen
  double vel_conf = 0.0;     ///< 1 when the velocity came from distchg/dirchg this cycle
  int last_seen_time = -1;   ///< game time of the last see that showed it
  int last_seen_cycle = -1;  ///< cycle count (see WorldModel::cycle()) of that see
  /// True once the ball has been seen at all.
  bool known() const { return last_seen_time >= 0; }
};

/// Another player as believed.
struct PlayerState {
  Side side = Side::kNeutral;
  int unum = 0;  ///< 1..11
  bool goalie = false;
  Vec2 pos;               ///< m
  Vec2 vel;               ///< m/cycle; zero unless seen with distchg/dirchg or differenced
  double body_deg = 0.0;  ///< body direction, field frame (valid when body_known)
  double neck_deg = 0.0;  ///< head direction relative to the body (valid when body_known)
  bool body_known = false;
  double conf = 0.0;        ///< 1 when seen this cycle, decays while unseen; 0: no information
  int last_seen_time = -1;  ///< game time of the last sighting
  int last_seen_cycle = -1;
  /// True when the player has been seen and not forgotten.
  bool known() const { return conf > 0.0; }
};

/// What a teammate reported of the ball and itself, heard in this cycle (said in the previous one). The ball is the
/// speaker's prediction for this cycle, its own kick included.
struct TeammateReport {
  int unum = 0;                 ///< the speaker's number
  Vec2 ball_pos;                ///< m, predicted for the cycle the report is heard in
  Vec2 ball_vel;                ///< m/cycle, likewise
  int ball_age = 0;             ///< cycles between the speaker's last sighting of the ball and its say (0: seen then)
  bool speaker_kicked = false;  ///< the speaker kicked in the cycle it spoke: the prediction includes that kick
  Vec2 speaker_pos;             ///< m, the speaker's own predicted position
};

/// Tuning of the model (not server parameters).
struct WorldModelOptions {
  double conf_decay = 0.95;    ///< confidence kept per cycle while unseen
  double forget_below = 0.05;  ///< confidence under which an unseen player is forgotten (conf set to 0)
  double match_gate_m = 5.0;  ///< an anonymous sighting updates the nearest tracked player within this (plus its drift)
  double report_near_m = 3.0;      ///< a teammate's report of a ball nearer than this is not taken
  int report_stale_cycles = 3;     ///< own ball information older than this is replaced by any report
  double report_vel_change = 0.3;  ///< m/cycle: a newer report whose ball velocity differs this much is taken
};

/// The world model. Feed it in arrival order: on_sense_body (predicts one step from the commands sent),
/// on_see (localises, tracks ball and players), on_hear (play mode, referee, episode resets).
/// Commands the agent sends in a cycle go to on_dash / on_turn / ... before the next sense_body.
class WorldModel {
 public:
  explicit WorldModel(std::string team_name = {}, WorldModelOptions options = {});

  // --- set-up messages ---
  /// (init l 1 before_kick_off): side, number, play mode.
  void on_init(const protocol::InitReply& reply);
  void on_server_params(const protocol::ServerParams& params);
  void on_player_params(const protocol::PlayerParams& params);
  /// One (player_type ...); types are kept by id.
  void on_player_type(const protocol::PlayerType& type);
  /// (change_player_type UNUM TYPE): our own type switches when UNUM is ours.
  void on_change_player_type(const protocol::ChangePlayerType& change);

  // --- sensors ---
  /// A new cycle: predicts the step from the commands sent since the last one, then takes stamina, neck and speed.
  void on_sense_body(const protocol::SenseBody& body);
  /// Localises self from lines and flags, then updates ball and players.
  void on_see(const protocol::See& see);
  /// Referee messages set the play mode; "training Keepaway 1" marks an episode reset.
  void on_hear(const protocol::Hear& hear);
  /// A teammate's report (see TeammateReport), decoded by the team's own say codec. The ball is taken only when the
  /// report knows more than this model: the speaker kicked, or its sighting is newer than ours, and we did not kick
  /// ourselves; never in a cycle that began with an episode reset (the report describes the previous episode).
  /// Returns true when the report changed the model.
  bool on_teammate_report(const TeammateReport& report);
  /// Feeds any decoded message to the matching handler above (others are ignored).
  void on_message(const protocol::Message& message);

  // --- own commands (their effect is predicted at the next sense_body) ---
  void on_dash(double power, double dir_deg = 0.0);
  /// moment in degrees as sent in (turn MOMENT).
  void on_turn(double moment_deg);
  void on_turn_neck(double angle_deg);
  void on_kick(double power, double dir_deg);
  /// (move X Y) in the field frame of the left side's view as sent (the right side sends mirrored coordinates).
  void on_move(Vec2 target);

  // --- state ---
  const SelfState& self() const { return self_; }
  const BallState& ball() const { return ball_; }
  /// Player `unum` (1..11) of a side; conf 0 when unknown.
  const PlayerState& player(Side side, int unum) const;
  const PlayerState& teammate(int unum) const { return player(self_.side, unum); }
  const PlayerState& opponent(int unum) const { return player(opponent_side(), unum); }
  /// Known players of a side (conf > 0), self excluded, in number order.
  std::vector<const PlayerState*> known_players(Side side) const;
  std::vector<const PlayerState*> teammates() const { return known_players(self_.side); }
  std::vector<const PlayerState*> opponents() const { return known_players(opponent_side()); }
  /// Players seen without a team in the last see (no identity could be given), positions in m.
  const std::vector<Vec2>& anonymous_players() const { return anonymous_; }
  Side opponent_side() const { return self_.side == Side::kRight ? Side::kLeft : Side::kRight; }

  int time() const { return time_; }    ///< game time of the last sense_body or see (cycles)
  int cycle() const { return cycle_; }  ///< sense_bodies received (advances even while game time stands)
  const std::string& play_mode() const { return play_mode_; }  ///< last referee play mode ("play_on", ...)
  const std::string& team_name() const { return team_name_; }
  const std::string& opponent_team_name() const { return opponent_team_; }
  int episode_resets() const { return episode_resets_; }  ///< "training Keepaway 1" messages heard
  /// True when the last sense_body's cycle began with an episode reset.
  bool reset_this_cycle() const { return reset_this_cycle_; }
  /// True when a see arrived in the current cycle.
  bool seen_this_cycle() const { return seen_this_cycle_; }

  const protocol::ServerParams& server_params() const { return server_; }
  const protocol::PlayerParams& player_params() const { return player_params_; }
  /// The type in force for self.
  const protocol::PlayerType& self_type() const { return type(self_.type_id); }
  /// A player type by id (the default type when unknown).
  const protocol::PlayerType& type(int id) const;

  // --- predictions and checks ---
  /// The ball as it will be after the next step: the kick sent this cycle, then the movement (what a say reports).
  BallState predicted_ball() const;
  /// Self position after the next step, from the dash sent this cycle (m).
  Vec2 predicted_self_pos() const;
  /// True when a kick was sent this cycle (it takes effect in the next step).
  bool kick_pending() const { return pending_.kick; }
  /// Game time of the newest information behind the ball belief: our last sighting or a teammate's report.
  int ball_info_time() const { return std::max(ball_.last_seen_time, ball_report_time_); }
  /// True when a kick of ours took effect in the last step.
  bool kicked_last_step() const { return kicked_last_step_; }
  /// Ball position after `n` cycles with no kick (ball_decay), m.
  Vec2 ball_pos_after(int n) const;
  /// Ball velocity after `n` cycles with no kick, m/cycle.
  Vec2 ball_vel_after(int n) const;
  /// Self position after `n` cycles of drifting with no dash (player_decay).
  Vec2 self_pos_after(int n) const;
  /// Distance at which the ball is kickable for self: player_size + kickable_margin + ball_size, m.
  double kickable_distance() const;
  /// Distance at which the ball is kickable for a player of the given type (the server's rule), m.
  double kickable_distance(const protocol::PlayerType& t) const;
  /// True when the believed ball is within self's kickable distance.
  bool ball_kickable() const;
  /// True when the believed ball is within the kickable distance of a default-type player at `p`.
  bool ball_kickable_by(const PlayerState& p) const;

  /// Overrides the belief (tests, in-process set-ups).
  void set_self(const SelfState& s) { self_ = s; }
  void set_ball(const BallState& b) { ball_ = b; }
  void set_player(const PlayerState& p);

 private:
  struct Pending {
    bool dash = false, turn = false, kick = false, move = false, turn_neck = false;
    double dash_power = 0.0, dash_dir_deg = 0.0, turn_moment_deg = 0.0, kick_power = 0.0, kick_dir_deg = 0.0;
    double turn_neck_deg = 0.0;
    Vec2 move_to;
  };
  struct Counters {
    int kick = -1, dash = -1, turn = -1, move = -1, turn_neck = -1;
  };

  void predict_step(const protocol::SenseBody* body);
  /// The ball one step on, with the pending kick when `kick` (no state changes).
  void advance_ball(BallState& ball, bool kick) const;
  void update_ball(const protocol::See& see);
  void update_players(const protocol::See& see);
  PlayerState& slot(Side side, int unum);
  Vec2 seen_to_field(double dist, double dir_deg) const;
  Vec2 seen_rel_vel(double dist, double dir_deg, double dist_chg, double dir_chg_deg) const;

  std::string team_name_;
  std::string opponent_team_;
  WorldModelOptions options_;
  protocol::ServerParams server_;
  protocol::PlayerParams player_params_;
  std::vector<protocol::PlayerType> types_;
  SelfState self_;
  BallState ball_;
  std::array<std::array<PlayerState, kMaxUnum>, 2> players_{};  // [0] left, [1] right
  std::vector<Vec2> anonymous_;
  std::string play_mode_ = "before_kick_off";
  int time_ = 0;
  int cycle_ = 0;
  int episode_resets_ = 0;
  bool reset_pending_ = false;
  bool reset_this_cycle_ = false;
  bool seen_this_cycle_ = false;
  bool kicked_last_step_ = false;
  int ball_report_time_ = -1;  // game time of the information behind the last teammate report taken
  Pending pending_;
  Counters counters_;
  // Filter state: variances (m^2 per coordinate) of the self and ball positions.
  double self_var_ = 1.0e6;
  double ball_var_ = 1.0e6;
  double speed_amount_ = 0.0;   // last sense_body speed, m/cycle
  double speed_dir_deg_ = 0.0;  // relative to the head
  bool have_speed_ = false;
  // For velocity by differences when a see has no distchg/dirchg.
  Vec2 ball_prev_seen_pos_;
  int ball_prev_seen_cycle_ = -1;
};

}  // namespace rcss::client
