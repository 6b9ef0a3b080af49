// The sarsa:FILE keeper policy: load, choose (start / step), learn at episode ends, save.
#include "keepaway_agent/sarsa_policy.hpp"

#include <spdlog/spdlog.h>

namespace keepaway {

namespace {

SarsaWeightsFile header_for(const std::filesystem::path& path, int keepers, int takers, bool learn, int uniform) {
  const std::string source = path.string();
  if (!std::filesystem::exists(path)) {
    if (!learn)
      throw PolicyFileError(source, "does not exist (learn weights first: --learn, or build/bin/learn_sarsa)");
    return classic_sarsa_file(keepers, takers);
  }
  SarsaWeightsFile f = load_sarsa_file(path);
  if (f.keepers != keepers || f.takers != takers) {
    throw PolicyFileError(source, "holds " + std::to_string(f.keepers) + "v" + std::to_string(f.takers) +
                                      " weights, the match is " + std::to_string(keepers) + "v" +
                                      std::to_string(takers));
  }
  if (!learn && !find_table(f, uniform))
    throw PolicyFileError(source, "has no table for keeper " + std::to_string(uniform));
  return f;
}

}  // namespace

SarsaPolicy::SarsaPolicy(std::filesystem::path path, int keepers, int takers, int uniform, const PolicyOptions& options)
    : path_(std::move(path)),
      uniform_(uniform),
      options_(options),
      header_(header_for(path_, keepers, takers, options.learn, uniform)),
      learner_(header_.layout, header_.params) {
  if (options_.save_every_episodes < 1) throw std::invalid_argument("sarsa: save_every_episodes must be at least 1");
  if (const SarsaTable* t = find_table(header_, uniform)) {
    learner_.set_weights(dense_weights(*t, header_.layout.memory));
    episodes_ = t->episodes;
    updates_before_ = t->updates;
  }
  header_.tables.clear();  // the header only: other keepers' tables are re-read at each save
}

SarsaPolicy::~SarsaPolicy() {
  try {
    flush();
  } catch (const std::exception& e) {
    spdlog::error("sarsa: keeper {} could not save its weights: {}", uniform_, e.what());
  }
}

int SarsaPolicy::choose(std::span<const double> features, std::mt19937_64& rng) {
  const bool learn = options_.learn;
  int action = 0;
  if (learner_.in_episode()) {
    action = learner_.step(pending_reward_.value_or(0.0), features, rng, learn);
  } else {
    action = learner_.start_episode(features, rng, learn);
  }
  pending_reward_.reset();
  return action;
}

void SarsaPolicy::on_episode_end(double reward_s) {
  if (!learner_.in_episode()) return;
  learner_.end_episode(reward_s, options_.learn);
  pending_reward_.reset();
  if (!options_.learn) return;
  ++episodes_;
  dirty_ = true;
  if (++unsaved_episodes_ >= options_.save_every_episodes) flush();
}

void SarsaPolicy::flush() {
  if (!dirty_) return;
  save_sarsa_table(path_, header_,
                   make_sarsa_table(uniform_, episodes_, updates_before_ + learner_.updates(), learner_.weights()));
  dirty_ = false;
  unsaved_episodes_ = 0;
}

}  // namespace keepaway
