// Allowed ranges of the parameters the simulation depends on; out-of-range values are configuration errors.
#pragma once

#include <optional>
#include <string_view>

#include "rcss_client/protocol/params.hpp"

namespace minisim {

/// A closed interval [lo, hi] of allowed values.
struct ParamRange {
  double lo;
  double hi;
};

/// The allowed range of a server or player parameter, or nullopt when any value is accepted.
std::optional<ParamRange> param_range(std::string_view name);

/// Throws std::invalid_argument "server::NAME=VALUE is out of range [LO, HI]" for the first value out of range.
void check_ranges(const rcss::protocol::ServerParams& params);
/// Same for player parameters ("player::NAME=VALUE ...").
void check_ranges(const rcss::protocol::PlayerParams& params);

}  // namespace minisim
