// InProcessMatch: the players' channels, connection in player order, and the poll / deliver lockstep loop.
#include "trainer/inprocess/in_process_match.hpp"

#include <algorithm>

#include <spdlog/sinks/null_sink.h>

#include <fstream>
#include <stdexcept>

#include "keepaway_agent/join_gaps.hpp"
#include "minisim/server/decoded_sensations.hpp"
#include "minisim/server/encoders.hpp"
#include "trainer/classic_setup.hpp"

namespace trainer::inprocess {
namespace {

using minisim::server::ClientId;
using minisim::server::ClientKind;

constexpr ClientId kTrainerClient = 1000;  ///< the driver's own trainer session (sends (start))

std::shared_ptr<spdlog::logger> silent_logger() {
  auto l = std::make_shared<spdlog::logger>("inprocess", std::make_shared<spdlog::sinks::null_sink_mt>());
  l->set_level(spdlog::level::off);
  return l;
}

}  // namespace

/// The server's replies, written into the players' channels (player clients are 1..n+m). With typed sees a see or
/// sense_body is queued as its decoded record (with its text too when `keep_text`, for on_delivery).
class InProcessMatch::ChannelOutbox final : public minisim::server::Outbox {
 public:
  ChannelOutbox(std::vector<std::unique_ptr<PlayerChannel>>& channels, bool typed, bool keep_text)
      : channels_(channels), typed_(typed), keep_text_(keep_text) {}
  void send(ClientId client, std::string_view text) override {
    if (PlayerChannel* ch = channel_(client)) {
      ch->slot().text.assign(text);
      ch->push(false);
    }
  }
  bool send_see(ClientId client, const minisim::VisualSensation& see, int version) override {
    PlayerChannel* ch = typed_ ? channel_(client) : nullptr;
    if (ch == nullptr) return false;
    PlayerChannel::Item& item = ch->slot();
    auto* record = std::get_if<rcss::protocol::See>(&item.message);
    if (record == nullptr) record = &item.message.emplace<rcss::protocol::See>();  // later sees reuse its vectors
    if (!minisim::server::decoded_see(see, version, *record)) return false;
    if (keep_text_) {
      item.text.clear();
      minisim::server::encode_see(see, version, item.text);
    }
    ch->push(true);
    return true;
  }
  bool send_sense_body(ClientId client, const minisim::BodySensation& body, int version) override {
    PlayerChannel* ch = typed_ ? channel_(client) : nullptr;
    if (ch == nullptr) return false;
    PlayerChannel::Item& item = ch->slot();
    auto* record = std::get_if<rcss::protocol::SenseBody>(&item.message);
    if (record == nullptr) record = &item.message.emplace<rcss::protocol::SenseBody>();
    minisim::server::decoded_sense_body(body, version, *record);
    if (keep_text_) {
      item.text.clear();
      minisim::server::encode_sense_body(body, version, item.text);
    }
    ch->push(true);
    return true;
  }
  void drop(ClientId) override {}

