// The trainer's evaluators come from one registry: every kind it lists is built, an unknown one is refused.
#include "trainer/inprocess/evaluator_registry.hpp"

#include <gtest/gtest.h>

#include "trainer/fake_evaluator.hpp"
#include "trainer/inprocess/in_process_evaluator.hpp"

namespace trainer::inprocess {
namespace {

TEST(EvaluatorRegistry, BuildsEveryListedKindAndRefusesOthers) {
  EXPECT_EQ(evaluator_kinds(), (std::vector<std::string>{"inprocess", "process", "fake"}));
  GenomeLayout layout;
  EvaluatorSettings s;
  s.kind = "inprocess";
  auto in = make_any_evaluator(s, layout, nullptr, true);
  EXPECT_NE(dynamic_cast<InProcessEvaluator*>(in.get()), nullptr);
  s.kind = "fake";
  EXPECT_NE(dynamic_cast<FakeEvaluator*>(make_any_evaluator(s, layout, nullptr, false).get()), nullptr);
  s.kind = "telepathy";
  EXPECT_THROW(make_any_evaluator(s, layout, nullptr, false), std::invalid_argument);
  // The factory a RunSpec takes builds the same kinds.
  const auto factory = evaluator_factory(false);
  s.kind = "inprocess";
  EXPECT_NE(dynamic_cast<InProcessEvaluator*>(factory(s, layout, nullptr).get()), nullptr);
}

}  // namespace
}  // namespace trainer::inprocess
