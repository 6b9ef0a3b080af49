// The keepaway .kwy writer, laid out byte for byte as rcssserver 15's KeepawayRef::logHeader / logEpisode.
#include "minisim/core/episode_log.hpp"

#include <stdexcept>

namespace minisim {

EpisodeLog::EpisodeLog(const std::string& path) : file_(std::make_unique<std::ofstream>(path, std::ios::trunc)) {
  if (!*file_) throw std::runtime_error("cannot open keepaway log " + path);
  out_ = file_.get();
}

void EpisodeLog::write_header(int keepers, int takers, double length_m, double width_m) {
  *out_ << "# Keepers: " << keepers << '\n'
        << "# Takers:  " << takers << '\n'
        << "# Region:  " << rcss::protocol::format_number(length_m) << " x " << rcss::protocol::format_number(width_m)
        << '\n'
        << "#\n"
        << "# Description of Fields:\n"
        << "# 1) Episode number\n"
        << "# 2) Start time in simulator steps (100ms)\n"
        << "# 3) End time in simulator steps (100ms)\n"
        << "# 4) Duration in simulator steps (100ms)\n"
        << "# 5) (o)ut of bounds / (t)aken away\n"
        << "#\n"
        << std::flush;
}

void EpisodeLog::write_episode(int episode, int start, int end, char reason) {
  *out_ << episode << '\t' << start << '\t' << end << '\t' << (end - start) << '\t' << reason << std::endl;
}

std::string keepaway_log_path(const rcss::protocol::ServerParams& sp, const std::string& date_prefix) {
  std::string dir = sp.keepaway_log_dir;
  if (!dir.empty() && dir.back() != '/') dir += '/';
  std::string name;
  if (sp.keepaway_log_fixed) {
    name = sp.keepaway_log_fixed_name;
  } else {
    if (sp.keepaway_log_dated) name = date_prefix;
    name += "incomplete";
  }
  return dir + name + ".kwy";
}

}  // namespace minisim
