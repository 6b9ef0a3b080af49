// Parameter ranges from the table's range column (params_table.inc), checked when MatchParams are built.
#include "minisim/core/param_ranges.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

namespace minisim {
namespace {

template <typename Info>
std::optional<ParamRange> range_of(const Info* info) {
  if (info == nullptr || (std::isinf(info->min_value) && std::isinf(info->max_value))) return std::nullopt;
  return ParamRange{info->min_value, info->max_value};
}

template <typename Params, typename Table>
void check(const Params& params, const Table& table, const char* prefix) {
  for (const auto& info : table) {
    const auto range = range_of(&info);
    if (!range) continue;
    double value = 0.0;
    bool numeric = true;
    std::visit(
        [&](auto member) {
          using M = std::remove_cvref_t<decltype(params.*member)>;
          if constexpr (std::is_same_v<M, double> || std::is_same_v<M, int>)
            value = static_cast<double>(params.*member);
          else
            numeric = false;
        },
        info.member);
    if (!numeric) continue;
    if (!(value >= range->lo && value <= range->hi))
      throw std::invalid_argument(std::string(prefix) + std::string(info.name) + "=" +
                                  rcss::protocol::format_number(value) + " is out of range [" +
                                  rcss::protocol::format_number(range->lo) + ", " +
                                  rcss::protocol::format_number(range->hi) + "]");
  }
}

}  // namespace

std::optional<ParamRange> param_range(std::string_view name) {
  if (const auto r = range_of(rcss::protocol::find_server_param(name))) return r;
  return range_of(rcss::protocol::find_player_param(name));
}

void check_ranges(const rcss::protocol::ServerParams& params) {
  check(params, rcss::protocol::server_param_table(), "server::");
}
void check_ranges(const rcss::protocol::PlayerParams& params) {
  check(params, rcss::protocol::player_param_table(), "player::");
}

}  // namespace minisim
