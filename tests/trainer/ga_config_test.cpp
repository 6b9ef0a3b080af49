// Tests of GaConfig: thesis defaults, a table of invalid values (message names the flag), JSON round trip.
#include "trainer/ga_config.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace trainer {
namespace {

TEST(GaConfig, ThesisDefaults) {
  const GaConfig c;
  EXPECT_EQ(c.population, 50);
  EXPECT_DOUBLE_EQ(c.mutation_rate, 0.1);
  EXPECT_DOUBLE_EQ(c.crossover_rate, 0.5);
  EXPECT_EQ(c.episodes_best, 50);
  EXPECT_EQ(c.episodes_generation, 10);
  EXPECT_EQ(c.episodes_final, 100);
  EXPECT_EQ(c.max_generations, 200);
  EXPECT_EQ(c.convergence_limit, 50);
  EXPECT_EQ(c.best_list_size, 10);
  EXPECT_EQ(c.elite, 0);       // the thesis keeps no elite
  EXPECT_EQ(c.tournament, 0);  // ... and selects by roulette wheel
  EXPECT_EQ(c.cem_elite, 0);   // ... and breeds by crossover and mutation
  EXPECT_EQ(c.layout.gene_count(), 117u);
  EXPECT_NO_THROW(c.validate());
}

TEST(GaConfig, InvalidValuesNameTheFlag) {
  const std::vector<std::pair<std::function<void(GaConfig&)>, std::string>> table = {
      {[](GaConfig& c) { c.population = 1; }, "--population 1"},
      {[](GaConfig& c) { c.mutation_rate = 1.5; }, "--mutation-rate 1.5"},
      {[](GaConfig& c) { c.mutation_sigma = 0.0; }, "--mutation-sigma 0"},
      {[](GaConfig& c) { c.crossover_rate = -0.1; }, "--crossover-rate -0.1"},
      {[](GaConfig& c) { c.episodes_best = 0; }, "--nb 0"},
      {[](GaConfig& c) { c.episodes_generation = 0; }, "--nd 0"},
      {[](GaConfig& c) { c.episodes_final = -3; }, "--na -3"},
      {[](GaConfig& c) { c.max_generations = -1; }, "--generations -1"},
      {[](GaConfig& c) { c.convergence_limit = 0; }, "--convergence 0"},
      {[](GaConfig& c) { c.best_list_size = 51; }, "--best-list 51"},
      {[](GaConfig& c) { c.elite = 11; }, "--elite 11"},
      {[](GaConfig& c) { c.elite = -1; }, "--elite -1"},
      {[](GaConfig& c) { c.tournament = -1; }, "--tournament -1"},
      {[](GaConfig& c) { c.tournament = 51; }, "--tournament 51"},
      {[](GaConfig& c) { c.cem_elite = 1; }, "--cem-elite 1"},
      {[](GaConfig& c) { c.cem_elite = 51; }, "--cem-elite 51"},
      {[](GaConfig& c) { c.cem_sigma_floor = -0.5; }, "--cem-sigma-floor -0.5"},
      {[](GaConfig& c) { c.cem_sigma_floor_end = -0.1; }, "--cem-sigma-floor-end -0.1"},
      {[](GaConfig& c) { c.screen = 50; }, "--screen 50"},
      {[](GaConfig& c) { c.screen_episodes = 0; }, "--screen-episodes 0"},
      {[](GaConfig& c) {
         c.screen = 500;
         c.init_genes.assign(117, 0.0);
       },
       "--screen 500"},
      {[](GaConfig& c) { c.race_episodes = -1; }, "--race-episodes -1"},
      {[](GaConfig& c) {
         c.race_episodes = 4;
         c.cem_elite = 30;  // 50 chromosomes cannot halve down to 30
       },
       "--race-episodes 4"},
      {[](GaConfig& c) { c.restart_every = -5; }, "--restart-every -5"},
      {[](GaConfig& c) { c.cem_sigma_cap = 0.0; }, "--cem-sigma-cap 0"},
      {[](GaConfig& c) { c.cem_sigma_cap_end = 0.1; }, "--cem-sigma-cap-end 0.1"},
      {[](GaConfig& c) { c.bounds.hi = -2.0; }, "--gene-max -2"},
      {[](GaConfig& c) { c.layout.keepers = 1; }, "--keepers 1"},
      {[](GaConfig& c) { c.layout.takers = 0; }, "--takers 0"},
      {[](GaConfig& c) { c.layout.hidden_sizes = {0}; }, "--hidden 0"},
      {[](GaConfig& c) {
         c.layout.hidden_sizes = {2000};  // 3 x 2000 units in the file's hidden layer
         c.layout.tied_passes = true;
       },
       "--hidden 2000"},
      {[](GaConfig& c) { c.layout.pass_scale = 0.01; }, "--tied-pass-scale 0.01"},
      {[](GaConfig& c) {
         c.layout.tied_passes = true;
         c.layout.pass_scale = 0.0;
       },
       "--tied-pass-scale 0"},
  };
  for (const auto& [mutate, expected] : table) {
    GaConfig c;
    mutate(c);
    try {
      c.validate();
      ADD_FAILURE() << "accepted: " << expected;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("allowed"), std::string::npos) << e.what();
    }
  }
}

