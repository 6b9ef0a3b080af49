// server::name=value / player::name=value parsing with errors that name the parameter, the value and the range.
#include "minisim/core/param_tokens.hpp"

#include <stdexcept>
#include <string>

#include <charconv>
#include <cmath>
#include <optional>
#include "minisim/core/param_ranges.hpp"

namespace minisim {

bool is_param_token(std::string_view token) { return token.starts_with("server::") || token.starts_with("player::"); }

void apply_param_token(std::string_view token, rcss::protocol::ServerParams& server,
                       rcss::protocol::PlayerParams& player) {
  const bool is_server = token.starts_with("server::");
  if (!is_server && !token.starts_with("player::"))
    throw std::invalid_argument("not a parameter token (expected server::NAME=VALUE or player::NAME=VALUE): " +
                                std::string(token));
  const std::string_view prefix = token.substr(0, 8);
  const std::string_view rest = token.substr(8);
  const auto eq = rest.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw std::invalid_argument("parameter token without NAME=VALUE: " + std::string(token));
  const std::string_view name = rest.substr(0, eq);
  const std::string_view value = rest.substr(eq + 1);
  const std::string full = std::string(prefix) + std::string(name);
  const auto err =
      is_server ? rcss::protocol::set_param(server, name, value) : rcss::protocol::set_param(player, name, value);
  if (err == rcss::protocol::SetParamError::kUnknownName) throw std::invalid_argument("unknown parameter " + full);
  if (err == rcss::protocol::SetParamError::kBadValue)
    throw std::invalid_argument("bad value for " + full + ": '" + std::string(value) + "'");
  const auto* sinfo = rcss::protocol::find_server_param(name);
  const auto* pinfo = rcss::protocol::find_player_param(name);
  const double lo = is_server ? sinfo->min_value : pinfo->min_value;
  const double hi = is_server ? sinfo->max_value : pinfo->max_value;
  if (const auto range = std::optional<ParamRange>(ParamRange{lo, hi}); !(std::isinf(lo) && std::isinf(hi))) {
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (ec == std::errc() && !(v >= range->lo && v <= range->hi))
      throw std::invalid_argument(full + "=" + std::string(value) + " is out of range [" +
                                  rcss::protocol::format_number(range->lo) + ", " +
                                  rcss::protocol::format_number(range->hi) + "]");
  }
}

}  // namespace minisim
