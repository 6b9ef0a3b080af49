// The three-phase schedule: random population measured with N_B -> best list; generations measured with N_D whose
// best re-measured with N_B may enter the list; the list re-measured with N_A picks the result.
#include "trainer/three_phase.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "trainer/cross_entropy.hpp"
#include "trainer/operators.hpp"

namespace trainer {

ThreePhaseGa::ThreePhaseGa(GaConfig config, Evaluator& evaluator, std::shared_ptr<spdlog::logger> logger)
    : config_(std::move(config)), evaluator_(evaluator), log_(std::move(logger)) {
  config_.validate();
  if (!log_) throw std::invalid_argument("ThreePhaseGa: logger required");
}

GaState ThreePhaseGa::initial_state() const {
  GaState s;
  s.streams = make_streams(config_.seed);
  return s;
}

void ThreePhaseGa::evaluate_(Population& inds, int episodes, const char* tag, GaState& state, GenerationRow& row) {
  if (inds.empty()) return;
  // Each evaluation is one match, or (--episodes-per-match M) ceil(episodes / M) matches of at most M episodes.
  const int per_match = config_.episodes_per_match > 0 ? std::min(config_.episodes_per_match, episodes) : episodes;
  const int matches = (episodes + per_match - 1) / per_match;
  std::vector<std::uint64_t> common;
  if (config_.common_seeds) {
    for (int m = 0; m < matches; ++m) common.push_back(state.streams.evaluation());
  }
  std::vector<EvalRequest> requests;
  requests.reserve(inds.size() * static_cast<std::size_t>(matches));
  for (Individual& ind : inds) {
    for (int m = 0; m < matches; ++m) {
      EvalRequest r;
      r.genome = &ind.genome;
      r.episodes = std::min(per_match, episodes - m * per_match);
      r.seed = config_.common_seeds ? common[static_cast<std::size_t>(m)] : state.streams.evaluation();
      // fmt, not operator+: GCC 12 at -O3 warns falsely (-Wrestrict) on chains of string temporaries here.
      r.label = matches > 1 ? fmt::format("g{}-id{}-{}-m{}", row.generation, ind.id, tag, m)
                            : fmt::format("g{}-id{}-{}", row.generation, ind.id, tag);
      requests.push_back(std::move(r));
    }
  }
  const std::vector<EvalResult> results = evaluator_.evaluate(requests);
  if (results.size() != requests.size()) throw EvaluationError("evaluator returned a wrong number of results");
  for (std::size_t i = 0; i < inds.size(); ++i) {
    double sum = 0.0;
    for (int m = 0; m < matches; ++m) {
      const std::size_t k = i * static_cast<std::size_t>(matches) + static_cast<std::size_t>(m);
      const auto& d = results[k].durations_s;
      if (d.size() != static_cast<std::size_t>(requests[k].episodes)) {
        throw EvaluationError("evaluation " + requests[k].label + " returned " + std::to_string(d.size()) +
                              " episodes, expected " + std::to_string(requests[k].episodes));
      }
      for (const double x : d) sum += x;
    }
    inds[i].fitness = sum / static_cast<double>(episodes);
    inds[i].episodes = episodes;
  }
  row.evaluations += static_cast<std::int64_t>(inds.size());
  row.episodes += static_cast<std::int64_t>(inds.size()) * episodes;
  state.total_evaluations += static_cast<std::int64_t>(inds.size());
  state.total_episodes += static_cast<std::int64_t>(inds.size()) * episodes;
}

Population ThreePhaseGa::breed(const Population& parents, GaState& state, int generation) const {
  std::vector<double> fitness;
  fitness.reserve(parents.size());
  for (const Individual& p : parents) fitness.push_back(p.fitness);
  if (config_.roulette_window && !fitness.empty()) {
    const double low = *std::min_element(fitness.begin(), fitness.end());
    for (double& f : fitness) f -= low;  // the worst gets weight 0; all equal falls back to uniform
  }
  Population children;
  const auto size = static_cast<std::size_t>(config_.population);
  children.reserve(size + 1);
  // Elitism (0 in the thesis): the best of the best list go on unchanged.
  std::vector<const Individual*> elite;
  for (const Individual& b : state.best_list) elite.push_back(&b);
  std::stable_sort(elite.begin(), elite.end(),
                   [](const Individual* x, const Individual* y) { return x->fitness > y->fitness; });
  elite.resize(std::min(elite.size(), static_cast<std::size_t>(config_.elite)));
  for (const Individual* e : elite) children.push_back(*e);
  if (config_.cem_elite > 0) {
    const double floor =
        linear_schedule_at(config_.cem_sigma_floor, config_.cem_sigma_floor_end, generation, config_.max_generations);
    const double cap = config_.cem_sigma_cap ? linear_schedule_at(*config_.cem_sigma_cap, config_.cem_sigma_cap_end,
                                                                  generation, config_.max_generations)
                                             : std::numeric_limits<double>::infinity();
    const GeneDistribution d = fit_elite(parents, config_.cem_elite, floor, cap);
    while (children.size() < size) {
      Individual c;
      c.genome = children.size() == elite.size() ? mean_genome(d, config_.bounds)
                                                 : sample_genome(d, config_.bounds, state.streams.mutation);
      c.born = generation;
      c.id = state.next_id++;
      children.push_back(std::move(c));
    }
    return children;
  }
  while (children.size() < size) {
    auto select = [&] {
      return config_.tournament > 0 ? tournament_select(fitness, config_.tournament, state.streams.selection)
                                    : roulette_select(fitness, state.streams.selection);
    };
    const Individual& a = parents[select()];
    const Individual& b = parents[select()];
    Individual ca;
    Individual cb;
    one_point_crossover(a.genome, b.genome, config_.crossover_rate, state.streams.crossover, ca.genome, cb.genome);
    for (Individual* c : {&ca, &cb}) {
      mutate(c->genome, config_.mutation_distribution, config_.mutation_rate, config_.mutation_sigma, config_.bounds,
             state.streams.mutation);
      c->born = generation;
    }
    ca.id = state.next_id++;
    children.push_back(std::move(ca));
    if (children.size() < size) {
      cb.id = state.next_id++;
      children.push_back(std::move(cb));
    }
  }
  return children;
}

void ThreePhaseGa::draw_start_(GaState& state, GenerationRow& row) {
  state.population.clear();
  const int drawn = config_.screen > 0 ? config_.screen : config_.population;
  for (int i = 0; i < drawn; ++i) {
    Individual ind;
    ind.id = state.next_id++;
    ind.born = row.generation;
    if (config_.init_genes.empty()) {
      ind.genome = random_genome(config_.layout.gene_count(), config_.bounds, state.streams.init);
    } else {
      ind.genome.genes = config_.init_genes;
      if (i > 0) mutate_gaussian(ind.genome, 1.0, config_.init_sigma, config_.bounds, state.streams.init);
    }
    state.population.push_back(std::move(ind));
  }
  if (config_.screen > 0) screen_(state, row);
}

void ThreePhaseGa::pre_evolution_(GaState& state) {
  GenerationRow row;
  row.generation = 0;
  draw_start_(state, row);
  evaluate_(state.population, config_.episodes_best, "nb", state, row);
  BestList list(static_cast<std::size_t>(config_.best_list_size));
  list.seed_from(state.population);
  state.best_list = list.items();
  const auto order = rank_by_fitness(state.population);
  row.best = state.population[order.front()].fitness;
  row.mean = mean_fitness(state.population);
  row.best_list_min = list.min_fitness();
  row.best_list_max = list.max_fitness();
  state.history.push_back(row);
  state.generation = 0;
  state.stall = 0;
  state.phase = config_.max_generations > 0 ? Phase::kEvolution : Phase::kPostEvolution;
  if (config_.max_generations == 0) state.stop_reason = "max generations";
}

void ThreePhaseGa::screen_(GaState& state, GenerationRow& row) {
  const auto keep = static_cast<std::size_t>(config_.population);
  race_(state, row, config_.screen_episodes, keep, "screen", spdlog::level::info);
  Population survivors;
  survivors.reserve(keep);
  for (const std::size_t i : rank_by_fitness(state.population)) {
    if (survivors.size() == keep) break;
    survivors.push_back(state.population[i]);
  }
  state.population = std::move(survivors);
}

void ThreePhaseGa::race_(GaState& state, GenerationRow& row, int episodes, std::size_t keep, const std::string& tag,
                         spdlog::level::level_enum level) {
  Population& pop = state.population;
  for (Individual& ind : pop) {
    ind.fitness = 0.0;
    ind.episodes = 0;
  }
  keep = std::min(keep, pop.size());
  std::vector<std::size_t> in(pop.size());
  std::iota(in.begin(), in.end(), std::size_t{0});
  for (int rung = 0;; ++rung) {
    // Each rung's episodes are new; a chromosome's fitness is the mean over all the episodes it has played.
    Population measured;
    measured.reserve(in.size());
    for (const std::size_t i : in) measured.push_back(pop[i]);
    evaluate_(measured, episodes, fmt::format("{}{}", tag, rung).c_str(), state, row);
    for (std::size_t k = 0; k < in.size(); ++k) pool_measurement(pop[in[k]], measured[k].fitness, measured[k].episodes);
    // Those in play have played more episodes than any that dropped out, so they lead the ranking.
    const std::vector<std::size_t> order = rank_by_fitness(pop);
    in.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(in.size()));
    double sum = 0.0;
    for (const std::size_t i : in) sum += pop[i].fitness;
    const std::size_t kept = std::max(keep, in.size() / 2);
    log_->log(level, "{} rung {}: {} chromosomes, {} episodes each ({} new), best {:.2f} s, mean {:.2f} s; {} go on",
              tag, rung, in.size(), pop[in.front()].episodes, episodes, pop[in.front()].fitness,
              sum / static_cast<double>(in.size()), kept);
    if (kept == keep) return;
    in.resize(kept);
    episodes *= 2;
  }
}

