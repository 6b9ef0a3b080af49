// Simulation: one verb, step(commands) -> events, in rcssserver 15's order; sensors on demand; no sockets, no clocks.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "minisim/core/commands.hpp"
#include "minisim/core/keepaway_referee.hpp"
#include "minisim/core/match_params.hpp"
#include "minisim/core/quantize.hpp"
#include "minisim/core/sensors.hpp"
#include "minisim/core/world_state.hpp"

namespace spdlog {
class logger;
}

namespace minisim {

class EpisodeLog;

/// Commands one player sent during a cycle, in arrival order (the core keeps rcssserver's one-per-cycle rules).
struct PlayerCommands {
  PlayerId player = 0;
  std::vector<PlayerCommand> commands;
};

/// What happened in a step.
struct StepEvents {
  int time = 0;                              ///< the new cycle
  std::optional<PlayMode> play_mode_change;  ///< the referee changed the play mode (it is said to everyone)
  std::optional<EpisodeEnd> episode_end;
  bool keepaway_reset = false;  ///< the field was reset ("training Keepaway 1" was said)
};

/// Why play_on cannot start yet.
enum class StartStatus { kReady, kNoKeepers, kNoTakers, kAlreadyStarted };

/// Named random streams, all derived from one seed (each object draws only from its own stream).
struct RandomStreams {
  std::mt19937_64 physics;  ///< player_rand, ball_rand, kick_rand
  std::mt19937_64 sensor;   ///< sensor noise (rcssserver's see is deterministic quantisation; kept for extensions)
  std::mt19937_64 referee;  ///< keepaway reset jitter, drop ball
  std::mt19937_64 types;    ///< spare stream for player-type draws made by the core
  /// Derives the four streams from one seed with SplitMix64.
  explicit RandomStreams(std::uint64_t seed);
  bool operator==(const RandomStreams&) const = default;
};

/// A say made this cycle, delivered (heard) at the end of the step.
struct PendingSay {
  PlayerId speaker = 0;
  std::string message;
  bool operator==(const PendingSay&) const = default;
};

/// Everything of a match that the next step depends on beyond its parameters and joined teams: the state, the
/// random streams, the says not yet delivered, what everyone has heard and the episodes ended. restore() of a
/// snapshot then gives the same steps, sensations and events as the match it was taken from.
struct SimulationSnapshot {
  WorldState state;
  RandomStreams streams{0};
  std::vector<PendingSay> says;
  std::vector<std::vector<AuralSensation>> heard;  ///< per player
  std::vector<AuralSensation> trainer_heard;
  int episodes_ended = 0;
};

/// The simulated match. Holds MatchParams by reference (it must outlive the Simulation).
class Simulation {
 public:
  /// Creates a match at time 0, before_kick_off, ball at the centre. `logger` may be null.
  Simulation(const MatchParams& params, std::uint64_t seed, std::shared_ptr<spdlog::logger> logger = nullptr);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Adds a player; unum 0 takes the side's next free number. Throws std::invalid_argument when the side is full
  /// (11), the number is taken or the type unknown. The first team added plays left.
  PlayerId add_player(Side side, std::string_view team, int unum = 0, bool goalie = false, int type = 0);
  /// Marks a player gone (bye): it stays in the state but no longer acts or is seen.
  void remove_player(PlayerId id);
  /// The player of a side and number, if any.
  std::optional<PlayerId> find_player(Side side, int unum) const;
  /// The side of a team name, if a team of that name has joined.
  std::optional<Side> team_side(std::string_view team) const;
  /// The team name of a side ("" when none joined).
  std::string_view team_name(Side side) const;

  /// Advances one cycle: applies the commands in player order (left by unum, then right), moves ball and players
  /// with noise, resolves collisions, runs the referees, updates stamina, then decides who gets a see this cycle.
  StepEvents step(std::span<const PlayerCommands> commands);
  /// Applies a trainer command at once (between steps). Returns false when it names an unknown player or mode.
  bool apply_trainer(const TrainerCommand& command);
  /// Whether play_on can start (keepaway needs keepers and takers); the server waits otherwise.
  StartStatus can_start() const;

