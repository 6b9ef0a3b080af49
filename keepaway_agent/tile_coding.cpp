// One-dimensional hashed tile coding of the state variables.
#include "keepaway_agent/tile_coding.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "rcss_client/protocol/splitmix64.hpp"

namespace keepaway {

std::vector<double> classic_tile_widths(int keepers, int takers) {
  if (keepers < 2 || takers < 1)
    throw std::invalid_argument("classic_tile_widths: needs n >= 2 keepers and t >= 1 takers");
  // The integer divisions are the classic code's: C++ truncation, so (j - 1) / (t - 1) is -1 for j = 0 when t = 2.
  auto keeper_width = [&](int i) {
    return keepers > 2 ? 2.0 + (i - 1) / (keepers - 2) : 2.0;  // NOLINT(bugprone-integer-division): as above
  };
  auto taker_width = [&](int j) {
    return takers > 1 ? 3.0 + (j - 1) / (takers - 1) : 3.0;  // NOLINT(bugprone-integer-division): as above
  };
  std::vector<double> w{2.0};
  for (int i = 1; i < keepers; ++i) w.push_back(keeper_width(i));
  for (int j = 0; j < takers; ++j) w.push_back(taker_width(j));
  for (int i = 1; i < keepers; ++i) w.push_back(keeper_width(i));
  for (int j = 0; j < takers; ++j) w.push_back(3.0);
  for (int i = 1; i < keepers; ++i) w.push_back(4.0);
  for (int i = 1; i < keepers; ++i) w.push_back(10.0);
  return w;
}

std::int64_t tile_coordinate(double x, double width, int tilings, int tiling) {
  const auto q = static_cast<std::int64_t>(std::floor(x / width * tilings));
  const std::int64_t t = tilings;
  const std::int64_t r = ((q - tiling) % t + t) % t;
  return q - r;
}

std::uint32_t tile_index(int variable, int action, int tiling, std::int64_t coordinate, std::uint32_t memory) {
  using rcss::protocol::splitmix64;
  std::uint64_t h = splitmix64(static_cast<std::uint64_t>(variable));
  h = splitmix64(h ^ static_cast<std::uint64_t>(action));
  h = splitmix64(h ^ static_cast<std::uint64_t>(tiling));
  h = splitmix64(h ^ static_cast<std::uint64_t>(coordinate));
  return static_cast<std::uint32_t>(h % memory);
}

TileCoder::TileCoder(TileCodingLayout layout) : layout_(std::move(layout)) {
  if (layout_.widths.empty()) throw std::invalid_argument("tile coding: no state variables");
  for (double w : layout_.widths) {
    if (!(w > 0.0) || !std::isfinite(w))
      throw std::invalid_argument("tile coding: tile widths must be positive, got " + std::to_string(w));
  }
  if (layout_.tilings < 1) throw std::invalid_argument("tile coding: tilings must be at least 1");
  if (layout_.memory < 1) throw std::invalid_argument("tile coding: memory must be at least 1");
  if (layout_.actions < 1) throw std::invalid_argument("tile coding: actions must be at least 1");
}

void TileCoder::active_tiles(std::span<const double> state, int action, std::span<std::uint32_t> out) const {
  if (state.size() != layout_.widths.size()) {
    throw std::invalid_argument("tile coding: state has " + std::to_string(state.size()) + " variables, the layout " +
                                std::to_string(layout_.widths.size()));
  }
  if (action < 0 || action >= layout_.actions)
    throw std::invalid_argument("tile coding: action " + std::to_string(action) + " out of range");
  if (out.size() != static_cast<std::size_t>(tiles_per_action()))
    throw std::invalid_argument("tile coding: output span of the wrong size");
  std::size_t k = 0;
  for (std::size_t v = 0; v < state.size(); ++v) {
    if (!std::isfinite(state[v]))
      throw std::invalid_argument("tile coding: state variable " + std::to_string(v) + " is not finite");
    for (int j = 0; j < layout_.tilings; ++j) {
      out[k++] = tile_index(static_cast<int>(v), action, j,
                            tile_coordinate(state[v], layout_.widths[v], layout_.tilings, j), layout_.memory);
    }
  }
}

}  // namespace keepaway
