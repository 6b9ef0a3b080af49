// GaConfig validation (flag, value, allowed range in every message) and its JSON form.
#include "trainer/ga_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace trainer {
namespace {

template <typename T>
void require(bool ok, const char* flag, T value, const char* range) {
  if (ok) return;
  std::ostringstream msg;
  msg << "--" << flag << " " << value << " is out of range (allowed: " << range << ")";
  throw std::invalid_argument(msg.str());
}

}  // namespace

void GaConfig::validate() const {
  require(population >= 2 && population <= 100000, "population", population, "2..100000");
  require(mutation_rate >= 0.0 && mutation_rate <= 1.0, "mutation-rate", mutation_rate, "0..1");
  require(std::isfinite(mutation_sigma) && mutation_sigma > 0.0, "mutation-sigma", mutation_sigma, "> 0");
  require(crossover_rate >= 0.0 && crossover_rate <= 1.0, "crossover-rate", crossover_rate, "0..1");
  require(episodes_best >= 1 && episodes_best <= 1000000, "nb", episodes_best, "1..1000000");
  require(episodes_generation >= 1 && episodes_generation <= 1000000, "nd", episodes_generation, "1..1000000");
  require(episodes_final >= 1 && episodes_final <= 1000000, "na", episodes_final, "1..1000000");
  require(max_generations >= 0 && max_generations <= 1000000, "generations", max_generations, "0..1000000");
  require(convergence_limit >= 1, "convergence", convergence_limit, ">= 1");
  require(best_list_size >= 1 && best_list_size <= population, "best-list", best_list_size, "1..population");
  require(tournament >= 0 && tournament <= population, "tournament", tournament, "0 (roulette wheel) .. --population");
  require(cem_elite == 0 || (cem_elite >= 2 && cem_elite <= population), "cem-elite", cem_elite,
          "0 (the GA's breeding) or 2..--population");
  require(std::isfinite(cem_sigma_floor) && cem_sigma_floor >= 0.0, "cem-sigma-floor", cem_sigma_floor, ">= 0");
  if (cem_sigma_floor_end) {
    require(std::isfinite(*cem_sigma_floor_end) && *cem_sigma_floor_end >= 0.0, "cem-sigma-floor-end",
            *cem_sigma_floor_end, ">= 0");
  }
  for (const auto& [cap, flag] :
       {std::pair{cem_sigma_cap, "cem-sigma-cap"}, std::pair{cem_sigma_cap_end, "cem-sigma-cap-end"}}) {
    if (cap) require(std::isfinite(*cap) && *cap > 0.0, flag, *cap, "> 0");
  }
  require(!cem_sigma_cap_end || cem_sigma_cap, "cem-sigma-cap-end", cem_sigma_cap_end.value_or(0.0),
          "only with --cem-sigma-cap (the cap it falls from)");
  require(elite >= 0 && elite <= best_list_size && elite < population, "elite", elite,
          "0..best-list and below population");
  require(std::isfinite(init_sigma) && init_sigma > 0.0, "init-sigma", init_sigma, "> 0");
  require(screen == 0 || (screen > population && screen <= 1000000), "screen", screen,
          "0 (none) or above --population, up to 1000000");
  require(screen_episodes >= 1 && screen_episodes <= 1000000, "screen-episodes", screen_episodes, "1..1000000");
  require(screen == 0 || init_genes.empty(), "screen", screen, "0 with --init-policy (it screens random genes)");
  require(race_episodes >= 0 && race_episodes <= 1000000, "race-episodes", race_episodes, "0 (none) or 1..1000000");
  require(race_episodes == 0 || static_cast<std::size_t>(population) >= 2 * race_keep(), "race-episodes", race_episodes,
          "0 unless --population is at least twice max(--cem-elite, --best-list), so that a rung can halve");
  require(restart_every >= 0 && restart_every <= 1000000, "restart-every", restart_every, "0 (never) or 1..1000000");
  require(episodes_per_match >= 0 && episodes_per_match <= 1000000, "episodes-per-match", episodes_per_match,
          "0..1000000 (0: one match per evaluation)");
  require(init_genes.empty() || init_genes.size() == layout.gene_count(), "init-policy", init_genes.size(),
          "a network of the trainer's layout (genes)");
  for (const double g : init_genes)
    require(g >= bounds.lo && g <= bounds.hi, "init-policy", g, "genes within the gene bounds");
  require(std::isfinite(bounds.lo), "gene-min", bounds.lo, "a finite number");
  require(std::isfinite(bounds.hi) && bounds.hi > bounds.lo, "gene-max", bounds.hi, "a finite number > --gene-min");
  require(layout.keepers >= 2 && layout.keepers <= 11, "keepers", layout.keepers, "2..11");
  require(layout.takers >= 1 && layout.takers <= 11, "takers", layout.takers, "1..11");
  for (const int h : layout.hidden_sizes) require(h >= 1 && h <= 4096, "hidden", h, "1..4096 per layer");
  // With tied passes the file's hidden layers hold one network an action side by side.
  for (const int h : layout.hidden_sizes) {
    require(!layout.tied_passes || h * layout.keepers <= 4096, "hidden", h, "1..4096 / keepers with --tied-passes");
  }
  require(std::isfinite(layout.pass_scale) && layout.pass_scale > 0.0, "tied-pass-scale", layout.pass_scale, "> 0");
  require(layout.tied_passes || layout.pass_scale == 1.0, "tied-pass-scale", layout.pass_scale,
          "1 unless --tied-passes (it scales the tied pass scores)");
}

