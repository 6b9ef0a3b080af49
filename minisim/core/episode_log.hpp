// EpisodeLog: rcssserver's keepaway .kwy log (a # header, then one tab-separated line per episode), and its file name.
#pragma once

#include <fstream>
#include <memory>
#include <ostream>
#include <string>

#include "rcss_client/protocol/params.hpp"

namespace minisim {

/// Writes the .kwy layout to a stream (a file it opens, or a stream the caller owns).
class EpisodeLog {
 public:
  /// Writes to `out`, which must outlive the log.
  explicit EpisodeLog(std::ostream& out) : out_(&out) {}
  /// Opens `path` for writing; throws std::runtime_error naming the path when it cannot.
  explicit EpisodeLog(const std::string& path);
  /// `# Keepers: K` ... `#` lines as rcssserver writes them; region in m.
  void write_header(int keepers, int takers, double length_m, double width_m);
  /// `episode<TAB>start<TAB>end<TAB>duration<TAB>reason`, flushed.
  void write_episode(int episode, int start, int end, char reason);

 private:
  std::unique_ptr<std::ofstream> file_;
  std::ostream* out_ = nullptr;
};

/// The log path rcssserver uses: keepaway_log_dir / (fixed ? fixed_name : [date_prefix] + "incomplete") + ".kwy".
/// `date_prefix` is the caller's formatting of log_date_format (the core has no clock).
std::string keepaway_log_path(const rcss::protocol::ServerParams& sp, const std::string& date_prefix);

}  // namespace minisim
