// PlayerClient: handshake, the decode -> world model -> brain -> effector -> send cycle, and the blocking loop.
#include "rcss_client/player_client.hpp"

#include <spdlog/sinks/null_sink.h>

#include <algorithm>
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

PlayerClient::PlayerClient(DatagramChannel& channel, PlayerClientOptions options, PlayerBrain& brain,
                           std::shared_ptr<spdlog::logger> logger)
    : channel_(channel),
      options_(std::move(options)),
      brain_(brain),
      log_(logger ? std::move(logger)
                  : std::make_shared<spdlog::logger>("rcss_client", std::make_shared<spdlog::sinks::null_sink_mt>())),
      world_(options_.team_name, options_.world),
      effector_(world_) {
  validate(options_);
}

std::string PlayerClient::init_text() const {
  protocol::CommandWriter w;
  w.init(options_.team_name, options_.version, options_.goalie);
  return w.take();
}

void PlayerClient::send(std::string_view text) {
  channel_.send(text);
  ++stats_.sent;
}

void PlayerClient::start() {
  const std::string init = init_text();
  send(init);
  log_->info("sent {}", init);
}

// Once per cycle: a (think) repeated within a cycle, or a sense_body after the think, adds nothing but the (done).
void PlayerClient::act(bool with_done) {
  if (connected_ && acted_cycle_ != world_.cycle()) {
    acted_cycle_ = world_.cycle();
    effector_.clear();
    brain_.act(world_, effector_);
    ++stats_.decisions;
    stats_.dropped_body_commands = effector_.dropped_body_commands();
    if (!effector_.empty()) {
      log_->trace("send {}", effector_.text());
      send(effector_.text());
    }
  }
  if (with_done) send("(done)");
}

void PlayerClient::set_synchronous() {
  if (!synchronous_) log_->info("synchronous mode: answering (think) with (done)");
  synchronous_ = true;
}

void PlayerClient::handle(std::string_view datagram) {
  log_->trace("recv {}", datagram);
  if (auto err = decoder_.decode(datagram, message_)) {
    ++stats_.datagrams;
    ++stats_.decode_errors;
    log_->warn("dropped a datagram: {}", err->to_string());
    return;
  }
  handle(message_);
}

void PlayerClient::handle(const protocol::Message& message) {
  ++stats_.datagrams;
  world_.on_message(message);
  std::visit(
      [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, protocol::InitReply>) {
          connected_ = true;
          log_->info("connected as {} {} ({} side), play mode {}", options_.team_name, m.unum,
                     m.side == protocol::Side::kLeft ? "left" : "right", m.play_mode);
          brain_.on_connected(m, world_);
        } else if constexpr (std::is_same_v<T, protocol::ServerParamMsg>) {
          if (m.params.synch_mode) set_synchronous();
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
      message);
  if (!std::holds_alternative<protocol::InitReply>(message)) brain_.on_message(message, world_);
  if (std::holds_alternative<protocol::Think>(message)) {
    set_synchronous();
    act(true);
  } else if (std::holds_alternative<protocol::SenseBody>(message) && !synchronous_) {
    act(false);  // real-time servers: one decision per cycle, as soon as the cycle's sense_body is in
  }
  if (observe_) observe_(message, world_);
}

bool PlayerClient::poll_one() {
  if (stop_) return false;
  const protocol::Message* decoded = nullptr;
  if (!channel_.try_receive_message(buffer_, decoded)) return false;
  if (decoded != nullptr)
    handle(*decoded);
  else
    handle(std::string_view(buffer_));
  return true;
}

int PlayerClient::poll() {
  int n = 0;
  while (poll_one()) ++n;
  return n;
}

void PlayerClient::stop(bool say_bye) {
  if (say_bye && !stop_) {
    protocol::CommandWriter w;
    send(w.bye().view());
  }
  stop_ = true;
}

RunResult PlayerClient::run(const RunControl& control) {
  start();
  const auto timeout = options_.server_timeout;
  const auto wait = std::min(control.check_every, timeout);
  const auto ms = [](std::chrono::milliseconds d) {
    return d.count() % 1000 == 0 ? std::to_string(d.count() / 1000) + " s" : std::to_string(d.count()) + " ms";
  };
  auto last_heard = std::chrono::steady_clock::now();
  while (true) {
    if (stop_ || (control.stop != nullptr && control.stop->load())) return {RunResult::Reason::kStopped, "stopped"};
    if (control.max_decisions >= 0 && stats_.decisions >= control.max_decisions)
      return {RunResult::Reason::kCycleLimit, "cycle limit"};
    if (!channel_.is_open()) {
      log_->info("the server closed the connection");
      return {RunResult::Reason::kChannelClosed, "the server closed the connection"};
    }
    if (!channel_.receive(buffer_, wait)) {
      if (std::chrono::steady_clock::now() - last_heard < timeout || !channel_.is_open()) continue;
      if (!connected_)
        return {RunResult::Reason::kNoReply, "no reply from the server to " + init_text() + " within " + ms(timeout)};
      const std::string text = "server went away: no datagram for " + ms(timeout);
      log_->info("{}", text);
      return {RunResult::Reason::kServerGone, text};
    }
    last_heard = std::chrono::steady_clock::now();
    handle(std::string_view(buffer_));
    if (!connected_ && !refusal_.empty())
      return {RunResult::Reason::kRefused, "the server refused the connection: " + refusal_};
  }
}

}  // namespace rcss::client
