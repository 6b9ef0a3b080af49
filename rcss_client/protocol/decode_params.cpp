// Decoders of the parameter messages: server_param, player_param and player_type; unknown keys are kept verbatim.
// Sample: (server_param (audio_cut_dist 50)(auto_mode 0)...), (player_type (id 0)(player_speed_max 1.05)...)
#include <array>
#include <utility>

#include "rcss_client/protocol/decode_families.hpp"

namespace rcss::protocol::detail {
namespace {

/// Reads (name value) pair `pair`; on success sets name and value.
Result read_pair(const SDocument& doc, const SNode& pair, std::string_view& name, const SNode*& value) {
  if (!pair.is_list()) return error_at(doc, pair, ErrorKind::kBadValue, "expected a (name value) pair");
  if (auto e = expect_count(doc, pair, 2, "parameter")) return e;
  const SNode* n = doc.first_child(pair);
  if (!n->is_atom()) return error_at(doc, *n, ErrorKind::kBadValue, "a parameter name must be a word");
  name = n->text;
  value = doc.next(*n);
  if (value->is_list())
    return error_at(doc, *value, ErrorKind::kBadValue, "a parameter value must be a word or a string");
  return std::nullopt;
}

template <typename Params>
Result decode_param_list(const SDocument& doc, const SNode& msg, Params& params, int& key_count) {
  params = Params{};
  key_count = 0;
  for (const SNode* pair = doc.child(msg, 1); pair != nullptr; pair = doc.next(*pair)) {
    std::string_view name;
    const SNode* value = nullptr;
    if (auto e = read_pair(doc, *pair, name, value)) return e;
    const auto err = set_param(params, name, value->text);
    if (err == SetParamError::kUnknownName) {
      params.unknown.insert_or_assign(std::string(name), std::string(raw_text(doc, *value)));
    } else if (err == SetParamError::kBadValue) {
      return error_at(doc, *value, ErrorKind::kBadNumber, "bad value for parameter " + std::string(name));
    }
    ++key_count;
  }
  return std::nullopt;
}

constexpr std::array<std::pair<std::string_view, double PlayerType::*>, 14> kTypeFields = {{
    {"player_speed_max", &PlayerType::player_speed_max},
    {"stamina_inc_max", &PlayerType::stamina_inc_max},
    {"player_decay", &PlayerType::player_decay},
    {"inertia_moment", &PlayerType::inertia_moment},
    {"dash_power_rate", &PlayerType::dash_power_rate},
    {"player_size", &PlayerType::player_size},
    {"kickable_margin", &PlayerType::kickable_margin},
    {"kick_rand", &PlayerType::kick_rand},
    {"extra_stamina", &PlayerType::extra_stamina},
    {"effort_max", &PlayerType::effort_max},
    {"effort_min", &PlayerType::effort_min},
    {"kick_power_rate", &PlayerType::kick_power_rate},
    {"foul_detect_probability", &PlayerType::foul_detect_probability},
    {"catchable_area_l_stretch", &PlayerType::catchable_area_l_stretch},
}};

}  // namespace

Result decode_server_param(const SDocument& doc, const SNode& msg, ServerParamMsg& out) {
  return decode_param_list(doc, msg, out.params, out.key_count);
}

Result decode_player_param(const SDocument& doc, const SNode& msg, PlayerParamMsg& out) {
  return decode_param_list(doc, msg, out.params, out.key_count);
}

Result decode_player_type(const SDocument& doc, const SNode& msg, PlayerTypeMsg& out) {
  out.type = PlayerType{};
  bool have_id = false;
  for (const SNode* pair = doc.child(msg, 1); pair != nullptr; pair = doc.next(*pair)) {
    std::string_view name;
    const SNode* value = nullptr;
    if (auto e = read_pair(doc, *pair, name, value)) return e;
    if (name == "id") {
      if (auto e = read_int_in(doc, value, *pair, "player type id", 0, 1000, out.type.id)) return e;
      have_id = true;
      continue;
    }
    bool known = false;
    for (const auto& [field, member] : kTypeFields) {
      if (field != name) continue;
      if (auto e = read_double(doc, value, *pair, field, out.type.*member)) return e;
      known = true;
      break;
    }
    if (!known) out.type.unknown.insert_or_assign(std::string(name), std::string(raw_text(doc, *value)));
  }
  if (!have_id) return missing(doc, msg, "(id N)");
  return std::nullopt;
}

}  // namespace rcss::protocol::detail
