// The trainer's evaluators, built in one place.
#include "trainer/inprocess/evaluator_registry.hpp"

#include "trainer/inprocess/in_process_evaluator.hpp"

namespace trainer::inprocess {

const std::vector<std::string>& evaluator_kinds() {
  static const std::vector<std::string> kinds{"inprocess", "process", "fake"};
  return kinds;
}

std::unique_ptr<Evaluator> make_any_evaluator(const EvaluatorSettings& s, const GenomeLayout& layout,
                                              std::shared_ptr<spdlog::logger> logger, bool paired_episodes) {
  if (s.kind != "inprocess") return make_evaluator(s, layout, std::move(logger));
  InProcessEvaluatorOptions o;
  o.layout = layout;
  o.jobs = s.process.jobs;
  o.server_args = s.process.server_args;
  o.paired_episodes = paired_episodes;
  o.join_cycles = s.join_cycles;
  return std::make_unique<InProcessEvaluator>(o, std::move(logger));
}

decltype(RunSpec::evaluator_factory) evaluator_factory(bool paired_episodes) {
  return [paired_episodes](const EvaluatorSettings& s, const GenomeLayout& layout,
                           std::shared_ptr<spdlog::logger> logger) {
    return make_any_evaluator(s, layout, std::move(logger), paired_episodes);
  };
}

}  // namespace trainer::inprocess