void ThreePhaseGa::measure_generation_(GaState& state, GenerationRow& row) {
  if (config_.race_episodes > 0) {
    race_(state, row, config_.race_episodes, config_.race_keep(), "race", spdlog::level::debug);
    return;
  }
  evaluate_(state.population, config_.episodes_generation, "nd", state, row);
}

void ThreePhaseGa::generation_(GaState& state) {
  const int g = state.generation + 1;
  GenerationRow row;
  row.generation = g;
  const bool restart = config_.restart_every > 0 && g > 1 && (g - 1) % config_.restart_every == 0;
  if (restart) {
    draw_start_(state, row);
    log_->info("generation {}: a restart, {} new chromosomes{}; the best list kept", g, state.population.size(),
               config_.screen > 0 ? fmt::format(" raced from {}", config_.screen) : std::string());
  } else {
    state.population = breed(state.population, state, g);
  }
  // A screened restart has been measured by its race already.
  if (!restart || config_.screen == 0) measure_generation_(state, row);

  BestList list(static_cast<std::size_t>(config_.best_list_size));
  list.assign(state.best_list);
  const double before_max = list.max_fitness();
  if (config_.remeasure_best_list) {
    std::vector<Individual> members = list.items();
    evaluate_(members, config_.episodes_best, "nb-again", state, row);
    for (const Individual& m : members) list.offer(m);  // the same id: pooled with its earlier episodes
  }
  // The k best of the generation that beat the list's minimum are re-measured with N_B episodes.
  std::vector<Individual> candidates;
  for (const std::size_t i : rank_by_fitness(state.population)) {
    if (candidates.size() >= static_cast<std::size_t>(config_.best_list_size)) break;
    if (!list.beats_minimum(state.population[i].fitness)) break;  // ranked: the rest cannot beat it either
    candidates.push_back(state.population[i]);
  }
  evaluate_(candidates, config_.episodes_best, "nb", state, row);
  int entered = 0;
  for (const Individual& c : candidates) entered += list.offer(c) ? 1 : 0;
  state.best_list = list.items();

  const auto order = rank_by_fitness(state.population);
  row.best = state.population[order.front()].fitness;
  row.mean = mean_fitness(state.population);
  row.best_list_min = list.min_fitness();
  row.best_list_max = list.max_fitness();
  state.history.push_back(row);
  state.generation = g;
  state.stall = list.max_fitness() > before_max ? 0 : state.stall + 1;
  log_->debug("generation {}: {} candidates re-measured, {} entered the best list", g, candidates.size(), entered);
  if (g >= config_.max_generations) {
    state.phase = Phase::kPostEvolution;
    state.stop_reason = "max generations";
  } else if (state.stall >= config_.convergence_limit) {
    state.phase = Phase::kPostEvolution;
    state.stop_reason = "converged";
  }
}