 private:
  /// The player's channel; null for the trainer, whose replies are not needed.
  PlayerChannel* channel_(ClientId client) {
    return client == 0 || client > channels_.size() ? nullptr : channels_[client - 1].get();
  }
  std::vector<std::unique_ptr<PlayerChannel>>& channels_;
  bool typed_;
  bool keep_text_;
};

InProcessMatch::InProcessMatch(MatchOptions options)
    : options_(std::move(options)), params_(build_match_params(options_.setup)) {
  const MatchSetup& s = options_.setup;
  auto log = options_.logger ? options_.logger : silent_logger();
  const int players = s.keepers + s.takers;
  for (int i = 0; i < players; ++i) channels_.push_back(std::make_unique<PlayerChannel>());
  outbox_ =
      std::make_unique<ChannelOutbox>(channels_, options_.typed_messages, static_cast<bool>(options_.on_delivery));
  minisim::server::ServerOptions so;
  so.max_episodes = 0;  // run() decides when to stop
  if (options_.paired_episodes) so.episode_reseed = match_stream_seed(s.seed, "episodes");
  server_ = std::make_unique<minisim::server::Server>(params_, match_stream_seed(s.seed, "server"), so, *outbox_, log);
  kwy_log_ = std::make_shared<minisim::EpisodeLog>(kwy_stream_);
  server_->set_episode_log(kwy_log_);
  if (!options_.kwy_path.empty()) {
    kwy_file_ = std::make_unique<std::ofstream>(options_.kwy_path, std::ios::trunc);
    if (!*kwy_file_) throw std::invalid_argument("cannot open the keepaway log " + options_.kwy_path);
  }
  const KeeperPolicyFactory factory =
      options_.keeper_policy ? options_.keeper_policy : KeeperPolicyFactory([k = s.keepers, t = s.takers](int) {
        return std::unique_ptr<keepaway::Policy>(std::make_unique<keepaway::HandCodedPolicy>(k, t));
      });
  for (int i = 0; i < players; ++i) {
    keepaway::AgentConfig c;
    c.role = i < s.keepers ? keepaway::Role::kKeeper : keepaway::Role::kTaker;
    c.keepers = s.keepers;
    c.takers = s.takers;
    c.team = i < s.keepers ? "keepers" : "takers";
    c.version = s.protocol_version;
    std::unique_ptr<keepaway::Policy> placeholder;
    if (c.role == keepaway::Role::kKeeper) placeholder = std::make_unique<keepaway::HoldPolicy>();
    std::mt19937_64 rng(match_stream_seed(s.seed, agent_stream_name(s, i)));
    auto player = std::make_unique<keepaway::KeepawayPlayer>(*channels_[static_cast<std::size_t>(i)], c,
                                                             std::move(placeholder), rng, log);
    if (c.role == keepaway::Role::kKeeper) player->agent.set_policy_factory(factory);
    players_.push_back(std::move(player));
  }
}

InProcessMatch::~InProcessMatch() = default;

void InProcessMatch::forward(std::size_t index) {
  PlayerChannel& ch = *channels_[index];
  for (const auto& d : ch.sent()) server_->receive(ClientKind::kPlayer, static_cast<ClientId>(index + 1), d, now_ms_);
  ch.clear_sent();
}

// Each pass gives every player what was queued for it when its turn came (replies the server queues meanwhile wait
// for the next pass), as the players of a UDP match each read their socket.
void InProcessMatch::pump() {
  bool any = true;
  while (any) {
    any = false;
    for (std::size_t i = 0; i < players_.size(); ++i) {
      PlayerChannel& ch = *channels_[i];
      for (std::size_t n = ch.waiting(); n > 0; --n) {
        any = true;
        players_[i]->client.poll_one();
        if (options_.on_delivery) {
          const PlayerChannel::Item& item = ch.last();
          options_.on_delivery(static_cast<int>(i), item.text, item.typed ? &item.message : nullptr, ch.sent());
        }
        forward(i);
      }
    }
  }
}

void InProcessMatch::connect_all() {
  started_ = true;
  // keepaway_start -1: a trainer holds the server (eye on: every cycle waits for its (done)) while the players join,
  // then starts play, as the process evaluator's and the golden test's trainer do over UDP.
  const bool held = params_.server.keepaway_start < 0;
  auto trainer = [&](const std::string& text) {
    server_->receive(ClientKind::kTrainer, kTrainerClient, text, now_ms_);
  };
  if (held) {
    trainer("(init (version " + std::to_string(options_.setup.protocol_version) + "))");
    trainer("(eye on)");
    server_->poll(now_ms_);
  }
  // Players in order (keepers first: the first team joins the left side), each handshake completed before the next.
  const std::vector<int> gaps =
      keepaway::match_join_gaps(options_.join_cycles, options_.setup.seed, static_cast<int>(players_.size()));
  for (std::size_t i = 0; i < players_.size(); ++i) {
    players_[i]->client.start();
    forward(i);
    pump();
    if (!players_[i]->client.connected())
      throw std::runtime_error("in-process match: player " + std::to_string(i + 1) + " was refused");
    // The gap before the next player; after the last one play starts (as the process evaluator and the UDP chain do).
    for (int c = 0; i + 1 < players_.size() && c < gaps[i]; ++c) {
      if (held) trainer("(done)");
      // Before the clock starts the server paces its cycles (rcssserver's 50 ms per think): wait as it asks.
      const auto before = server_->stats().cycles;
      for (int tries = 0; tries < 3 && server_->stats().cycles == before; ++tries) {
        const std::int64_t next = server_->poll(now_ms_);
        pump();
        now_ms_ = std::max(next, now_ms_ + 1);
      }
    }
  }
  if (held) {
    trainer("(start)");
    trainer("(eye off)");
    trainer("(done)");
    pump();
  }
}

void InProcessMatch::collect_episodes() {
  const int ended = server_->simulation().episodes_ended();
  if (ended == episodes_seen_ && kwy_stream_.tellp() == 0) return;
  std::string fresh = kwy_stream_.str();
  kwy_stream_.str(std::string());
  kwy_stream_.clear();
  if (fresh.empty()) return;
  kwy_text_ += fresh;
  if (kwy_file_) *kwy_file_ << fresh << std::flush;  // the same bytes the server's .kwy file would get
  for (auto& e : parse_kwy_text(fresh)) episodes_.push_back(e);
  episodes_seen_ = ended;
}

bool InProcessMatch::advance() {
  if (!started_) connect_all();
  const std::int64_t next = server_->poll(now_ms_);
  pump();
  collect_episodes();
  // Synchronous cycles follow each other at once (a nominal 1 ms apart); a wait the server asks for is skipped.
  now_ms_ = next > now_ms_ ? next : now_ms_ + 1;
  return !server_->finished();
}

const std::vector<EpisodeRecord>& InProcessMatch::run(int episodes) {
  const long cap = options_.max_cycles > 0 ? options_.max_cycles : 20000L + 5000L * episodes;
  const std::int64_t first = cycles();
  while (static_cast<int>(episodes_.size()) < episodes) {
    if (cycles() - first > cap) {
      throw std::runtime_error("in-process match (seed " + std::to_string(options_.setup.seed) +
                               "): " + std::to_string(episodes_.size()) + " of " + std::to_string(episodes) +
                               " episodes after " + std::to_string(cap) + " cycles");
    }
    advance();
  }
  return episodes_;
}

std::vector<double> play_episode_durations_s(MatchOptions options, int episodes) {
  const double cycle_s = cycle_seconds(classic_server_tokens(options.setup));
  InProcessMatch match(std::move(options));
  const auto& records = match.run(episodes);
  std::vector<double> durations;
  durations.reserve(static_cast<std::size_t>(episodes));
  for (int e = 0; e < episodes; ++e) durations.push_back(records[static_cast<std::size_t>(e)].duration * cycle_s);
  return durations;
}

std::vector<EpisodeRecord> parse_kwy_text(const std::string& text) {
  std::vector<EpisodeRecord> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    EpisodeRecord r;
    std::string reason;
    if (!(f >> r.episode >> r.start >> r.end >> r.duration >> reason) || reason.size() != 1) {
      throw std::invalid_argument("malformed .kwy line: " + line);
    }
    r.reason = reason[0];
    out.push_back(r);
  }
  return out;
}

}  // namespace trainer::inprocess
