// KeepawayEnv: the learner's policy hands each decision to the caller; the match runs on a helper thread in turns.
#include "trainer/inprocess/keepaway_env.hpp"

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <span>
#include <stdexcept>
#include <thread>

#include "keepaway_agent/policy.hpp"
#include "trainer/classic_setup.hpp"

namespace trainer::inprocess {

/// Strict turn-taking: exactly one of the caller and the match thread runs at any time.
struct KeepawayEnv::Shared {
  enum class Event { kNone, kDecision, kEpisodeEnd, kTruncated, kFailed };

  std::mutex m;
  std::condition_variable cv;
  bool caller_turn = false;
  bool abort = false;
  Event event = Event::kNone;
  std::vector<double> features;  ///< of the last decision
  int cycle = -1;                ///< cycle of the event
  int decider = 0;               ///< the keeper a decision is for
  int action = 0;                ///< the caller's answer to a decision
  std::string error;
  bool pending = false;            ///< caller side: a decision waits for step()
  bool in_flight = false;          ///< caller side: step_async() handed over, step_wait() not yet called
  bool resetting = false;          ///< caller side: reset_async() started the match, reset_wait() not yet called
  int last_cycle = -1;             ///< caller side: cycle of the previous decision
  std::vector<int> last_cycle_of;  ///< caller side: per uniform number, cycle of its previous decision (-1: none)
  std::thread thread;

  // Match thread only.
  const InProcessMatch* match = nullptr;
  int known_episodes = 0;
  int truncated_episode = 0;

  /// Match thread: publish an event and wait for the caller; false when the caller aborted the match.
  bool hand_over(Event e, int at_cycle) {
    std::unique_lock lock(m);
    event = e;
    cycle = at_cycle;
    caller_turn = true;
    cv.notify_all();
    cv.wait(lock, [&] { return !caller_turn; });
    return !abort;
  }
  /// Caller: wait for the match thread's first event.
  Event wait_event() {
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return caller_turn; });
    return event;
  }
  /// Caller: let the match thread run until its next event.
  Event resume() {
    release();
    return wait_event();
  }
  /// Caller: let the match thread run; wait_event() waits for its next event.
  void release() {
    std::unique_lock lock(m);
    caller_turn = false;
    cv.notify_all();
  }
  /// Match thread: report an episode end not reported yet; false when aborted.
  bool report_episode_end() {
    const auto& sim = match->server().simulation();
    if (sim.episodes_ended() <= known_episodes) return true;
    known_episodes = sim.episodes_ended();
    return hand_over(Event::kEpisodeEnd, sim.state().keepaway.episode_start);
  }
};

namespace {

using Shared = KeepawayEnv::Shared;

/// The learner's policy: each choice comes from the caller of KeepawayEnv::step.
class ExternalPolicy final : public keepaway::Policy {
 public:
  ExternalPolicy(std::shared_ptr<Shared> shared, int unum) : shared_(std::move(shared)), unum_(unum) {}
  int choose(std::span<const double> features, std::mt19937_64&) override {
    Shared& s = *shared_;
    if (s.abort || !s.report_episode_end()) return 0;
    s.features.assign(features.begin(), features.end());
    s.decider = unum_;
    if (!s.hand_over(Shared::Event::kDecision, s.match->server().simulation().state().time)) return 0;
    return s.action;
  }
  std::string name() const override { return "external"; }

 private:
  std::shared_ptr<Shared> shared_;
  int unum_;
};

void run_match(const std::shared_ptr<Shared>& shared, MatchOptions options, long cap) {
  Shared& s = *shared;
  try {
    InProcessMatch match(std::move(options));
    s.match = &match;
    long cycles_without_decision = 0;
    int last_decision = -1;
    while (!s.abort) {
      match.advance();
      if (!s.report_episode_end()) break;
      const auto& st = match.server().simulation().state();
      if (st.keepaway.counted && st.time - st.keepaway.episode_start >= cap &&
          s.truncated_episode != st.keepaway.episode) {
        s.truncated_episode = st.keepaway.episode;
        if (!s.hand_over(Shared::Event::kTruncated, st.time)) break;
      }
      if (s.cycle != last_decision) {
        last_decision = s.cycle;
        cycles_without_decision = 0;
      } else if (++cycles_without_decision > 20 * cap) {
        throw std::runtime_error("the learning keeper made no decision in " + std::to_string(20 * cap) + " cycles");
      }
    }
  } catch (const std::exception& e) {
    std::unique_lock lock(s.m);
    s.match = nullptr;
    s.error = e.what();
    s.event = Shared::Event::kFailed;
    s.caller_turn = true;
    s.cv.notify_all();
    return;
  }
  s.match = nullptr;
}

}  // namespace

KeepawayEnv::KeepawayEnv(EnvOptions options) : options_(std::move(options)) {
  learners_ = options_.learners.empty() ? std::vector<int>{options_.learner_unum} : options_.learners;
  std::sort(learners_.begin(), learners_.end());
  for (std::size_t i = 0; i < learners_.size(); ++i) {
    if (learners_[i] < 1 || learners_[i] > options_.setup.keepers)
      throw std::invalid_argument("learners must be in 1..keepers");
    if (i > 0 && learners_[i] == learners_[i - 1]) throw std::invalid_argument("a learner is named twice");
  }
  if (options_.max_episode_cycles < 1) throw std::invalid_argument("max_episode_cycles must be >= 1");
  (void)build_match_params(options_.setup);
  cycle_s_ = cycle_seconds(classic_server_tokens(options_.setup));
}

