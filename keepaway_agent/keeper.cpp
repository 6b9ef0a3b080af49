// The keeper role: the SMDP step with the ball, and the no-ball behaviours of the benchmark players.
#include "keepaway_agent/keeper.hpp"

#include <algorithm>
#include <limits>

#include "rcss_client/skills/skills.hpp"

namespace keepaway {

namespace skills = rcss::client::skills;

namespace {

constexpr double kPassEndSpeed = 1.2;  // m/cycle at the receiver
constexpr int kMaxPassKicks = 3;
constexpr double kOpenStop_m = 1.5;
constexpr double kOpenTurn_deg = 7.0;
constexpr double kTeammateSpeed = 1.0;   // m/cycle assumed for teammates' interception
constexpr double kBackUp_m = 6.0;        // keepers back up (negative dash) to points this close behind
constexpr double kOpenHysteresis = 1.3;  // a new get-open point must be this much less congested

Vec2 region_half(const WorldModel& wm) {
  const Region r = region_from(wm);
  return {r.length_m / 2.0, r.width_m / 2.0};
}

// The SMDP reward: seconds of play since `cycle`.
double seconds_since(const WorldModel& wm, int cycle) {
  return (wm.cycle() - cycle) * wm.server_params().simulator_step / 1000.0;
}

}  // namespace

Keeper::Keeper(int keepers, int takers, std::unique_ptr<Policy> policy, double min_conf)
    : keepers_(keepers), takers_(takers), policy_(std::move(policy)), min_conf_(min_conf) {}

void Keeper::on_episode_start(const WorldModel& wm) {
  if (last_choice_cycle_ >= 0) policy_->on_episode_end(seconds_since(wm, last_choice_cycle_));
  last_choice_cycle_ = -1;
  pass_to_unum_ = 0;
  pass_kicks_ = 0;
  last_decision_cycle_ = wm.cycle();
  open_target_.reset();
}

CycleCommands Keeper::act(const WorldModel& wm, std::mt19937_64& rng) {
  CycleCommands c;
  const Region region = region_from(wm);
  if (!wm.ball().known() || wm.ball().pos_conf < 0.1) {
    c.body = BodyCommand::turn(60.0);  // search
  } else if (wm.ball_kickable()) {
    c.body = with_ball(wm, rng);
  } else {
    if (pass_to_unum_ != 0) pass_to_unum_ = 0;  // the pass has left
    c.body = without_ball(wm);
  }
  // Neck toward the region's centre, as the classic players do (the world model keeps body and neck apart).
  c.turn_neck_deg = skills::neck_toward(wm, region.center);
  return c;
}

BodyCommand Keeper::with_ball(const WorldModel& wm, std::mt19937_64& rng) {
  const auto opponents = confident_opponents(wm, min_conf_);
  const auto opp_pos = positions(opponents);
  if (pass_to_unum_ != 0 && pass_kicks_ < kMaxPassKicks) {
    const auto& mate = wm.teammate(pass_to_unum_);
    if (mate.known()) {
      bool reached = false;
      BodyCommand k = skills::kick_to_point(wm, mate.pos, kPassEndSpeed, &reached);
      ++pass_kicks_;
      if (reached) pass_to_unum_ = 0;
      return k;
    }
  }
  pass_to_unum_ = 0;
  // A decision point.
  ++stats_.decisions;
  if (last_decision_cycle_ >= 0) stats_.reward_cycles += wm.cycle() - last_decision_cycle_;
  last_decision_cycle_ = wm.cycle();
  const auto mates = confident_teammates(wm, min_conf_);
  if (static_cast<int>(mates.size()) < keepers_ - 1 || static_cast<int>(opponents.size()) < takers_) {
    ++stats_.forced_holds;
    ++stats_.holds;
    return skills::hold_ball(wm, opp_pos, region_half(wm));
  }
  positions_.keepers.clear();
  unums_.clear();
  positions_.keepers.push_back(wm.self().pos);
  unums_.push_back(wm.self().unum);
  for (int i = 0; i < keepers_ - 1; ++i) {
    positions_.keepers.push_back(mates[static_cast<std::size_t>(i)].pos);
    unums_.push_back(mates[static_cast<std::size_t>(i)].unum);
  }
  positions_.takers.assign(opp_pos.begin(), opp_pos.begin() + takers_);
  positions_.center = region_from(wm).center;
  positions_.k1 = 0;
  compute_state_features(positions_, features_);
  if (last_choice_cycle_ >= 0) policy_->on_step_reward(seconds_since(wm, last_choice_cycle_));
  last_choice_cycle_ = wm.cycle();
  const int action = std::clamp(policy_->choose(features_.values, rng), 0, keepers_ - 1);
  if (action == 0) {
    ++stats_.holds;
    return skills::hold_ball(wm, opp_pos, region_half(wm));
  }
  ++stats_.passes;
  pass_to_unum_ = unums_[static_cast<std::size_t>(features_.keeper_order[static_cast<std::size_t>(action)])];
  pass_kicks_ = 1;
  bool reached = false;
  BodyCommand k = skills::kick_to_point(
      wm, positions_.keepers[static_cast<std::size_t>(features_.keeper_order[static_cast<std::size_t>(action)])],
      kPassEndSpeed, &reached);
  if (reached) {
    pass_to_unum_ = 0;
    return k;
  }
  // One kick cannot do it: stop the ball first (a kick against a moving ball's noisy velocity aims badly), pass next.
  return skills::kick_to_velocity(wm, wm.self().vel);
}

BodyCommand Keeper::without_ball(const WorldModel& wm) {
  const auto mates = confident_teammates(wm, min_conf_);
  const auto opponents = confident_opponents(wm, min_conf_);
  // Everyone, self included, is judged by the same estimate, so the keepers agree on who goes.
  const int my_cycles = skills::cycles_to_ball(wm, wm.self().pos, kTeammateSpeed, 1);
  bool fastest = true;
  int fastest_cycles = my_cycles;
  for (const auto& m : mates) {
    const int t = skills::cycles_to_ball(wm, m.pos, kTeammateSpeed, 1);
    if (t < my_cycles || (t == my_cycles && m.unum < wm.self().unum)) fastest = false;
    fastest_cycles = std::min(fastest_cycles, t);
  }
  if (fastest) return skills::intercept(wm, kBackUp_m);
  // Get open for the pass that comes from where the fastest teammate will have the ball.
  const Vec2 pass_from = wm.ball_pos_after(fastest_cycles);
  std::vector<Vec2> others = positions(mates);
  const auto opp = positions(opponents);
  others.insert(others.end(), opp.begin(), opp.end());
  Vec2 target = get_open_point(region_from(wm), pass_from, others, opp);
  // Keep the previous point while its pass cone is clear and it is not clearly more congested: a keeper that keeps
  // running between grid points is not where the pass goes.
  if (open_target_ && !pass_cone_blocked(pass_from, *open_target_, opp)) {
    auto congestion = [&](Vec2 p) {
      double c = 0.0;
      for (const Vec2& o : others) c += 1.0 / std::max(p.dist(o), 0.1);
      return c;
    };
    if (congestion(*open_target_) <= kOpenHysteresis * congestion(target)) target = *open_target_;
  }
  open_target_ = target;
  BodyCommand c = skills::go_to_point(wm, target, kOpenStop_m, kOpenTurn_deg, kBackUp_m);
  if (c.kind == BodyCommand::Kind::kNone) c = skills::turn_to_point(wm, wm.ball().pos, kOpenTurn_deg);
  return c;
}

}  // namespace keepaway
