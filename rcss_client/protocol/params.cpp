// The parameter tables built from params_table.inc, and text conversion of parameter values.
#include "rcss_client/protocol/params.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <type_traits>

namespace rcss::protocol {
namespace {

template <typename T>
constexpr ParamType param_type_of() {
  if constexpr (std::is_same_v<T, bool>)
    return ParamType::kBool;
  else if constexpr (std::is_same_v<T, int>)
    return ParamType::kInt;
  else if constexpr (std::is_same_v<T, double>)
    return ParamType::kDouble;
  else
    return ParamType::kString;
}

template <typename Params>
const ParamInfo<Params>* find_in(const std::vector<ParamInfo<Params>>& table, std::string_view name) {
  for (const auto& row : table)
    if (row.name == name) return &row;
  return nullptr;
}

bool parse_double(std::string_view text, double& out) {
  if (text.empty()) return false;
  // std::from_chars for double is available in libstdc++ 11+.
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(out);
}

template <typename Params>
std::optional<SetParamError> set_in(Params& params, const ParamInfo<Params>* info, std::string_view value) {
  if (info == nullptr) return SetParamError::kUnknownName;
  return std::visit(
      [&](auto member) -> std::optional<SetParamError> {
        using T = std::remove_reference_t<decltype(params.*member)>;
        if constexpr (std::is_same_v<T, std::string>) {
          if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
            value = value.substr(1, value.size() - 2);
          params.*member = std::string(value);
          return std::nullopt;
        } else if constexpr (std::is_same_v<T, bool>) {
          if (value == "1" || value == "true" || value == "on")
            params.*member = true;
          else if (value == "0" || value == "false" || value == "off")
            params.*member = false;
          else
            return SetParamError::kBadValue;
          return std::nullopt;
        } else {
          double v = 0;
          if (!parse_double(value, v)) return SetParamError::kBadValue;
          if constexpr (std::is_same_v<T, int>) {
            if (v != std::floor(v) || std::fabs(v) > 2147483647.0) return SetParamError::kBadValue;
            params.*member = static_cast<int>(v);
          } else {
            params.*member = v;
          }
          return std::nullopt;
        }
      },
      info->member);
}

template <typename Params>
std::string text_of(const Params& params, const ParamInfo<Params>& info) {
  return std::visit(
      [&](auto member) -> std::string {
        const auto& v = params.*member;
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>)
          return "\"" + v + "\"";
        else if constexpr (std::is_same_v<T, bool>)
          return v ? "1" : "0";
        else if constexpr (std::is_same_v<T, int>)
          return std::to_string(v);
        else
          return format_number(v);
      },
      info.member);
}

}  // namespace

std::string format_number(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

#define KA_ROW(Params, name, type, def, unit, help, lo, hi) \
  ParamInfo<Params>{#name, param_type_of<type>(), #def, unit, help, &Params::name, lo, hi},

const std::vector<ParamInfo<ServerParams>>& server_param_table() {
#define KA_SERVER_ROW(name, type, def, unit, help, lo, hi) KA_ROW(ServerParams, name, type, def, unit, help, lo, hi)
  static const std::vector<ParamInfo<ServerParams>> table = {KA_SERVER_PARAMS(KA_SERVER_ROW)};
#undef KA_SERVER_ROW
  return table;
}

const std::vector<ParamInfo<PlayerParams>>& player_param_table() {
#define KA_PLAYER_ROW(name, type, def, unit, help, lo, hi) KA_ROW(PlayerParams, name, type, def, unit, help, lo, hi)
  static const std::vector<ParamInfo<PlayerParams>> table = {KA_PLAYER_PARAMS(KA_PLAYER_ROW)};
#undef KA_PLAYER_ROW
  return table;
}
#undef KA_ROW

const ParamInfo<ServerParams>* find_server_param(std::string_view name) { return find_in(server_param_table(), name); }
const ParamInfo<PlayerParams>* find_player_param(std::string_view name) { return find_in(player_param_table(), name); }

std::optional<SetParamError> set_param(ServerParams& params, std::string_view name, std::string_view value) {
  return set_in(params, find_server_param(name), value);
}
std::optional<SetParamError> set_param(PlayerParams& params, std::string_view name, std::string_view value) {
  return set_in(params, find_player_param(name), value);
}

std::string param_text(const ServerParams& params, const ParamInfo<ServerParams>& info) {
  return text_of(params, info);
}
std::string param_text(const PlayerParams& params, const ParamInfo<PlayerParams>& info) {
  return text_of(params, info);
}

}  // namespace rcss::protocol
