// One-dimensional tile coding of the keepaway state variables (one group of tilings per variable), hashed into a
// fixed weight memory: the linear function approximator of the classic Sarsa(lambda) keepers.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace keepaway {

/// The classic tile widths of the 4n + 2t - 3 state variables, in their order (metres, then degrees for the angles):
/// 2 for d(K1,C); 2 + floor((i - 1) / (n - 2)) for d(K1,Ki) and d(Ki,C), i = 1..n-1; 3 + trunc((j - 1) / (t - 1)) for
/// d(K1,Tj), j = 0..t-1; 3 for d(Tj,C); 4 for min_j d(Ki,Tj); 10 for min_j ang(Ki,K1,Tj). For 3v2: 2, 2, 3, 2, 3, 2, 3,
/// 3, 3, 4, 4, 10, 10. With n = 2 or t = 1 (where the classic formula divides by zero) the first width of each group.
std::vector<double> classic_tile_widths(int keepers, int takers);

/// How states become tiles.
struct TileCodingLayout {
  std::vector<double> widths;       ///< tile width of each state variable (its units), all > 0
  int tilings = 32;                 ///< tilings per variable, tiling j offset by j / tilings of a width
  std::uint32_t memory = 1u << 20;  ///< weights the tiles are hashed into
  int actions = 3;                  ///< actions, each with tiles of its own
  bool operator==(const TileCodingLayout&) const = default;
};

/// The tile of tiling `tiling` (0..tilings-1) that holds x: its lower edge in units of width / tilings (so tiles
/// of tiling j start at coordinates congruent to j modulo tilings).
std::int64_t tile_coordinate(double x, double width, int tilings, int tiling);

/// Memory index of one tile: a SplitMix64 chain over (variable, action, tiling, coordinate), modulo `memory`.
std::uint32_t tile_index(int variable, int action, int tiling, std::int64_t coordinate, std::uint32_t memory);

/// Active tiles of states under one layout.
class TileCoder {
 public:
  /// Throws std::invalid_argument on an empty or non-positive width, tilings < 1, memory < 1 or actions < 1.
  explicit TileCoder(TileCodingLayout layout);
  const TileCodingLayout& layout() const { return layout_; }
  /// Tiles one action has active in a state: variables x tilings.
  int tiles_per_action() const { return static_cast<int>(layout_.widths.size()) * layout_.tilings; }
  /// Writes the tiles_per_action() memory indices of `action` at `state` into `out` (variable-major). Throws
  /// std::invalid_argument on a state of the wrong size, a non-finite value or an action out of range.
  void active_tiles(std::span<const double> state, int action, std::span<std::uint32_t> out) const;

 private:
  TileCodingLayout layout_;
};

}  // namespace keepaway
