// Server and player parameters with rcssserver 15.0.1's defaults, declared once in params_table.inc.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace rcss::protocol {

/// Bounds of unbounded parameters in params_table.inc.
#define KA_NO_MIN (-std::numeric_limits<double>::infinity())
#define KA_NO_MAX (std::numeric_limits<double>::infinity())

/// Every (server_param ...) key of rcssserver 15.0.1, named as rcssserver names it, with its default.
struct ServerParams {
#define KA_DECLARE_MEMBER(name, type, def, ...) type name = def;
#include "rcss_client/protocol/params_table.inc"
  KA_SERVER_PARAMS(KA_DECLARE_MEMBER)
  /// Keys a newer server sent that this struct does not know, kept verbatim (value text).
  std::map<std::string, std::string, std::less<>> unknown;
};

/// Every (player_param ...) key of rcssserver 15.0.1 (heterogeneous player generation).
struct PlayerParams {
  KA_PLAYER_PARAMS(KA_DECLARE_MEMBER)
  std::map<std::string, std::string, std::less<>> unknown;
#undef KA_DECLARE_MEMBER
};

/// The kind of value a parameter holds.
enum class ParamType { kBool, kInt, kDouble, kString };

/// One row of a parameter table: the name, type, default, unit and help, and access to the member.
template <typename Params>
struct ParamInfo {
  std::string_view name;
  ParamType type;
  std::string_view default_text;  ///< the default as rcssserver prints it
  std::string_view unit;
  std::string_view help;
  std::variant<bool Params::*, int Params::*, double Params::*, std::string Params::*> member;
  double min_value = KA_NO_MIN;  ///< smallest allowed value (numbers only; -inf when unbounded)
  double max_value = KA_NO_MAX;  ///< largest allowed value (numbers only; +inf when unbounded)
};

/// The table of every server parameter, in rcssserver's order.
const std::vector<ParamInfo<ServerParams>>& server_param_table();
/// The table of every player parameter, in rcssserver's order.
const std::vector<ParamInfo<PlayerParams>>& player_param_table();

/// Looks a row up by name; nullptr when there is none.
const ParamInfo<ServerParams>* find_server_param(std::string_view name);
const ParamInfo<PlayerParams>* find_player_param(std::string_view name);

/// Why a value could not be set.
enum class SetParamError { kUnknownName, kBadValue };

/// Sets a parameter from its text form ("0.94", "1", "true", "\"./logs\"" or ./logs).
/// Returns the error, or nullopt on success. Unknown names are not stored.
std::optional<SetParamError> set_param(ServerParams& params, std::string_view name, std::string_view value);
std::optional<SetParamError> set_param(PlayerParams& params, std::string_view name, std::string_view value);

/// The value as rcssserver prints it in (server_param ...): numbers in %g style, bools 0/1, strings quoted.
std::string param_text(const ServerParams& params, const ParamInfo<ServerParams>& info);
std::string param_text(const PlayerParams& params, const ParamInfo<PlayerParams>& info);

/// Formats a double as rcssserver's ostreams do (6 significant digits, no trailing zeros).
std::string format_number(double value);

}  // namespace rcss::protocol
