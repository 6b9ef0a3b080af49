// Belief against truth: the players' per-decision belief lines (or a world model) compared with a game log's shows.
// Sample: belief 100 l 1 self 6.78 7.65 -133 ball -3.38 -6.69 1.00 players l2:-5.75:-5.54 r1:-7.66:-3.42 cmd (turn 7)
#pragma once

#include <cstddef>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rcss_client/protocol/game_log_reader.hpp"
#include "rcss_client/world/world_model.hpp"

namespace keepaway {

using rcss::protocol::Side;
using rcss::protocol::Vec2;

/// Another player as a belief line lists it.
struct BelievedPlayer {
  Side side = Side::kNeutral;
  int unum = 0;
  Vec2 pos;  ///< m
};

/// One decision's belief: `belief TIME SIDE UNUM self X Y BODY ball X Y CONF players [l|r]UNUM:X:Y ... cmd COMMANDS`.
struct BeliefLine {
  int time = 0;  ///< game time of the decision (cycles)
  Side side = Side::kNeutral;
  int unum = 0;
  Vec2 self_pos;  ///< m
  double self_body_deg = 0.0;
  Vec2 ball_pos;           ///< m
  double ball_conf = 0.0;  ///< 0: the ball was never seen
  std::vector<BelievedPlayer> players;
  std::string commands;  ///< what was sent, as sent
};

/// Parses one log line. Returns an error message for a malformed belief; `out` is empty when the line holds no
/// belief (other log lines), set otherwise. The belief may follow a log prefix ("[12:00:00.000] [keepaway] [debug] ").
std::optional<std::string> parse_belief_line(std::string_view line, std::optional<BeliefLine>& out);

/// Every belief of a player's log; throws std::runtime_error naming `name` and the line of a malformed belief.
std::vector<BeliefLine> read_belief_log(std::istream& in, const std::string& name);

/// The belief a world model holds, as KeepawayAgent::log_belief writes it (for offline replays).
BeliefLine belief_of(const rcss::client::WorldModel& wm, std::string commands = {});

/// The frame a right-side player's beliefs are in: the field's (rcssserver 15.0.1 in keepaway mode; what our world
/// model keeps) or mirrored, (x, y) -> (-x, -y).
enum class RightFrame { kField, kMirrored };

/// Errors of one player's beliefs, one entry per compared decision (others: one per believed player).
struct PlayerBeliefErrors {
  Side side = Side::kNeutral;
  int unum = 0;
  std::vector<double> self_m, ball_m, others_m;
  int decisions = 0;      ///< belief lines read
  int compared = 0;       ///< decisions matched to a show
  int no_show = 0;        ///< no show of that time in the game log
  int clock_stood = 0;    ///< earlier decisions of a time the clock stood at (only the last one is compared)
  int ball_unknown = 0;   ///< decisions with no ball belief (conf 0)
  int others_absent = 0;  ///< believed players the show does not have (or has disabled)
};

/// One compared quantity of one decision (for --samples).
struct BeliefSample {
  Side side = Side::kNeutral;
  int unum = 0;
  int time = 0;
  std::string kind;    ///< self, ball or player
  std::string target;  ///< "l2", "r1" for players, else empty
  double error_m = 0.0;
};

/// Median, 90th percentile and count of a set of errors (NaN when empty).
struct ErrorSummary {
  std::size_t count = 0;
  double median = 0.0;
  double p90 = 0.0;
};

/// The p-quantile (0..1, nearest rank) of `v`; NaN when empty.
double quantile(std::vector<double> v, double p);
ErrorSummary summarize(const std::vector<double>& v);

/// Every player's errors against one game log.
class BeliefErrors {
 public:
  explicit BeliefErrors(RightFrame right_frame = RightFrame::kField) : right_frame_(right_frame) {}
  /// Compares `beliefs` (one or more players, in log order) with `log`: a decision at time T is made on the state
  /// the show of T describes. While the clock stands (before kick-off) only the last decision of a time counts.
  void add(const rcss::protocol::GameLog& log, const std::vector<BeliefLine>& beliefs);

  const std::map<std::pair<int, int>, PlayerBeliefErrors>& players() const { return players_; }
  const std::vector<BeliefSample>& samples() const { return samples_; }
  /// All players' errors of one kind pooled ("self", "ball" or "others").
  std::vector<double> overall(std::string_view kind) const;
  /// Median self errors of side-r players in the chosen frame and in the other one (a check on RightFrame).
  std::optional<std::pair<double, double>> right_self_medians() const;

  /// The report: one block per player and one overall (count, median and p90 per kind, in m).
  std::string format_text() const;
  /// The same as CSV: player,kind,count,median_m,p90_m (player "all" for the pooled rows).
  void write_csv(std::ostream& out) const;
  /// Every sample: side,unum,time,kind,target,error_m.
  void write_samples_csv(std::ostream& out) const;

 private:
  RightFrame right_frame_;
  std::map<std::pair<int, int>, PlayerBeliefErrors> players_;  // key: (0 left / 1 right, unum)
  std::vector<BeliefSample> samples_;
  std::vector<double> right_self_, right_self_other_frame_;
};

}  // namespace keepaway
