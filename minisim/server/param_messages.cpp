// Builds (server_param), (player_param) and (player_type) texts with the key set of each protocol version.
#include "minisim/server/param_messages.hpp"

#include <array>
#include <span>
#include <string_view>

namespace minisim::server {
namespace {

namespace rp = rcss::protocol;

struct VersionedKey {
  std::string_view name;
  int since;  ///< first protocol version that receives the key
};

// rcssserver's addParam version tags for the keys newer than protocol 12 (serverparam.cpp).
constexpr std::array kServerKeysAfter12{
    VersionedKey{"extra_half_time", 13},
    VersionedKey{"stamina_capacity", 13},
    VersionedKey{"max_dash_angle", 13},
    VersionedKey{"min_dash_angle", 13},
    VersionedKey{"dash_angle_step", 13},
    VersionedKey{"side_dash_rate", 13},
    VersionedKey{"back_dash_rate", 13},
    VersionedKey{"max_dash_power", 13},
    VersionedKey{"min_dash_power", 13},
    VersionedKey{"tackle_rand_factor", 14},
    VersionedKey{"foul_detect_probability", 14},
    VersionedKey{"foul_exponent", 14},
    VersionedKey{"foul_cycles", 14},
    VersionedKey{"golden_goal", 14},
    VersionedKey{"red_card_probability", 15},
};

constexpr std::array kPlayerKeysAfter12{
    VersionedKey{"catchable_area_l_stretch_max", 14},
    VersionedKey{"catchable_area_l_stretch_min", 14},
    VersionedKey{"foul_detect_probability_delta_factor", 14},
    VersionedKey{"kick_power_rate_delta_max", 14},
    VersionedKey{"kick_power_rate_delta_min", 14},
};

// Keys rcssserver 19 adds for v19 clients, with 19.0.0's defaults, placed before the named key (alphabetical order).
struct ExtraKey {
  std::string_view name;
  std::string_view value;
};
constexpr std::array kServerKeysV19{
    ExtraKey{"dist_noise_rate", "0.0125"},       ExtraKey{"fixed_teamname_l", "\"\""},
    ExtraKey{"fixed_teamname_r", "\"\""},        ExtraKey{"focus_dist_noise_rate", "0.0125"},
    ExtraKey{"illegal_defense_dist_x", "16.5"},  ExtraKey{"illegal_defense_duration", "20"},
    ExtraKey{"illegal_defense_number", "0"},     ExtraKey{"illegal_defense_width", "40.32"},
    ExtraKey{"land_dist_noise_rate", "0.00125"}, ExtraKey{"land_focus_dist_noise_rate", "0.00125"},
    ExtraKey{"max_catch_angle", "90"},           ExtraKey{"min_catch_angle", "-90"},
};

// Keys rcssserver 15.0.1 tags 999 (serverparam.cpp): no client gets them, only its game log, with these values.
constexpr std::array kServerKeysLogOnly{
    ExtraKey{"coach_msg_file", "\"\""},
    ExtraKey{"max_monitors", "-1"},
};

template <std::size_t N>
bool in_version(const std::array<VersionedKey, N>& keys, std::string_view name, int version) {
  for (const auto& k : keys)
    if (k.name == name) return version >= k.since;
  return true;
}

void append_pair(std::string& out, std::string_view name, std::string_view value) {
  out += '(';
  out += name;
  out += ' ';
  out += value;
  out += ')';
}

}  // namespace

bool server_param_in_version(std::string_view name, int version) {
  return in_version(kServerKeysAfter12, name, version);
}
bool player_param_in_version(std::string_view name, int version) {
  return in_version(kPlayerKeysAfter12, name, version);
}

namespace {

/// The table's keys of `version`, with `extras` (sorted by name) merged in rcssserver's alphabetical order.
std::string server_param_text_with(const rp::ServerParams& params, int version, std::span<const ExtraKey> extras) {
  std::string out = "(server_param ";
  out.reserve(6000);
  std::size_t extra = 0;
  for (const auto& row : rp::server_param_table()) {
    while (extra < extras.size() && extras[extra].name < row.name) {
      append_pair(out, extras[extra].name, extras[extra].value);
      ++extra;
    }
    if (!server_param_in_version(row.name, version)) continue;
    append_pair(out, row.name, rp::param_text(params, row));
  }
  for (; extra < extras.size(); ++extra) append_pair(out, extras[extra].name, extras[extra].value);
  out += ')';
  return out;
}

}  // namespace

std::string server_param_text(const rp::ServerParams& params, int version) {
  return server_param_text_with(
      params, version, version >= 19 ? std::span<const ExtraKey>(kServerKeysV19) : std::span<const ExtraKey>());
}

std::string server_param_log_text(const rp::ServerParams& params) {
  return server_param_text_with(params, 15, kServerKeysLogOnly);
}

std::string player_param_text(const rp::PlayerParams& params, int version) {
  std::string out = "(player_param ";
  for (const auto& row : rp::player_param_table()) {
    if (!player_param_in_version(row.name, version)) continue;
    append_pair(out, row.name, rp::param_text(params, row));
  }
  out += ')';
  return out;
}

std::string player_type_text(const rp::PlayerType& t, int version) {
  using rp::format_number;
  std::string out = "(player_type (id " + std::to_string(t.id) + ")";
  append_pair(out, "player_speed_max", format_number(t.player_speed_max));
  append_pair(out, "stamina_inc_max", format_number(t.stamina_inc_max));
  append_pair(out, "player_decay", format_number(t.player_decay));
  append_pair(out, "inertia_moment", format_number(t.inertia_moment));
  append_pair(out, "dash_power_rate", format_number(t.dash_power_rate));
  append_pair(out, "player_size", format_number(t.player_size));
  append_pair(out, "kickable_margin", format_number(t.kickable_margin));
  append_pair(out, "kick_rand", format_number(t.kick_rand));
  append_pair(out, "extra_stamina", format_number(t.extra_stamina));
  append_pair(out, "effort_max", format_number(t.effort_max));
  append_pair(out, "effort_min", format_number(t.effort_min));
  if (version >= 14) {
    append_pair(out, "kick_power_rate", format_number(t.kick_power_rate));
    append_pair(out, "foul_detect_probability", format_number(t.foul_detect_probability));
    append_pair(out, "catchable_area_l_stretch", format_number(t.catchable_area_l_stretch));
  }
  if (version >= 19) {
    // rcssserver 19's observation lengths; the far lengths reach the field diagonal.
    out +=
        "(unum_far_length 20)(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)"
        "(player_max_observation_length 125.096)(ball_vel_far_length 20)(ball_vel_too_far_length 40)"
        "(ball_max_observation_length 125.096)(flag_chg_far_length 20)(flag_chg_too_far_length 40)"
        "(flag_max_observation_length 125.096)(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)"
        "(land_dist_noise_rate 0.00125)(land_focus_dist_noise_rate 0.00125)";
  }
  out += ')';
  return out;
}

}  // namespace minisim::server
