// Builds MatchParams: range checks and heterogeneous player types drawn as rcssserver's HeteroPlayer does.
#include "minisim/core/match_params.hpp"

#include <random>
#include <stdexcept>
#include <string>

#include "minisim/core/param_ranges.hpp"

namespace minisim {

PlayerType default_player_type(const ServerParams& sp) {
  PlayerType t;
  t.id = 0;
  t.player_speed_max = sp.player_speed_max;
  t.stamina_inc_max = sp.stamina_inc_max;
  t.player_decay = sp.player_decay;
  t.inertia_moment = sp.inertia_moment;
  t.dash_power_rate = sp.dash_power_rate;
  t.player_size = sp.player_size;
  t.kickable_margin = sp.kickable_margin;
  t.kick_rand = sp.kick_rand;
  t.extra_stamina = sp.extra_stamina;
  t.effort_max = sp.effort_init;
  t.effort_min = sp.effort_min;
  t.kick_power_rate = sp.kick_power_rate;
  t.foul_detect_probability = sp.foul_detect_probability;
  t.catchable_area_l_stretch = 1.0;
  return t;
}

std::vector<PlayerType> generate_player_types(const ServerParams& sp, const PlayerParams& pp, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto delta = [&rng](double lo, double hi) {
    if (hi <= lo) return lo;
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  std::vector<PlayerType> types;
  const int count = pp.player_types < 1 ? 1 : pp.player_types;
  types.reserve(static_cast<std::size_t>(count));
  types.push_back(default_player_type(sp));
  for (int id = 1; id < count; ++id) {
    PlayerType t = default_player_type(sp);
    t.id = id;
    double d = delta(pp.player_speed_max_delta_min, pp.player_speed_max_delta_max);
    t.player_speed_max = sp.player_speed_max + d;
    d = delta(pp.new_dash_power_rate_delta_min, pp.new_dash_power_rate_delta_max);
    t.dash_power_rate = sp.dash_power_rate + d;
    t.stamina_inc_max = sp.stamina_inc_max + d * pp.new_stamina_inc_max_delta_factor;
    d = delta(pp.player_decay_delta_min, pp.player_decay_delta_max);
    t.player_decay = sp.player_decay + d;
    t.inertia_moment = sp.inertia_moment + d * pp.inertia_moment_delta_factor;
    d = delta(pp.kickable_margin_delta_min, pp.kickable_margin_delta_max);
    t.kickable_margin = sp.kickable_margin + d;
    t.kick_rand = sp.kick_rand + d * pp.kick_rand_delta_factor;
    d = delta(pp.extra_stamina_delta_min, pp.extra_stamina_delta_max);
    t.extra_stamina = sp.extra_stamina + d;
    t.effort_max = sp.effort_init + d * pp.effort_max_delta_factor;
    t.effort_min = sp.effort_min + d * pp.effort_min_delta_factor;
    d = delta(pp.kick_power_rate_delta_min, pp.kick_power_rate_delta_max);
    t.kick_power_rate = sp.kick_power_rate + d;
    d = delta(0.0, 0.0);
    t.foul_detect_probability = sp.foul_detect_probability + d * pp.foul_detect_probability_delta_factor;
    t.catchable_area_l_stretch = delta(pp.catchable_area_l_stretch_min, pp.catchable_area_l_stretch_max);
    types.push_back(t);
  }
  return types;
}

MatchParams MatchParams::build(const ServerParams& server, const PlayerParams& player, std::uint64_t types_seed) {
  check_ranges(server);
  check_ranges(player);
  MatchParams m;
  m.server = server;
  m.player = player;
  m.player.random_seed = static_cast<int>(types_seed & 0x7fffffffULL);
  m.types = generate_player_types(server, player, types_seed);
  return m;
}

double MatchParams::kickable_area(int type) const {
  const PlayerType& t = types.at(static_cast<std::size_t>(type));
  return t.player_size + t.kickable_margin + server.ball_size;
}

}  // namespace minisim
