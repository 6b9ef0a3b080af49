// The trainer's evaluators, built in one place.
#include "trainer/registry/evaluator_registry.hpp"

#include <algorithm>
#include <iostream>
#include <stdexcept>

#include <spdlog/sinks/stdout_color_sinks.h>

#include "trainer/ga_config.hpp"
#include "trainer/inprocess/in_process_evaluator.hpp"
#include "trainer/inprocess/match_setup.hpp"
#include "trainer/mpi/mpi_evaluator.hpp"

namespace trainer::registry {

const std::vector<std::string>& evaluator_kinds() {
  static const std::vector<std::string> kinds{"inprocess", "mpi", "process", "fake"};
  return kinds;
}

void validate_settings(const EvaluatorSettings& s) {
  const auto& kinds = evaluator_kinds();
  if (std::find(kinds.begin(), kinds.end(), s.kind) == kinds.end()) {
    throw std::invalid_argument("--evaluator " + s.kind + " is not known (allowed: inprocess, mpi, process, fake)");
  }
  if (s.process.minisim_flags || s.kind == "inprocess" || s.kind == "mpi") {
    inprocess::MatchSetup probe;
    probe.server_args = s.process.server_args;
    try {
      (void)inprocess::build_match_params(probe);
    } catch (const std::exception& e) {
      throw std::invalid_argument(std::string("--server-arg: ") + e.what());
    }
    return;
  }
  for (const std::string& t : s.process.server_args) {
    const auto colons = t.find("::");
    const auto eq = t.find('=');
    if (colons == std::string::npos || colons == 0 || eq == std::string::npos || eq < colons + 3) {
      throw std::invalid_argument("--server-arg " + t + " is not of the form server::NAME=VALUE");
    }
  }
}

namespace {

/// One rank's evaluator of the MPI evaluator: single requests, called from the rank's threads.
std::unique_ptr<Evaluator> rank_evaluator(const EvaluatorSettings& s, const GenomeLayout& layout,
                                          std::shared_ptr<spdlog::logger> logger, bool paired_episodes) {
  EvaluatorSettings one = s;
  one.kind = s.mpi.inner;
  one.process.jobs = 1;
  return make_any_evaluator(one, layout, std::move(logger), paired_episodes);
}

}  // namespace

std::unique_ptr<Evaluator> make_any_evaluator(const EvaluatorSettings& s, const GenomeLayout& layout,
                                              std::shared_ptr<spdlog::logger> logger, bool paired_episodes,
                                              mpi::MpiSession* session) {
  if (s.kind == "mpi") {
    GaConfig shape;
    shape.layout = layout;
    const nlohmann::json config{{"settings", to_json(s)}, {"ga", to_json(shape)}, {"paired", paired_episodes}};
    mpi::MpiEvaluatorOptions o;
    o.jobs = s.process.jobs;
    o.batch_requests = s.mpi.batch;
    o.timeout_s = s.mpi.timeout_s;
    return std::make_unique<mpi::MpiEvaluator>(session, o, config, rank_evaluator(s, layout, logger, paired_episodes),
                                               logger);
  }
  if (s.kind != "inprocess") return make_evaluator(s, layout, std::move(logger));
  inprocess::InProcessEvaluatorOptions o;
  o.layout = layout;
  o.jobs = s.process.jobs;
  o.server_args = s.process.server_args;
  o.paired_episodes = paired_episodes;
  o.join_cycles = s.join_cycles;
  return std::make_unique<inprocess::InProcessEvaluator>(o, std::move(logger));
}

decltype(RunSpec::evaluator_factory) evaluator_factory(bool paired_episodes, mpi::MpiSession* session) {
  return [paired_episodes, session](const EvaluatorSettings& s, const GenomeLayout& layout,
                                    std::shared_ptr<spdlog::logger> logger) {
    return make_any_evaluator(s, layout, std::move(logger), paired_episodes, session);
  };
}

mpi::WorkerEvaluatorFactory worker_evaluator_factory(const std::shared_ptr<spdlog::logger>& logger) {
  return [logger](const nlohmann::json& config) -> std::shared_ptr<Evaluator> {
    const EvaluatorSettings s = evaluator_settings_from_json(config.at("settings"));
    const GenomeLayout layout = ga_config_from_json(config.at("ga")).layout;
    return rank_evaluator(s, layout, logger, config.at("paired").get<bool>());
  };
}

RankStart start_rank(int* argc, char*** argv, const std::string& program) {
  RankStart start;
  try {
    start.session = mpi::MpiSession::from_environment(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
    start.worker_exit = 1;
    return start;
  }
  if (start.session && start.session->rank() != 0) {
    auto log = std::make_shared<spdlog::logger>(program + " rank " + std::to_string(start.session->rank()),
                                                std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
    start.worker_exit = mpi::serve_worker(*start.session, worker_evaluator_factory(log), log);
  }
  return start;
}

}  // namespace trainer::registry
