// Reader of rcssserver's keepaway episode log (.kwy): `#` header lines, then one line per finished episode.
//
// Sample line (tab-separated: episode, start, end, duration in 100 ms cycles, o = out / t = taken):
//   5	74	102	28	t
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace trainer {

/// One finished episode.
struct KwyEpisode {
  int episode = 0;
  int start_cycle = 0;
  int end_cycle = 0;
  int duration_cycles = 0;
  char end_reason = 'o';  ///< 'o' out of the region, 't' taken by the takers
};

/// Parsed log: every complete episode line; a trailing line without newline (being written) is ignored.
struct KwyLog {
  std::vector<KwyEpisode> episodes;
  std::vector<std::string> errors;  ///< "line N: ..." for lines that are neither comments nor episodes
};

/// Parses log text.
KwyLog parse_kwy(std::string_view text);
/// Reads and parses a file; nullopt when it cannot be opened.
std::optional<KwyLog> read_kwy(const std::filesystem::path& path);

}  // namespace trainer