nlohmann::json to_json(const GaConfig& c) {
  nlohmann::json j{{"seed", c.seed},
                   {"population", c.population},
                   {"mutation-rate", c.mutation_rate},
                   {"mutation-sigma", c.mutation_sigma},
                   {"mutation-distribution", mutation_distribution_name(c.mutation_distribution)},
                   {"crossover-rate", c.crossover_rate},
                   {"nb", c.episodes_best},
                   {"nd", c.episodes_generation},
                   {"na", c.episodes_final},
                   {"generations", c.max_generations},
                   {"convergence", c.convergence_limit},
                   {"best-list", c.best_list_size},
                   {"elite", c.elite},
                   {"init-genes", c.init_genes},
                   {"init-sigma", c.init_sigma},
                   {"common-seeds", c.common_seeds},
                   {"episodes-per-match", c.episodes_per_match},
                   {"roulette-window", c.roulette_window},
                   {"tournament", c.tournament},
                   {"cem-elite", c.cem_elite},
                   {"cem-sigma-floor", c.cem_sigma_floor},
                   {"gene-min", c.bounds.lo},
                   {"gene-max", c.bounds.hi},
                   {"keepers", c.layout.keepers},
                   {"takers", c.layout.takers},
                   {"hidden", c.layout.hidden_sizes},
                   {"biases", c.layout.biases},
                   {"shared-network", c.layout.shared},
                   {"tied-passes", c.layout.tied_passes}};
  // Written only when set, so the checkpoints of runs without a schedule read as before.
  if (c.cem_sigma_floor_end) j["cem-sigma-floor-end"] = *c.cem_sigma_floor_end;
  if (c.cem_sigma_cap) j["cem-sigma-cap"] = *c.cem_sigma_cap;
  if (c.cem_sigma_cap_end) j["cem-sigma-cap-end"] = *c.cem_sigma_cap_end;
  if (c.remeasure_best_list) j["remeasure-best-list"] = true;
  if (c.screen > 0) {
    j["screen"] = c.screen;
    j["screen-episodes"] = c.screen_episodes;
  }
  if (c.race_episodes > 0) j["race-episodes"] = c.race_episodes;
  if (c.restart_every > 0) j["restart-every"] = c.restart_every;
  if (c.layout.pass_scale != 1.0) j["tied-pass-scale"] = c.layout.pass_scale;
  return j;
}

