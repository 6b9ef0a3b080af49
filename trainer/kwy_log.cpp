// .kwy parsing: skips `#` comments and blank lines, reads five tab- or space-separated fields per episode.
#include "trainer/kwy_log.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

namespace trainer {
namespace {

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

bool to_int(std::string_view s, int& out) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc{} && ptr == s.data() + s.size();
}

}  // namespace

KwyLog parse_kwy(std::string_view text) {
  KwyLog log;
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) break;  // incomplete last line: still being written
    const std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    const auto fields = split_fields(line);
    if (fields.empty() || fields.front().front() == '#') continue;
    KwyEpisode e;
    if (fields.size() != 5 || !to_int(fields[0], e.episode) || !to_int(fields[1], e.start_cycle) ||
        !to_int(fields[2], e.end_cycle) || !to_int(fields[3], e.duration_cycles) || fields[4].size() != 1 ||
        (fields[4][0] != 'o' && fields[4][0] != 't') || e.duration_cycles < 0) {
      log.errors.push_back("line " + std::to_string(line_no) + ": not an episode line: " + std::string(line));
      continue;
    }
    e.end_reason = fields[4][0];
    log.episodes.push_back(e);
  }
  return log;
}

std::optional<KwyLog> read_kwy(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse_kwy(buf.str());
}

}  // namespace trainer
