// Every evaluator the trainer can use, built in one place above trainer_core: "inprocess" (matches in this process)
// here, "process" and "fake" through trainer::make_evaluator.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "trainer/evaluator_factory.hpp"
#include "trainer/training_run.hpp"

namespace trainer::inprocess {

/// The kinds --evaluator accepts, in the order help texts list them.
const std::vector<std::string>& evaluator_kinds();

/// Builds the evaluator `settings.kind` names; `paired_episodes` (--common-seeds) for in-process matches. Throws
/// std::invalid_argument on an unknown kind or bad options.
std::unique_ptr<Evaluator> make_any_evaluator(const EvaluatorSettings& settings, const GenomeLayout& layout,
                                              std::shared_ptr<spdlog::logger> logger, bool paired_episodes);

/// make_any_evaluator as RunSpec::evaluator_factory takes it.
decltype(RunSpec::evaluator_factory) evaluator_factory(bool paired_episodes);

}  // namespace trainer::inprocess