GaConfig ga_config_from_json(const nlohmann::json& j, GaConfig c) {
  if (!j.is_object()) throw std::invalid_argument("GA configuration must be a JSON object");
  try {
    for (const auto& [key, value] : j.items()) {
      if (key == "seed")
        c.seed = value.get<std::uint64_t>();
      else if (key == "population")
        c.population = value.get<int>();
      else if (key == "mutation-rate")
        c.mutation_rate = value.get<double>();
      else if (key == "mutation-sigma")
        c.mutation_sigma = value.get<double>();
      else if (key == "mutation-distribution") {
        c.mutation_distribution = mutation_distribution_from_name(value.get<std::string>());
      } else if (key == "crossover-rate")
        c.crossover_rate = value.get<double>();
      else if (key == "nb")
        c.episodes_best = value.get<int>();
      else if (key == "nd")
        c.episodes_generation = value.get<int>();
      else if (key == "na")
        c.episodes_final = value.get<int>();
      else if (key == "generations")
        c.max_generations = value.get<int>();
      else if (key == "convergence")
        c.convergence_limit = value.get<int>();
      else if (key == "best-list")
        c.best_list_size = value.get<int>();
      else if (key == "elite")
        c.elite = value.get<int>();
      else if (key == "init-genes")
        c.init_genes = value.get<std::vector<double>>();
      else if (key == "init-sigma")
        c.init_sigma = value.get<double>();
      else if (key == "common-seeds")
        c.common_seeds = value.get<bool>();
      else if (key == "episodes-per-match")
        c.episodes_per_match = value.get<int>();
      else if (key == "roulette-window")
        c.roulette_window = value.get<bool>();
      else if (key == "tournament")
        c.tournament = value.get<int>();
      else if (key == "cem-elite")
        c.cem_elite = value.get<int>();
      else if (key == "cem-sigma-floor")
        c.cem_sigma_floor = value.get<double>();
      else if (key == "cem-sigma-floor-end")
        c.cem_sigma_floor_end = value.is_null() ? std::nullopt : std::optional<double>(value.get<double>());
      else if (key == "cem-sigma-cap")
        c.cem_sigma_cap = value.is_null() ? std::nullopt : std::optional<double>(value.get<double>());
      else if (key == "cem-sigma-cap-end")
        c.cem_sigma_cap_end = value.is_null() ? std::nullopt : std::optional<double>(value.get<double>());
      else if (key == "remeasure-best-list")
        c.remeasure_best_list = value.get<bool>();
      else if (key == "screen")
        c.screen = value.get<int>();
      else if (key == "screen-episodes")
        c.screen_episodes = value.get<int>();
      else if (key == "race-episodes")
        c.race_episodes = value.get<int>();
      else if (key == "restart-every")
        c.restart_every = value.get<int>();
      else if (key == "gene-min")
        c.bounds.lo = value.get<double>();
      else if (key == "gene-max")
        c.bounds.hi = value.get<double>();
      else if (key == "keepers")
        c.layout.keepers = value.get<int>();
      else if (key == "takers")
        c.layout.takers = value.get<int>();
      else if (key == "hidden")
        c.layout.hidden_sizes = value.get<std::vector<int>>();
      else if (key == "biases")
        c.layout.biases = value.get<bool>();
      else if (key == "shared-network")
        c.layout.shared = value.get<bool>();
      else if (key == "tied-passes")
        c.layout.tied_passes = value.get<bool>();
      else if (key == "tied-pass-scale")
        c.layout.pass_scale = value.get<double>();
      else
        throw std::invalid_argument("unknown GA parameter \"" + key + "\"");
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("GA configuration: ") + e.what());
  }
  return c;
}

}  // namespace trainer
