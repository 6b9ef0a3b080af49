// PlayerClient: handshake, the decode -> world model -> decide -> encode -> send cycle, and the blocking loop.
#include "rcss_client/player_client.hpp"

#include <spdlog/sinks/null_sink.h>

#include <stdexcept>

namespace rcss::client {

void validate(const PlayerClientOptions& o) {
  if (o.version < 12 || o.version > 19)
    throw std::invalid_argument("version " + std::to_string(o.version) + " is not supported (allowed: 12 to 19)");
  if (o.team_name.empty() || o.team_name.find_first_of(" ()\"") != std::string::npos)
    throw std::invalid_argument("team name '" + o.team_name +
                                "' must be non-empty without spaces, quotes or parentheses");
  if (o.server_timeout.count() <= 0)
    throw std::invalid_argument("server timeout " + std::to_string(o.server_timeout.count()) + " ms must be positive");
}

PlayerClient::PlayerClient(DatagramChannel& channel, PlayerClientOptions options, DecideFn decide,
                           std::shared_ptr<spdlog::logger> logger)
    : channel_(channel),
      options_(std::move(options)),
      decide_(std::move(decide)),
      log_(logger ? std::move(logger)
                  : std::make_shared<spdlog::logger>("rcss_client", std::make_shared<spdlog::sinks::null_sink_mt>())),
      world_(options_.team_name, options_.world) {
  validate(options_);
}

void PlayerClient::start() {
  writer_.clear();
  writer_.init(options_.team_name, options_.version, options_.goalie);
  channel_.send(writer_.view());
  ++stats_.sent;
  log_->info("sent {}", writer_.view());
}

void PlayerClient::decide_and_send(bool with_done) {
  Commands commands;
  if (decide_) {
    commands = decide_(world_);
    ++stats_.decisions;
  }
  writer_.clear();
  bool body_sent = false;
  for (const auto& c : commands) {
    if (std::holds_alternative<cmd::Done>(c)) continue;  // added below in synchronous mode
    if (is_body_command(c)) {
      if (body_sent) {
        ++stats_.dropped_body_commands;
        continue;
      }
      body_sent = true;
    }
    write_command(c, writer_);
    note_sent(world_, c);
  }
  if (!writer_.empty()) {
    channel_.send(writer_.view());
    ++stats_.sent;
    log_->trace("sent {}", writer_.view());
  }
  if (with_done) {
    writer_.clear();
    channel_.send(writer_.done().view());
    ++stats_.sent;
  }
}

void PlayerClient::handle(std::string_view datagram) {
  ++stats_.datagrams;
  log_->trace("recv {}", datagram);
  if (auto err = decoder_.decode(datagram, message_)) {
    ++stats_.decode_errors;
    log_->warn("dropped a datagram: {}", err->to_string());
    return;
  }
  world_.on_message(message_);
  if (observe_) observe_(message_, world_);
  std::visit(
      [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, protocol::InitReply>) {
          connected_ = true;
          log_->info("connected: side {} number {} play mode {}", m.side == protocol::Side::kLeft ? "l" : "r", m.unum,
                     m.play_mode);
        } else if constexpr (std::is_same_v<T, protocol::ServerParamMsg>) {
          synchronous_ = synchronous_ || m.params.synch_mode;
        } else if constexpr (std::is_same_v<T, protocol::Think>) {
          synchronous_ = true;
          decide_and_send(true);
        } else if constexpr (std::is_same_v<T, protocol::SenseBody>) {
          // Real-time servers: one decision per cycle, as soon as the cycle's sense_body is in.
          if (!synchronous_ && connected_ && world_.cycle() != decided_cycle_) {
            decided_cycle_ = world_.cycle();
            decide_and_send(false);
          }
        } else if constexpr (std::is_same_v<T, protocol::Error>) {
          ++stats_.server_errors;
          if (!connected_) {
            refusal_ = "(error " + m.what + ")";
            log_->error("the server refused the connection: {}", refusal_);
          } else {
            log_->warn("server error: {}", m.what);
          }
        } else if constexpr (std::is_same_v<T, protocol::Warning>) {
          ++stats_.server_warnings;
          log_->warn("server warning: {}", m.what);
        }
      },
      message_);
}

int PlayerClient::poll() {
  int n = 0;
  while (!stop_ && channel_.try_receive(buffer_)) {
    handle(buffer_);
    ++n;
  }
  return n;
}

void PlayerClient::stop(bool say_bye) {
  if (say_bye && !stop_) {
    writer_.clear();
    channel_.send(writer_.bye().view());
    ++stats_.sent;
  }
  stop_ = true;
}

RunResult PlayerClient::run() {
  start();
  const auto secs = [&] {
    const auto ms = options_.server_timeout.count();
    return ms % 1000 == 0 ? std::to_string(ms / 1000) + " s" : std::to_string(ms) + " ms";
  };
  while (!stop_) {
    if (!channel_.is_open()) {
      log_->info("channel closed");
      return {RunResult::Reason::kChannelClosed, "channel closed"};
    }
    if (!channel_.receive(buffer_, options_.server_timeout)) {
      if (!channel_.is_open()) return {RunResult::Reason::kChannelClosed, "channel closed"};
      const std::string text =
          connected_ ? "server went away: no datagram for " + secs() : "no reply from the server after " + secs();
      log_->info("{}", text);
      return {RunResult::Reason::kServerGone, text};
    }
    handle(buffer_);
    if (!connected_ && !refusal_.empty()) return {RunResult::Reason::kRefused, refusal_};
  }
  return {RunResult::Reason::kStopped, "stopped"};
}

}  // namespace rcss::client
