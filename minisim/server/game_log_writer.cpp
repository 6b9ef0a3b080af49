// The .rcg writer laid out as rcssserver 15.0.1's Logger, InitSenderLoggerV4/V5, DispSenderLoggerV4 and
// SerializerMonitorStdv3/v4 write it: fixed precisions (0.0001 m, 0.001 deg) printed as %g, hex player states.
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
#include "rcss_client/protocol/format_g.hpp"

namespace minisim::server {
namespace {

namespace rp = rcss::protocol;

constexpr double kPosPrec = 0.0001;  ///< rcssserver's SerializerMonitorStdv3::PREC (m, m/cycle)
constexpr double kDegPrec = 0.001;   ///< DPREC (deg)
constexpr int kPlayersPerSide = 11;
constexpr double kPitchWidth = 68.0; ///< ServerParam::PITCH_WIDTH (m): disabled players wait 3 m beyond the side line

// rcssserver's PlayerState bits (types.h) that minisim's state carries.
constexpr unsigned kStand = 0x1, kKick = 0x2, kKickFault = 0x4, kGoalie = 0x8;
constexpr unsigned kBallToPlayer = 0x40, kBallCollide = 0x400, kPlayerCollide = 0x800, kTackle = 0x1000;
constexpr unsigned kPostCollide = 0x10000;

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

void num(std::string& out, double v) {
  out += ' ';
  rp::append_g6(out, v);
}

/// rcssserver's Quantize(v, q) = rint(v / q) * q, printed as an ostream prints a double (%g).
void quantized(std::string& out, double v, double q) { num(out, std::rint(v / q) * q); }

void integer(std::string& out, int v) {
  char buf[16];
  out += ' ';
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

/// std::hex << std::showbase: "0x1", and "0" for zero.
void hex_state(std::string& out, unsigned v) {
  out += ' ';
  if (v == 0) {
    out += '0';
    return;
  }
  char buf[16];
  out += "0x";
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v, 16).ptr);
}

char side_char(Side s) { return s == Side::kRight ? 'r' : 'l'; }

unsigned state_bits(const PlayerState& p, int time) {
  if (!p.enabled) return 0;
  unsigned s = kStand;
  if (p.goalie) s |= kGoalie;
  if (p.kicked) s |= kKick;
  if (p.kick_fault) s |= kKickFault;
  if (p.tackled || (p.tackle_until > 0 && time <= p.tackle_until)) s |= kTackle;
  if (p.collided_ball) s |= kBallToPlayer | kBallCollide;
  if (p.collided_player) s |= kPlayerCollide;
  if (p.collided_post) s |= kPostCollide;
  return s;
}

double view_angle_deg(const ServerParams& sp, ViewWidth w) {
  switch (w) {
    case ViewWidth::kNarrow: return sp.visible_angle * 0.5;
    case ViewWidth::kWide: return sp.visible_angle * 2.0;
    case ViewWidth::kNormal: break;
  }
  return sp.visible_angle;
}

void check_version(const ServerParams& sp) {
  const int version = sp.game_log_version;
  if (version != 4 && version != 5)
    throw std::invalid_argument("server::game_log_version=" + std::to_string(version) +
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
  if (!log_) log_ = std::make_shared<spdlog::logger>("minisim.gamelog", std::make_shared<spdlog::sinks::null_sink_mt>());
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
    logger->warn("server::game_log_compression={}: minisim writes the game log uncompressed",
                 sp.game_log_compression);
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
    throw std::runtime_error("cannot open the game log '" + path + "' for writing (server::game_log_dir=" +
                             sp.game_log_dir + ")");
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
          << (right.empty() ? std::string_view("null") : right) << ' ' << st.score_left << ' ' << st.score_right << ")\n";
  }
  write_show(sim);
  out_->flush();
  if (!*out_ && !write_failed_) {
    write_failed_ = true;
    log_->error("writing the game log {} failed at cycle {}: the rest of the log is lost", path_, st.time);
  }
}

void GameLogWriter::write_show(const Simulation& sim) {
  const WorldState& st = sim.state();
  const ServerParams& sp = params_.server;
  std::array<const PlayerState*, 2 * kPlayersPerSide> slots{};
  for (const PlayerState& p : st.players)
    if (p.unum >= 1 && p.unum <= kPlayersPerSide && p.side != Side::kNeutral)
      slots[static_cast<std::size_t>((p.side == Side::kRight ? kPlayersPerSide : 0) + p.unum - 1)] = &p;

  std::string& o = line_;
  o.clear();
  o += "(show ";
  o += std::to_string(st.time);
  o += " ((b)";
  quantized(o, st.ball.pos.x, kPosPrec);
  quantized(o, st.ball.pos.y, kPosPrec);
  quantized(o, st.ball.vel.x, kPosPrec);
  quantized(o, st.ball.vel.y, kPosPrec);
  o += ')';
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const Side side = i < kPlayersPerSide ? Side::kLeft : Side::kRight;
    const int unum = static_cast<int>(i % kPlayersPerSide) + 1;
    const PlayerState* p = slots[i];
    const bool enabled = p && p->enabled;
    o += " ((";
    o += side_char(side);
    integer(o, unum);
    o += ')';
    integer(o, p ? p->type : 0);
    hex_state(o, p ? state_bits(*p, st.time) : 0u);
    if (enabled) {
      quantized(o, p->pos.x, kPosPrec);
      quantized(o, p->pos.y, kPosPrec);
      quantized(o, p->vel.x, kPosPrec);
      quantized(o, p->vel.y, kPosPrec);
    } else {  // rcssserver parks players that are not connected beside the pitch, still
      quantized(o, -unum * 3.0 * (side == Side::kLeft ? 1.0 : -1.0), kPosPrec);
      quantized(o, -kPitchWidth / 2.0 - 3.0, kPosPrec);
      num(o, 0.0);
      num(o, 0.0);
    }
    quantized(o, p ? p->body_deg : 0.0, kDegPrec);
    quantized(o, p ? p->neck_deg : 0.0, kDegPrec);
    if (enabled && p->pointing && p->arm_expires_at > st.time) {
      quantized(o, p->point_target.x, kPosPrec);
      quantized(o, p->point_target.y, kPosPrec);
    }
    o += " (v ";
    o += p && p->view_quality == ViewQuality::kLow ? 'l' : 'h';
    quantized(o, view_angle_deg(sp, p ? p->view_width : ViewWidth::kNormal), kDegPrec);
    o += ") (s";
    num(o, p ? p->stamina : sp.stamina_max);
    num(o, p ? p->effort : sp.effort_init);
    num(o, p ? p->recovery : sp.recover_init);
    if (sp.game_log_version >= 5) num(o, p ? p->capacity : sp.stamina_capacity);
    o += ')';
    if (enabled && p->focus_side != Side::kNeutral) {
      o += " (f ";
      o += side_char(p->focus_side);
      integer(o, p->focus_unum);
      o += ')';
    }
    const CommandCounts c = p ? p->counts : CommandCounts{};
    o += " (c";
    for (int v : {c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view, c.say, c.tackle, c.pointto,
                  c.attentionto})
      integer(o, v);
    o += "))";
  }
  o += ")\n";
  out_->write(o.data(), static_cast<std::streamsize>(o.size()));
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
  const std::string final_path = game_log_final_path(params_.server, start_, left, st.score_left, right, st.score_right);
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
