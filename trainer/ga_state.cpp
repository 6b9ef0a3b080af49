// GaState helpers: phase names, stream construction, and the JSON form used by checkpoints.
#include "trainer/ga_state.hpp"

#include <stdexcept>

#include "trainer/random_streams.hpp"

namespace trainer {

const char* phase_name(Phase phase) {
  switch (phase) {
    case Phase::kPreEvolution: return "pre-evolution";
    case Phase::kEvolution: return "evolution";
    case Phase::kPostEvolution: return "post-evolution";
    case Phase::kDone: return "done";
  }
  return "?";
}

namespace {

Phase phase_from_name(const std::string& name) {
  for (const Phase p : {Phase::kPreEvolution, Phase::kEvolution, Phase::kPostEvolution, Phase::kDone}) {
    if (name == phase_name(p)) return p;
  }
  throw std::invalid_argument("unknown phase \"" + name + "\"");
}

nlohmann::json row_json(const GenerationRow& r) {
  return {{"generation", r.generation},
          {"best", r.best},
          {"mean", r.mean},
          {"best_list_min", r.best_list_min},
          {"best_list_max", r.best_list_max},
          {"evaluations", r.evaluations},
          {"episodes", r.episodes},
          {"wall_s", r.wall_s}};
}

GenerationRow row_from_json(const nlohmann::json& j) {
  GenerationRow r;
  r.generation = j.at("generation").get<int>();
  r.best = j.at("best").get<double>();
  r.mean = j.at("mean").get<double>();
  r.best_list_min = j.at("best_list_min").get<double>();
  r.best_list_max = j.at("best_list_max").get<double>();
  r.evaluations = j.at("evaluations").get<std::int64_t>();
  r.episodes = j.at("episodes").get<std::int64_t>();
  r.wall_s = j.at("wall_s").get<double>();
  return r;
}

nlohmann::json individuals_json(const std::vector<Individual>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const Individual& ind : v) a.push_back(to_json(ind));
  return a;
}

std::vector<Individual> individuals_from_json(const nlohmann::json& j) {
  std::vector<Individual> v;
  for (const auto& e : j) v.push_back(individual_from_json(e));
  return v;
}

}  // namespace

GaStreams make_streams(std::uint64_t seed) {
  return GaStreams{std::mt19937_64(derive_seed(seed, "ga.init")), std::mt19937_64(derive_seed(seed, "ga.selection")),
                   std::mt19937_64(derive_seed(seed, "ga.crossover")),
                   std::mt19937_64(derive_seed(seed, "ga.mutation")),
                   std::mt19937_64(derive_seed(seed, "ga.evaluation"))};
}

nlohmann::json to_json(const Individual& ind) {
  return {{"id", ind.id},
          {"born", ind.born},
          {"fitness", ind.fitness},
          {"episodes", ind.episodes},
          {"genes", ind.genome.genes}};
}

Individual individual_from_json(const nlohmann::json& j) {
  Individual ind;
  ind.id = j.at("id").get<std::uint64_t>();
  ind.born = j.at("born").get<int>();
  ind.fitness = j.at("fitness").get<double>();
  ind.episodes = j.at("episodes").get<int>();
  ind.genome.genes = j.at("genes").get<std::vector<double>>();
  return ind;
}

nlohmann::json to_json(const GaState& s) {
  nlohmann::json history = nlohmann::json::array();
  for (const GenerationRow& r : s.history) history.push_back(row_json(r));
  return {{"phase", phase_name(s.phase)},
          {"generation", s.generation},
          {"next_id", s.next_id},
          {"population", individuals_json(s.population)},
          {"best_list", individuals_json(s.best_list)},
          {"stall", s.stall},
          {"streams",
           {{"ga.init", engine_state(s.streams.init)},
            {"ga.selection", engine_state(s.streams.selection)},
            {"ga.crossover", engine_state(s.streams.crossover)},
            {"ga.mutation", engine_state(s.streams.mutation)},
            {"ga.evaluation", engine_state(s.streams.evaluation)}}},
          {"history", history},
          {"final_scores", individuals_json(s.final_scores)},
          {"total_evaluations", s.total_evaluations},
          {"total_episodes", s.total_episodes},
          {"stop_reason", s.stop_reason}};
}

GaState ga_state_from_json(const nlohmann::json& j) {
  try {
    GaState s;
    s.phase = phase_from_name(j.at("phase").get<std::string>());
    s.generation = j.at("generation").get<int>();
    s.next_id = j.at("next_id").get<std::uint64_t>();
    s.population = individuals_from_json(j.at("population"));
    s.best_list = individuals_from_json(j.at("best_list"));
    s.stall = j.at("stall").get<int>();
    const auto& st = j.at("streams");
    s.streams.init = engine_from_state(st.at("ga.init").get<std::string>());
    s.streams.selection = engine_from_state(st.at("ga.selection").get<std::string>());
    s.streams.crossover = engine_from_state(st.at("ga.crossover").get<std::string>());
    s.streams.mutation = engine_from_state(st.at("ga.mutation").get<std::string>());
    s.streams.evaluation = engine_from_state(st.at("ga.evaluation").get<std::string>());
    for (const auto& r : j.at("history")) s.history.push_back(row_from_json(r));
    s.final_scores = individuals_from_json(j.at("final_scores"));
    s.total_evaluations = j.at("total_evaluations").get<std::int64_t>();
    s.total_episodes = j.at("total_episodes").get<std::int64_t>();
    s.stop_reason = j.at("stop_reason").get<std::string>();
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("malformed GA state: ") + e.what());
  }
}

}  // namespace trainer
