// SMDP Sarsa(lambda) with hashed tile coding and replacing traces.
#include "keepaway_agent/sarsa_learner.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace keepaway {

SarsaLearner::SarsaLearner(TileCodingLayout layout, SarsaParams params) : coder_(std::move(layout)), params_(params) {
  auto in01 = [](double x) { return x >= 0.0 && x <= 1.0; };
  if (!(params_.alpha > 0.0) || !std::isfinite(params_.alpha))
    throw std::invalid_argument("sarsa: alpha must be positive");
  if (!in01(params_.gamma) || !in01(params_.lambda) || !in01(params_.epsilon)) {
    throw std::invalid_argument("sarsa: gamma, lambda and epsilon must be within [0, 1]");
  }
  if (!(params_.min_trace > 0.0) || params_.min_trace > 1.0)
    throw std::invalid_argument("sarsa: min_trace must be in (0, 1]");
  weights_.assign(coder_.layout().memory, 0.0);
  tiles_.resize(static_cast<std::size_t>(coder_.layout().actions) *
                static_cast<std::size_t>(coder_.tiles_per_action()));
  q_.assign(static_cast<std::size_t>(coder_.layout().actions), 0.0);
}

void SarsaLearner::set_weights(std::vector<double> w) {
  if (w.size() != weights_.size()) {
    throw std::invalid_argument("sarsa: " + std::to_string(w.size()) + " weights for a memory of " +
                                std::to_string(weights_.size()));
  }
  weights_ = std::move(w);
}

void SarsaLearner::load_tiles(std::span<const double> state) {
  const auto per = static_cast<std::size_t>(coder_.tiles_per_action());
  for (int a = 0; a < coder_.layout().actions; ++a) {
    coder_.active_tiles(state, a, std::span<std::uint32_t>(tiles_).subspan(static_cast<std::size_t>(a) * per, per));
  }
  for (int a = 0; a < coder_.layout().actions; ++a) q_[static_cast<std::size_t>(a)] = value(a);
}

double SarsaLearner::value(int action) const {
  const auto per = static_cast<std::size_t>(coder_.tiles_per_action());
  double q = 0.0;
  for (std::size_t k = 0; k < per; ++k) q += weights_[tiles_[static_cast<std::size_t>(action) * per + k]];
  return q;
}

std::vector<double> SarsaLearner::values(std::span<const double> state) const {
  std::vector<std::uint32_t> t(static_cast<std::size_t>(coder_.tiles_per_action()));
  std::vector<double> out;
  for (int a = 0; a < coder_.layout().actions; ++a) {
    coder_.active_tiles(state, a, t);
    double q = 0.0;
    for (auto f : t) q += weights_[f];
    out.push_back(q);
  }
  return out;
}

int SarsaLearner::select(std::mt19937_64& rng, bool learn) const {
  const int n = coder_.layout().actions;
  if (learn && params_.epsilon > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng) < params_.epsilon) {
    return std::uniform_int_distribution<int>(0, n - 1)(rng);
  }
  int best = 0, ties = 1;
  for (int a = 1; a < n; ++a) {
    const double v = q_[static_cast<std::size_t>(a)], b = q_[static_cast<std::size_t>(best)];
    if (v > b) {
      best = a;
      ties = 1;
    } else if (v == b && std::uniform_int_distribution<int>(0, ties++)(rng) == 0) {
      best = a;  // reservoir choice: each of the tied actions with the same chance
    }
  }
  return best;
}

int SarsaLearner::start_episode(std::span<const double> state, std::mt19937_64& rng, bool learn) {
  load_tiles(state);
  last_action_ = select(rng, learn);
  if (learn) {
    decay_traces(0.0);
    const auto per = static_cast<std::size_t>(coder_.tiles_per_action());
    for (std::size_t k = 0; k < per; ++k) set_trace(tiles_[static_cast<std::size_t>(last_action_) * per + k], 1.0);
  }
  return last_action_;
}

int SarsaLearner::step(double reward, std::span<const double> state, std::mt19937_64& rng, bool learn) {
  if (!in_episode()) return start_episode(state, rng, learn);
  double delta = reward - q_[static_cast<std::size_t>(last_action_)];
  load_tiles(state);
  const int next = select(rng, learn);
  last_action_ = next;
  if (!learn) return next;
  delta += params_.gamma * q_[static_cast<std::size_t>(next)];
  update(delta);
  q_[static_cast<std::size_t>(next)] = value(next);
  decay_traces(params_.gamma * params_.lambda);
  // Replacing traces: the other actions' tiles of this state lose theirs, the chosen action's are set to 1.
  const auto per = static_cast<std::size_t>(coder_.tiles_per_action());
  for (int a = 0; a < coder_.layout().actions; ++a) {
    if (a == next) continue;
    for (std::size_t k = 0; k < per; ++k) clear_trace(tiles_[static_cast<std::size_t>(a) * per + k]);
  }
  for (std::size_t k = 0; k < per; ++k) set_trace(tiles_[static_cast<std::size_t>(next) * per + k], 1.0);
  return next;
}

void SarsaLearner::end_episode(double reward, bool learn) {
  if (learn && in_episode()) update(reward - q_[static_cast<std::size_t>(last_action_)]);
  last_action_ = -1;
}

void SarsaLearner::update(double delta) {
  const double step = delta * params_.alpha / coder_.tiles_per_action();
  for (auto f : nonzero_) weights_[f] += step * traces_[f];
  ++updates_;
}

void SarsaLearner::decay_traces(double factor) {
  for (std::size_t i = nonzero_.size(); i-- > 0;) {
    const auto f = nonzero_[i];
    traces_[f] *= factor;
    if (traces_[f] < params_.min_trace) clear_trace(f);
  }
}

void SarsaLearner::set_trace(std::uint32_t f, double value) {
  if (traces_.empty()) {
    traces_.assign(weights_.size(), 0.0);
    slot_.assign(weights_.size(), -1);
  }
  if (slot_[f] < 0) {
    slot_[f] = static_cast<std::int32_t>(nonzero_.size());
    nonzero_.push_back(f);
  }
  traces_[f] = value;
}

void SarsaLearner::clear_trace(std::uint32_t f) {
  if (traces_.empty() || slot_[f] < 0) return;
  const auto at = static_cast<std::size_t>(slot_[f]);
  const auto last = nonzero_.back();
  nonzero_[at] = last;
  slot_[last] = static_cast<std::int32_t>(at);
  nonzero_.pop_back();
  slot_[f] = -1;
  traces_[f] = 0.0;
}

}  // namespace keepaway
