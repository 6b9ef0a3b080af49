// GaConfig: every parameter of the three-phase GA (thesis defaults), validation with clear messages, JSON form.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "trainer/genome.hpp"
#include "trainer/operators.hpp"

namespace trainer {

/// Parameters of Eker and Akin's three-phase GA; defaults from the thesis's keepaway table.
struct GaConfig {
  std::uint64_t seed = 1;       ///< master seed of every GA random stream
  int population = 50;          ///< chromosomes per generation (--population)
  double mutation_rate = 0.1;   ///< per-gene mutation probability (--mutation-rate)
  double mutation_sigma = 0.2;  ///< scale of the mutation step (Gaussian: its std. dev.), gene units (--mutation-sigma)
  /// Step distribution, an extension: Gaussian (the default) or heavy-tailed Cauchy (--mutation-distribution)
  MutationDistribution mutation_distribution = MutationDistribution::kGaussian;
  double crossover_rate = 0.5;   ///< probability a parent pair is crossed (--crossover-rate)
  int episodes_best = 50;        ///< N_B: episodes for pre-evolution and best-list re-evaluation (--nb)
  int episodes_generation = 10;  ///< N_D: episodes per chromosome per generation (--nd)
  int episodes_final = 100;      ///< N_A: episodes per best-list chromosome in post-evolution (--na)
  int max_generations = 200;     ///< evolution stops after this many generations (--generations)
  int convergence_limit = 50;    ///< ... or when the best fitness has not improved for this many (--convergence)
  int best_list_size = 10;       ///< k (--best-list)
  /// Elitism, an extension (0 = the thesis): this many of the best list, best first, are carried into every new
  /// generation unchanged (and measured again with N_D like everyone) (--elite)
  int elite = 0;
  /// An extension: the initial population around a given network (empty: uniform random genes, as the thesis).
  /// Individual 0 is the network itself, the others add Gaussian noise of `init_sigma` to every gene (--init-policy)
  std::vector<double> init_genes;
  double init_sigma = 0.1;  ///< (--init-sigma)
  /// An extension: pre-evolution draws this many random chromosomes instead of `population` and races them down to
  /// `population` by successive halving (0: none, the thesis). A rung measures every survivor on new episodes, pooled
  /// with its earlier ones, and keeps the better half; the first rung plays `screen_episodes` each, every later one
  /// twice the last. The survivors are then measured with N_B afresh, as the thesis's random population (--screen)
  int screen = 0;
  int screen_episodes = 2;  ///< (--screen-episodes)
  /// An extension: each generation races its chromosomes instead of measuring every one with N_D: all play this many
  /// episodes, the better half twice as many new ones (pooled), and so on until max(cem_elite, best_list_size) are
  /// left; a chromosome ranks by how far it got, then by its mean (0: N_D each, the thesis) (--race-episodes)
  int race_episodes = 0;
  /// An extension: generations restart_every + 1, 2 restart_every + 1, ... do not breed but start afresh, drawn as
  /// pre-evolution draws (with screen, a new race), and the best list carries over, so one run searches several
  /// basins instead of the one its first generations favour (0: never, the thesis) (--restart-every)
  int restart_every = 0;
  /// An extension: every generation, each best-list member is measured again with N_B new episodes, pooled with its
  /// earlier ones, before the generation's candidates are offered; a member that entered on a lucky N_B mean falls
  /// back towards its true one and makes room (false: a member keeps its first measurement, the thesis)
  /// (--remeasure-best-list)
  bool remeasure_best_list = false;
  /// An extension: every evaluation of one batch (a generation, a re-measurement) uses the same seed, and the
  /// in-process evaluator pairs episodes, so chromosomes are compared on the same episodes (--common-seeds)
  bool common_seeds = false;
  /// An extension: an evaluation of N episodes is played as matches of at most this many episodes, each with its own
  /// seed (so its own join gaps, the arrangement of vision timers that sets much of a match's mean); 0: one match
  /// per evaluation, as before (--episodes-per-match). With common_seeds every chromosome of a batch gets the same
  /// matches.
  int episodes_per_match = 0;
  /// Roulette weights: true = fitness minus the generation's minimum ("windowing": real selection pressure when
  /// all durations are similar, e.g. 10..15 s); false = raw fitness as in the thesis (--no-roulette-window)
  bool roulette_window = true;
  /// An extension: parents by tournaments of this many (0 = roulette wheel, the thesis). Roulette pressure shrinks
  /// when N_D's noise is as large as the fitness differences; a tournament's depends on ranks only (--tournament)
  int tournament = 0;
  /// An extension: cross-entropy breeding (0 = selection, crossover and mutation, the thesis). Each generation is
  /// the previous one's `cem_elite` fittest fitted as one normal distribution per gene (mean, standard deviation
  /// plus `cem_sigma_floor`): its mean is the first child, the rest are drawn from it (--cem-elite)
  int cem_elite = 0;
  double cem_sigma_floor = 0.05;  ///< gene units (--cem-sigma-floor)
  /// An extension: the floor falls linearly from cem_sigma_floor at generation 1 to this at max_generations (wide
  /// early, so the distribution cannot settle on the first local optimum; narrow late, so it can fine-tune); unset:
  /// constant (--cem-sigma-floor-end)
  std::optional<double> cem_sigma_floor_end;
  /// An extension: every fitted standard deviation is held to at most this, gene units, so the distribution narrows
  /// even when N_D's noise keeps the elite spread out (unset: no cap) (--cem-sigma-cap); with cem_sigma_cap_end the
  /// cap falls linearly to that at max_generations, as the floor's schedule (--cem-sigma-cap-end)
  std::optional<double> cem_sigma_cap;
  std::optional<double> cem_sigma_cap_end;
  GeneBounds bounds{};    ///< every gene's interval (--gene-min, --gene-max)
  GenomeLayout layout{};  ///< network shape (--keepers, --takers, --hidden, --biases, --shared-network, --tied-passes)
  bool operator==(const GaConfig&) const = default;

  /// With race_episodes: how many chromosomes a generation's race ends with.
  std::size_t race_keep() const { return static_cast<std::size_t>(std::max(cem_elite, best_list_size)); }
  /// Throws std::invalid_argument naming the flag, the value and the allowed range for the first bad field.
  void validate() const;
};

/// JSON object of every field (flag names as keys).
nlohmann::json to_json(const GaConfig& config);
/// Reads the fields present in `j` over `base`; throws std::invalid_argument on unknown keys or wrong types.
GaConfig ga_config_from_json(const nlohmann::json& j, GaConfig base = {});

}  // namespace trainer
