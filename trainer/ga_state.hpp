// GaState: everything the three-phase GA needs to continue a run (population, best list, random streams, log).
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "trainer/population.hpp"

namespace trainer {

/// Where the schedule stands.
enum class Phase { kPreEvolution, kEvolution, kPostEvolution, kDone };

/// Name of a phase ("pre-evolution", "evolution", "post-evolution", "done").
const char* phase_name(Phase phase);

/// One line of generations.csv.
struct GenerationRow {
  int generation = 0;            ///< 0 = pre-evolution
  double best = 0.0;             ///< best fitness in this generation's population, s
  double mean = 0.0;             ///< mean fitness of the population, s
  double best_list_min = 0.0;    ///< s
  double best_list_max = 0.0;    ///< s
  std::int64_t evaluations = 0;  ///< evaluations played in this generation (incl. best-list re-evaluations)
  std::int64_t episodes = 0;     ///< episodes played in this generation
  double wall_s = 0.0;           ///< wall time of this generation, s (not deterministic)
  bool operator==(const GenerationRow&) const = default;
};

/// The GA's named random streams, each seeded by derive_seed(seed, name).
struct GaStreams {
  std::mt19937_64 init;        ///< "ga.init": the random pre-evolution population
  std::mt19937_64 selection;   ///< "ga.selection": roulette wheel
  std::mt19937_64 crossover;   ///< "ga.crossover": whether and where to cut
  std::mt19937_64 mutation;    ///< "ga.mutation": which genes and by how much
  std::mt19937_64 evaluation;  ///< "ga.evaluation": one match seed per evaluation
  bool operator==(const GaStreams&) const = default;
};

/// Streams of master seed `seed`.
GaStreams make_streams(std::uint64_t seed);

/// Resumable state of a run.
struct GaState {
  Phase phase = Phase::kPreEvolution;
  int generation = 0;                 ///< generations completed (0 after pre-evolution)
  std::uint64_t next_id = 1;          ///< id of the next individual created
  Population population;              ///< the last evaluated generation
  std::vector<Individual> best_list;  ///< best first, fitness from N_B episodes
  int stall = 0;                      ///< generations since best_list max last improved
  GaStreams streams;
  std::vector<GenerationRow> history;    ///< one row per completed generation
  std::vector<Individual> final_scores;  ///< post-evolution: best list re-measured with N_A, best first
  std::int64_t total_evaluations = 0;
  std::int64_t total_episodes = 0;
  std::string stop_reason;  ///< why evolution ended ("max generations", "converged")
  bool operator==(const GaState&) const = default;
};

nlohmann::json to_json(const Individual& ind);
Individual individual_from_json(const nlohmann::json& j);
nlohmann::json to_json(const GaState& state);
/// Restores a state; throws std::invalid_argument naming the missing or malformed field.
GaState ga_state_from_json(const nlohmann::json& j);

}  // namespace trainer