TEST(GaConfig, JsonRoundTripAndUnknownKeys) {
  GaConfig c;
  c.seed = 99;
  c.population = 20;
  c.layout.hidden_sizes = {4};
  c.layout.biases = true;
  c.elite = 2;
  c.tournament = 3;
  c.cem_elite = 4;
  c.cem_sigma_floor = 0.3;
  c.mutation_distribution = MutationDistribution::kCauchy;
  c.layout.shared = true;
  c.layout.tied_passes = true;
  EXPECT_EQ(ga_config_from_json(to_json(c)), c);
  EXPECT_FALSE(to_json(c).contains("cem-sigma-floor-end"));  // unset: a checkpoint reads as one written before it
  c.cem_sigma_floor_end = 0.05;
  EXPECT_EQ(ga_config_from_json(to_json(c)), c);
  EXPECT_FALSE(to_json(c).contains("screen"));
  c.screen = 1000;
  c.screen_episodes = 3;
  EXPECT_EQ(ga_config_from_json(to_json(c)), c);
  EXPECT_FALSE(to_json(c).contains("remeasure-best-list"));
  c.remeasure_best_list = true;
  EXPECT_EQ(ga_config_from_json(to_json(c)), c);
  EXPECT_FALSE(to_json(c).contains("race-episodes"));
  c.race_episodes = 6;
  EXPECT_EQ(ga_config_from_json(to_json(c)), c);
  EXPECT_FALSE(to_json(c).contains("cem-sigma-cap"));
  c.cem_sigma_cap = 2.0;
  c.cem_sigma_cap_end = 0.1;
  EXPECT_EQ(ga_config_from_json(to_json(c)), c);
  EXPECT_FALSE(to_json(c).contains("restart-every"));
  c.restart_every = 50;
  EXPECT_EQ(ga_config_from_json(to_json(c)), c);
  EXPECT_FALSE(to_json(c).contains("tied-pass-scale"));
  c.layout.pass_scale = 0.01;
  EXPECT_EQ(ga_config_from_json(to_json(c)), c);
  EXPECT_THROW(ga_config_from_json(nlohmann::json{{"mutation-distribution", "uniform"}}), std::invalid_argument);
  EXPECT_THROW(ga_config_from_json(nlohmann::json{{"popluation", 3}}), std::invalid_argument);
  EXPECT_THROW(ga_config_from_json(nlohmann::json{{"population", "many"}}), std::invalid_argument);
}

TEST(GenomeLayout, GeneCounts) {
  GenomeLayout l;
  EXPECT_EQ(l.inputs(), 13);
  EXPECT_EQ(l.gene_count(), 3u * 13u * 3u);
  l.biases = true;
  EXPECT_EQ(l.gene_count(), 3u * (13u * 3u + 3u));
  l.hidden_sizes = {5};
  EXPECT_EQ(l.genes_per_keeper(), 13u * 5u + 5u + 5u * 3u + 3u);
  GenomeLayout four{4, 3, {}, false};
  EXPECT_EQ(four.inputs(), 19);
  EXPECT_EQ(four.gene_count(), 4u * 19u * 4u);
  four.shared = true;
  EXPECT_EQ(four.gene_count(), 19u * 4u);
}

}  // namespace
}  // namespace trainer
