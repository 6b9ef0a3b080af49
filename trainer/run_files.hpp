// Files of a run directory: atomic writes, generations.csv text, checkpoint JSON layout.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "trainer/ga_state.hpp"

namespace trainer {

/// Names of the files a run writes in its directory.
struct RunFiles {
  static constexpr const char* kCheckpoint = "checkpoint.json";
  static constexpr const char* kGenerations = "generations.csv";
  static constexpr const char* kBestPolicy = "best_policy.json";  ///< post-evolution winner
  static constexpr const char* kBestSoFar = "best_so_far.json";   ///< best-list leader after each generation
  static constexpr const char* kResult = "result.json";
  static constexpr const char* kLearningCurve = "learning_curve.png";
  static constexpr const char* kLog = "trainer.log";
};

/// Writes `text` to `path` through a temporary file in the same directory and a rename (never half-written).
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

/// generations.csv: a header and one row per generation; the last column (wall_seconds) is not deterministic.
std::string generations_csv(const std::vector<GenerationRow>& history);

/// A checkpoint: format tag, the GA configuration, evaluator settings, command line and state (all JSON).
nlohmann::json make_checkpoint(const nlohmann::json& ga_config, const nlohmann::json& evaluator,
                               const std::string& command, const GaState& state);

/// Reads DIR/checkpoint.json; throws std::runtime_error naming the file when missing or malformed.
nlohmann::json read_checkpoint(const std::filesystem::path& dir);

}  // namespace trainer
