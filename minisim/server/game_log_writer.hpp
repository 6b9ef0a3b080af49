// GameLogWriter: rcssserver 15.0.1's text game log (.rcg, versions 4 and 5), its file name and its end-of-match rename.
// Sample: (show 12 ((b) -5.3 -6.0124 0.3317 0.0321) ((l 1) 0 0x3 -5.5 -6.3 0 0 45 0 (v h 90) (s 7980 1 1 130580)
//         (c 1 4 2 0 0 7 0 6 0 0 0)) ...)
#pragma once

#include <ctime>
#include <fstream>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "minisim/core/match_params.hpp"
#include "minisim/core/play_mode.hpp"

namespace spdlog {
class logger;
}

namespace minisim {
class Simulation;
}

namespace minisim::server {

/// The file the game log is written to while the match runs: game_log_dir / (game_log_fixed ? game_log_fixed_name :
/// "incomplete") + ".rcg", as rcssserver's Logger::openGameLog names it.
std::string game_log_open_path(const rcss::protocol::ServerParams& sp);

/// The name rcssserver renames a non-fixed log to at the end: game_log_dir / [strftime(log_date_format, start)]
/// + "LEFT_SL-vs-RIGHT_SR.rcg" (an empty team is "null"); with game_log_fixed, game_log_open_path.
std::string game_log_final_path(const rcss::protocol::ServerParams& sp, const std::tm& start_local_time,
                                std::string_view left_team, int left_score, std::string_view right_team,
                                int right_score);

/// Writes the header and parameter lines at once, then (playmode ...), (team ...) and (show ...) after every step,
/// and the (msg T 1 "(result ...)") line at the end, in rcssserver's format.
class GameLogWriter {
 public:
  /// Writes to `out`, which must outlive the writer (tests). `start_local_time` stands for rcssserver's start time
  /// (the result line's stamp and the dated name). Throws std::invalid_argument when server::game_log_version is
  /// not 4 or 5 (the binary versions 1-3 are not written). `params` must outlive the writer.
  GameLogWriter(std::ostream& out, const MatchParams& params, const std::tm& start_local_time,
                std::shared_ptr<spdlog::logger> logger = nullptr);
  /// Creates game_log_dir if needed and opens game_log_open_path. Throws std::runtime_error naming the path and
  /// server::game_log_dir when it cannot; std::invalid_argument for an unsupported server::game_log_version.
  /// Warns that a non-zero server::game_log_compression and server::record_messages are not applied.
  static std::shared_ptr<GameLogWriter> open(const MatchParams& params, const std::tm& start_local_time,
                                             std::shared_ptr<spdlog::logger> logger = nullptr);
  ~GameLogWriter();
  GameLogWriter(const GameLogWriter&) = delete;
  GameLogWriter& operator=(const GameLogWriter&) = delete;

  /// Logs the state after a step: nothing before kick-off, one last show at time_over, else the play mode and teams
  /// when they changed and the show line. Flushes, as rcssserver does every cycle.
  void write_cycle(const Simulation& sim);
  /// Writes the result line, closes the file and, unless game_log_fixed, renames it as game_log_final_path.
  /// Returns the final path ("" for a stream the caller owns). A failed rename is logged and keeps the old name.
  std::string finish(const Simulation& sim);
  /// The file written to ("" for a stream the caller owns).
  const std::string& path() const { return path_; }

 private:
  void write_show(const Simulation& sim);

  std::unique_ptr<std::ofstream> file_;
  std::ostream* out_ = nullptr;
  const MatchParams& params_;
  std::tm start_{};
  std::shared_ptr<spdlog::logger> log_;
  std::string path_;
  std::string line_;                    ///< reusable show buffer
  std::optional<PlayMode> last_mode_;   ///< none: nothing written yet (rcssserver's PM_Null)
  std::string last_left_, last_right_;  ///< team names last written
  int last_score_left_ = 0, last_score_right_ = 0;
  bool wrote_time_over_ = false;
  bool finished_ = false;
  bool write_failed_ = false;
};

}  // namespace minisim::server
