// InProcessMatch: per-client reply queues, connection in player order, and the poll / deliver lockstep loop.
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

/// Replies queued per client (player clients are 1..n+m), kept in send order; buffers are reused. With typed sees a
/// see or sense_body is queued as its decoded record.
class InProcessMatch::QueueOutbox final : public minisim::server::Outbox {
 public:
  /// One queued message: its text, or (typed) a decoded see or sense_body.
  struct Item {
    std::string text;
    bool typed = false;
    rcss::protocol::Message message;
  };
  /// `typed`: sees and sense_bodies go as records; `keep_text`: a record also carries the text it stands for (for
  /// on_delivery).
  QueueOutbox(std::size_t players, bool typed, bool keep_text)
      : queues_(players), typed_(typed), keep_text_(keep_text) {}
  void send(ClientId client, std::string_view text) override {
    if (Item* item = next_(client)) {
      item->typed = false;
      item->text.assign(text);
    }
  }
  bool send_see(ClientId client, const minisim::VisualSensation& see, int version) override {
    Item* item = typed_slot_(client);
    if (item == nullptr) return false;
    auto* record = std::get_if<rcss::protocol::See>(&item->message);
    if (record == nullptr) record = &item->message.emplace<rcss::protocol::See>();  // later sees reuse its vectors
    if (!minisim::server::decoded_see(see, version, *record)) return false;
    if (keep_text_) {
      item->text.clear();
      minisim::server::encode_see(see, version, item->text);
    }
    commit_typed_(client);
    return true;
  }
  bool send_sense_body(ClientId client, const minisim::BodySensation& body, int version) override {
    Item* item = typed_slot_(client);
    if (item == nullptr) return false;
    auto* record = std::get_if<rcss::protocol::SenseBody>(&item->message);
    if (record == nullptr) record = &item->message.emplace<rcss::protocol::SenseBody>();
    minisim::server::decoded_sense_body(body, version, *record);
    if (keep_text_) {
      item->text.clear();
      minisim::server::encode_sense_body(body, version, item->text);
    }
    commit_typed_(client);
    return true;
  }
  void drop(ClientId) override {}
  /// Any datagram waiting?
  bool pending() const { return pending_ > 0; }
  /// Moves client `index`'s datagrams out of its queue (swapped into delivered(), so both keep their buffers);
  /// returns their count.
  std::size_t take(std::size_t index) {
    Queue& q = queues_[index];
    const std::size_t n = q.size;
    delivering_.swap(q.items);
    q.size = 0;
    pending_ -= n;
    return n;
  }
  /// Message k of the last take().
  const Item& delivered(std::size_t k) const { return delivering_[k]; }

 private:
  struct Queue {
    std::vector<Item> items;
    std::size_t size = 0;
  };
  /// The next free item of a player's queue for a typed message (not yet queued), or null when not typed.
  Item* typed_slot_(ClientId client) {
    if (!typed_ || client == 0 || client > queues_.size()) return nullptr;
    Queue& q = queues_[client - 1];
    if (q.size == q.items.size()) q.items.emplace_back();
    return &q.items[q.size];
  }
  void commit_typed_(ClientId client) {
    Queue& q = queues_[client - 1];
    q.items[q.size++].typed = true;
    ++pending_;
  }
  Item* next_(ClientId client) {
    if (client == 0 || client > queues_.size()) return nullptr;  // the trainer's replies are not needed
    Queue& q = queues_[client - 1];
    if (q.size == q.items.size()) q.items.emplace_back();
    ++pending_;
    return &q.items[q.size++];
  }
  std::vector<Queue> queues_;
  bool typed_;
  bool keep_text_;
  std::vector<Item> delivering_;
  std::size_t pending_ = 0;
};

InProcessMatch::InProcessMatch(MatchOptions options)
    : options_(std::move(options)), params_(build_match_params(options_.setup)) {
  const MatchSetup& s = options_.setup;
  auto log = options_.logger ? options_.logger : silent_logger();
  const int players = s.keepers + s.takers;
  outbox_ = std::make_unique<QueueOutbox>(static_cast<std::size_t>(players), options_.typed_messages,
                                          static_cast<bool>(options_.on_delivery));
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
    auto agent = std::make_unique<keepaway::KeepawayAgent>(c, std::move(placeholder), rng, log);
    if (c.role == keepaway::Role::kKeeper) agent->set_policy_factory(factory);
    agents_.push_back(std::move(agent));
  }
}

InProcessMatch::~InProcessMatch() = default;

void InProcessMatch::pump() {
  while (outbox_->pending()) {
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      const std::size_t n = outbox_->take(i);
      const auto client = static_cast<ClientId>(i + 1);
      for (std::size_t k = 0; k < n; ++k) {
        replies_.clear();
        const QueueOutbox::Item& item = outbox_->delivered(k);
        if (item.typed) {
          agents_[i]->on_message(item.message, replies_);
        } else {
          agents_[i]->on_datagram(item.text, replies_);
        }
        if (options_.on_delivery)
          options_.on_delivery(static_cast<int>(i), item.text, item.typed ? &item.message : nullptr, replies_);
        for (const auto& r : replies_) server_->receive(ClientKind::kPlayer, client, r, now_ms_);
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
      keepaway::match_join_gaps(options_.join_cycles, options_.setup.seed, static_cast<int>(agents_.size()));
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    server_->receive(ClientKind::kPlayer, static_cast<ClientId>(i + 1), agents_[i]->init_command(), now_ms_);
    pump();
    if (!agents_[i]->initialised())
      throw std::runtime_error("in-process match: player " + std::to_string(i + 1) + " was refused");
    // The gap before the next player; after the last one play starts (as the process evaluator and the UDP chain do).
    for (int c = 0; i + 1 < agents_.size() && c < gaps[i]; ++c) {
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