KeepawayEnv::~KeepawayEnv() { stop_match(); }

void KeepawayEnv::stop_match() {
  if (!shared_) return;
  {
    std::unique_lock lock(shared_->m);
    shared_->abort = true;
    shared_->caller_turn = false;
    shared_->cv.notify_all();
  }
  if (shared_->thread.joinable()) shared_->thread.join();
  shared_.reset();
}

int KeepawayEnv::decision_cycle() const { return shared_ && shared_->pending ? shared_->last_cycle : -1; }

int KeepawayEnv::decider() const { return shared_ && shared_->pending ? shared_->decider : 0; }

EnvFrame KeepawayEnv::frame() const {
  // The caller's turn: the match thread waits, so its state can be read.
  if (!shared_ || shared_->in_flight || shared_->resetting || !shared_->match)
    throw std::logic_error("KeepawayEnv::frame without a match (call reset())");
  const auto& sim = shared_->match->server().simulation();
  const auto& st = sim.state();
  EnvFrame f;
  f.cycle = st.time;
  f.ball_x = st.ball.pos.x;
  f.ball_y = st.ball.pos.y;
  f.region_length_m = shared_->match->params().server.keepaway_length;
  f.region_width_m = shared_->match->params().server.keepaway_width;
  for (const auto& p : st.players) {
    if (!p.enabled) continue;
    f.players.push_back({p.side == minisim::Side::kLeft, p.unum, p.pos.x, p.pos.y, p.body_deg});
  }
  return f;
}

std::vector<double> KeepawayEnv::reset(std::uint64_t seed) {
  reset_async(seed);
  return reset_wait();
}

void KeepawayEnv::reset_async(std::uint64_t seed) {
  stop_match();
  reset_seed_ = seed;
  shared_ = std::make_shared<Shared>();
  MatchOptions mo;
  mo.setup = options_.setup;
  mo.setup.seed = seed;
  const KeeperPolicyFactory others = options_.other_keepers;
  const std::vector<int> learners = learners_;
  const int k = options_.setup.keepers, t = options_.setup.takers;
  std::weak_ptr<Shared> weak = shared_;
  mo.keeper_policy = [weak, others, learners, k, t](int unum) -> std::unique_ptr<keepaway::Policy> {
    if (std::binary_search(learners.begin(), learners.end(), unum))
      return std::make_unique<ExternalPolicy>(weak.lock(), unum);
    if (others) return others(unum);
    return std::make_unique<keepaway::HandCodedPolicy>(k, t);
  };
  shared_->thread = std::thread(run_match, shared_, std::move(mo), options_.max_episode_cycles);
  shared_->resetting = true;
}

std::vector<double> KeepawayEnv::reset_wait() {
  if (!shared_ || !shared_->resetting) throw std::logic_error("KeepawayEnv::reset_wait without a reset_async");
  shared_->resetting = false;
  for (Shared::Event e = shared_->wait_event();; e = shared_->resume()) {
    if (e == Shared::Event::kFailed) {
      throw std::runtime_error("keepaway env (seed " + std::to_string(reset_seed_) + "): " + shared_->error);
    }
    if (e == Shared::Event::kDecision) break;
  }
  shared_->pending = true;
  shared_->last_cycle = shared_->cycle;
  const int slots = options_.setup.keepers + 1;  // uniform numbers 1..n
  shared_->last_cycle_of.assign(static_cast<std::size_t>(slots), -1);
  shared_->last_cycle_of[static_cast<std::size_t>(shared_->decider)] = shared_->cycle;
  return shared_->features;
}

StepResult KeepawayEnv::step(int action) {
  step_async(action);
  return step_wait();
}

void KeepawayEnv::step_async(int action) {
  if (!shared_ || !shared_->pending || shared_->in_flight) {
    throw std::logic_error("KeepawayEnv::step without a pending decision: call reset()");
  }
  if (action < 0 || action >= action_count()) {
    throw std::out_of_range("action " + std::to_string(action) + " is out of range (allowed: 0.." +
                            std::to_string(action_count() - 1) + ")");
  }
  shared_->action = action;
  shared_->in_flight = true;
  shared_->release();
}

StepResult KeepawayEnv::step_wait() {
  if (!shared_ || !shared_->in_flight) throw std::logic_error("KeepawayEnv::step_wait without a step_async");
  Shared& s = *shared_;
  const Shared::Event e = s.wait_event();
  s.in_flight = false;
  if (e == Shared::Event::kFailed) {
    s.pending = false;
    throw std::runtime_error("keepaway env: " + s.error);
  }
  StepResult r;
  r.observation = s.features;
  r.terminated = e == Shared::Event::kEpisodeEnd;
  r.truncated = e == Shared::Event::kTruncated;
  s.pending = e == Shared::Event::kDecision;
  if (s.pending) {
    r.decider = s.decider;
    int& last = s.last_cycle_of[static_cast<std::size_t>(s.decider)];
    if (last >= 0) r.rewards.emplace_back(s.decider, (s.cycle - last) * cycle_s_);
    last = s.cycle;
  } else {
    for (int u : learners_) {
      const int last = s.last_cycle_of[static_cast<std::size_t>(u)];
      if (last >= 0) r.rewards.emplace_back(u, (s.cycle - last) * cycle_s_);
    }
  }
  for (const auto& [u, x] : r.rewards) r.reward += x;
  s.last_cycle = s.cycle;
  return r;
}

}  // namespace trainer::inprocess
