// The .rcg writer laid out as rcssserver 15.0.1's Logger, InitSenderLoggerV4/V5 and DispSenderLoggerV4 write it; the
// show lines come from show_text.hpp.
#include "minisim/server/game_log_writer.hpp"

#include <spdlog/logger.h>
#include <spdlog/sinks/null_sink.h>

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "minisim/core/simulation.hpp"
#include "minisim/server/param_messages.hpp"
#include "minisim/server/show_text.hpp"
#include "rcss_client/protocol/format_g.hpp"

namespace minisim::server {
namespace {

namespace rp = rcss::protocol;

std::string joined(const std::string& dir, std::string_view name) {
  if (dir.empty()) return std::string(name);
  return dir.back() == '/' ? dir + std::string(name) : dir + "/" + std::string(name);
}

std::string strftime_text(const char* format, const std::tm& t) {
  char buf[256];
  const std::size_t n = std::strftime(buf, sizeof buf, format, &t);
  return std::string(buf, n);
}

/// "keepers_0-vs-takers_0" as Logger::renameLogs builds it (online coach names are not kept by minisim).
std::string team_name_score(std::string_view left, int left_score, std::string_view right, int right_score) {
  auto one = [](std::string_view name, int score) {
    return name.empty() ? std::string("null") : std::string(name) + "_" + std::to_string(score);
  };
  return one(left, left_score) + "-vs-" + one(right, right_score);
}

void check_version(const ServerParams& sp) {
  const int version = sp.game_log_version;
  if (version != 4 && version != 5)
    throw std::invalid_argument(
        "server::game_log_version=" + std::to_string(version) +
        ": minisim writes the text game log only (versions 4 and 5; rcssserver's 1-3 are binary)");
}

}  // namespace

std::string game_log_open_path(const ServerParams& sp) {
  return joined(sp.game_log_dir, (sp.game_log_fixed ? sp.game_log_fixed_name : std::string("incomplete")) + ".rcg");
}

std::string game_log_final_path(const ServerParams& sp, const std::tm& start_local_time, std::string_view left_team,
                                int left_score, std::string_view right_team, int right_score) {
  if (sp.game_log_fixed) return game_log_open_path(sp);
  std::string name = sp.game_log_dated ? strftime_text(sp.log_date_format.c_str(), start_local_time) : std::string();
  name += team_name_score(left_team, left_score, right_team, right_score);
  return joined(sp.game_log_dir, name + ".rcg");
}

GameLogWriter::GameLogWriter(std::ostream& out, const MatchParams& params, const std::tm& start_local_time,
                             std::shared_ptr<spdlog::logger> logger)
    : out_(&out), params_(params), start_(start_local_time), log_(std::move(logger)) {
  if (!log_)
    log_ = std::make_shared<spdlog::logger>("minisim.gamelog", std::make_shared<spdlog::sinks::null_sink_mt>());
  check_version(params_.server);
  line_.reserve(8192);
  *out_ << "ULG" << params_.server.game_log_version << '\n'
        << server_param_log_text(params_.server) << '\n'
        << player_param_text(params_.player, 15) << '\n';
  for (const auto& t : params_.types) *out_ << player_type_text(t, 15) << '\n';
  out_->flush();
}

std::shared_ptr<GameLogWriter> GameLogWriter::open(const MatchParams& params, const std::tm& start_local_time,
                                                   std::shared_ptr<spdlog::logger> logger) {
  const ServerParams& sp = params.server;
  check_version(sp);
  if (logger && sp.game_log_compression != 0)
    logger->warn("server::game_log_compression={}: minisim writes the game log uncompressed", sp.game_log_compression);
  if (logger && sp.record_messages)
    logger->warn("server::record_messages=true: minisim does not write the messages to the game log");
  if (!sp.game_log_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(sp.game_log_dir, ec);
    if (ec)
      throw std::runtime_error("cannot create the game log directory '" + sp.game_log_dir +
                               "' (server::game_log_dir): " + ec.message());
  }
  const std::string path = game_log_open_path(sp);
  auto file = std::make_unique<std::ofstream>(path, std::ios::binary | std::ios::trunc);
  if (!*file)
    throw std::runtime_error("cannot open the game log '" + path +
                             "' for writing (server::game_log_dir=" + sp.game_log_dir + ")");
  auto writer = std::make_shared<GameLogWriter>(*file, params, start_local_time, std::move(logger));
  writer->file_ = std::move(file);
  writer->path_ = path;
  return writer;
}

GameLogWriter::~GameLogWriter() {
  if (file_) file_->flush();
}

void GameLogWriter::write_cycle(const Simulation& sim) {
  if (finished_) return;
  const WorldState& st = sim.state();
  if (st.play_mode == PlayMode::kBeforeKickOff) return;
  if (st.play_mode == PlayMode::kTimeOver) {
    if (wrote_time_over_) return;
    wrote_time_over_ = true;
  }
  if (!last_mode_ || *last_mode_ != st.play_mode) {
    last_mode_ = st.play_mode;
    *out_ << "(playmode " << st.time << ' ' << play_mode_name(st.play_mode) << ")\n";
  }
  const std::string_view left = sim.team_name(Side::kLeft), right = sim.team_name(Side::kRight);
  if (left != last_left_ || right != last_right_ || st.score_left != last_score_left_ ||
      st.score_right != last_score_right_) {
    last_left_ = left;
    last_right_ = right;
    last_score_left_ = st.score_left;
    last_score_right_ = st.score_right;
    *out_ << "(team " << st.time << ' ' << (left.empty() ? std::string_view("null") : left) << ' '
          << (right.empty() ? std::string_view("null") : right) << ' ' << st.score_left << ' ' << st.score_right
          << ")\n";
  }
  write_show(sim);
  out_->flush();
  if (!*out_ && !write_failed_) {
    write_failed_ = true;
    log_->error("writing the game log {} failed at cycle {}: the rest of the log is lost", path_, st.time);
  }
}

void GameLogWriter::write_show(const Simulation& sim) {
  line_.clear();
  append_show(line_, sim, params_.server, ShowFormat{false, params_.server.game_log_version >= 5});
  line_ += '\n';
  out_->write(line_.data(), static_cast<std::streamsize>(line_.size()));
}

std::string GameLogWriter::finish(const Simulation& sim) {
  if (finished_) return path_;
  finished_ = true;
  const WorldState& st = sim.state();
  const std::string_view left = sim.team_name(Side::kLeft), right = sim.team_name(Side::kRight);
  *out_ << "(msg " << st.time << " 1 \"(result " << strftime_text("%Y%m%d%H%M", start_) << ' '
        << team_name_score(left, st.score_left, right, st.score_right) << ")\")\n";
  out_->flush();
  if (!file_) return path_;
  file_->close();
  if (params_.server.game_log_fixed) return path_;
  const std::string final_path =
      game_log_final_path(params_.server, start_, left, st.score_left, right, st.score_right);
  std::error_code ec;
  std::filesystem::rename(path_, final_path, ec);
  if (ec) {
    log_->error("cannot rename the game log {} to {}: {}", path_, final_path, ec.message());
    return path_;
  }
  path_ = final_path;
  return path_;
}

}  // namespace minisim::server