  /// (sense_body) of a player for the current cycle.
  BodySensation body_sensation(PlayerId id) const;
  /// Number of sees due for a player in the current cycle (0, 1 or 2 with narrow view).
  int sees_due(PlayerId id) const { return state_.players[id].sees_due; }
  /// The ms between two sees of a player: send_step scaled by view width (x0.5 narrow, x2 wide) and quality (x0.5 low).
  int vision_period_ms(PlayerId id) const;
  /// Fills `out` with what player `id` sees now (reuses its buffers); draws the far-object rules from the sensor
  /// stream.
  void visual_sensation(PlayerId id, VisualSensation& out);
  /// What player `id` heard since the last step or trainer command began (referee messages and says).
  std::span<const AuralSensation> aural_sensations(PlayerId id) const;
  /// What the trainer heard since the last step or trainer command began (referee messages).
  std::span<const AuralSensation> trainer_aural() const { return trainer_heard_; }
  /// (see_global): exact state for the trainer.
  GlobalSensation global_sensation() const;

  /// The state (copyable value).
  const WorldState& state() const { return state_; }
  /// Replaces the state alone (tests that place objects; players must match the joined teams).
  void set_state(const WorldState& state) { state_ = state; }
  /// The complete snapshot of the match now.
  SimulationSnapshot snapshot() const;
  /// Restores a snapshot of this match (the same players joined); throws std::invalid_argument when its players
  /// are not this match's.
  void restore(const SimulationSnapshot& snapshot);
  const MatchParams& params() const { return params_; }
  /// A 64-bit FNV-1a hash of every field of the state (doubles by bit pattern), for determinism tests.
  std::uint64_t state_hash() const;
  /// The random streams (tests may reseed them).
  RandomStreams& streams() { return streams_; }

  /// Sets the keepaway episode log (the header is written when keepers and takers are counted). May be null.
  void set_episode_log(std::shared_ptr<EpisodeLog> log) { keepaway_.set_episode_log(std::move(log)); }
  /// Number of keepaway episodes ended so far.
  int episodes_ended() const { return episodes_ended_; }
  /// Paired episodes (an extension for training): with a base seed, every keepaway reset first reseeds all random
  /// streams from (base, episode number), so episode k starts and draws the same whatever happened before it.
  void set_episode_reseed(std::optional<std::uint64_t> base) { episode_reseed_ = base; }

 private:
  void apply_commands(std::span<const PlayerCommands> commands);
  void apply_player_command(PlayerId id, const PlayerCommand& command, std::uint32_t& done_mask);
  void change_play_mode(PlayMode mode, StepEvents* events);
  void say_referee(std::string_view text);
  void deliver_says();
  void referee_step(StepEvents& events);
  void keepaway_step(StepEvents& events);
  void keepaway_reset();
  void update_vision();
  void clear_heard();
  void move_objects();
  void update_stamina_all();
  void drop_ball_rule();

  const MatchParams& params_;
  std::shared_ptr<spdlog::logger> logger_;
  RandomStreams streams_;
  std::optional<std::uint64_t> episode_reseed_;
  WorldState state_;
  std::string team_left_, team_right_;
  std::vector<std::uint8_t> order_;  ///< player ids in command order
  std::vector<PendingSay> says_;
  std::vector<std::vector<AuralSensation>> heard_;  ///< per player, this cycle
  std::vector<AuralSensation> trainer_heard_;
  KeepawayReferee keepaway_;
  QuantTable quant_;    ///< quantize_step (ball, players)
  QuantTable quant_l_;  ///< quantize_step_l (flags, goals, lines)
  int episodes_ended_ = 0;
};

}  // namespace minisim
