// Sarsa weight files: the learned tile-coding weights of the keepers (one table per uniform number), versioned JSON
// (see policies/FORMAT.md); load with validation, and a locked save that replaces one keeper's table only.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "keepaway_agent/policy_file.hpp"
#include "keepaway_agent/sarsa_learner.hpp"

namespace keepaway {

/// The hashing scheme of tile_index(); a file hashed otherwise is refused.
inline constexpr std::string_view kSarsaHash = "splitmix64-chain-v1";

/// One keeper's learned weights, stored sparsely (only non-zero weights).
struct SarsaTable {
  int uniform = 0;                     ///< 1..keepers
  long episodes = 0;                   ///< episodes this keeper has learned from
  long updates = 0;                    ///< weight updates made
  std::vector<std::uint32_t> indices;  ///< ascending memory indices
  std::vector<double> values;          ///< the weights at those indices
  bool operator==(const SarsaTable&) const = default;
};

/// The whole file.
struct SarsaWeightsFile {
  int format_version = 1;
  int keepers = 3;
  int takers = 2;
  TileCodingLayout layout;         ///< widths, tilings, memory, actions (= keepers)
  SarsaParams params;              ///< the parameters the tables were learned with
  std::vector<SarsaTable> tables;  ///< by uniform number, each at most once
  bool operator==(const SarsaWeightsFile&) const = default;
};

/// The classic layout and parameters for n vs t, with no tables.
SarsaWeightsFile classic_sarsa_file(int keepers, int takers);

/// Dense weights (size layout.memory) to a sparse table and back.
SarsaTable make_sarsa_table(int uniform, long episodes, long updates, const std::vector<double>& weights);
std::vector<double> dense_weights(const SarsaTable& table, std::uint32_t memory);

/// Parses and validates; throws PolicyFileError naming `source` and the fault (not JSON, another format or version,
/// a layout that does not fit keepers and takers, an index out of range or repeated, a non-finite number, ...).
SarsaWeightsFile parse_sarsa_json(std::string_view text, const std::string& source);
std::string sarsa_to_json(const SarsaWeightsFile& file);
/// Loads `path`; throws PolicyFileError (also when the file cannot be read).
SarsaWeightsFile load_sarsa_file(const std::filesystem::path& path);
/// The table of `uniform` in `file`, if any.
const SarsaTable* find_table(const SarsaWeightsFile& file, int uniform);

/// Writes `table` into `path` under an exclusive lock on `path`.lock: the file's other tables are kept, a missing
/// file is created with `header`'s layout. Several keepers (threads or processes) may save into one file. Throws
/// PolicyFileError when the existing file is corrupt or of another layout, or on an I/O error.
void save_sarsa_table(const std::filesystem::path& path, const SarsaWeightsFile& header, const SarsaTable& table);

}  // namespace keepaway