void ThreePhaseGa::post_evolution_(GaState& state) {
  GenerationRow scratch;  // post-evolution is counted in the totals, not in generations.csv
  scratch.generation = state.generation + 1;
  state.final_scores = state.best_list;
  evaluate_(state.final_scores, config_.episodes_final, "na", state, scratch);
  BestList ranked(state.final_scores.size());
  ranked.assign(state.final_scores);
  state.final_scores = ranked.items();
  state.phase = Phase::kDone;
}

void ThreePhaseGa::step(GaState& state) {
  switch (state.phase) {
    case Phase::kPreEvolution: pre_evolution_(state); break;
    case Phase::kEvolution: generation_(state); break;
    case Phase::kPostEvolution: post_evolution_(state); break;
    case Phase::kDone: break;
  }
}

void ThreePhaseGa::evolve(GaState& state, const StepCallback& after_step, const std::function<bool()>& stop) {
  while (state.phase != Phase::kDone) {
    step(state);
    if (after_step) after_step(state);
    if (stop && stop()) return;
  }
}

const Individual& ThreePhaseGa::result(const GaState& state) {
  if (state.phase != Phase::kDone || state.final_scores.empty()) {
    throw std::logic_error("the run has not finished post-evolution");
  }
  return state.final_scores.front();
}

}  // namespace trainer
