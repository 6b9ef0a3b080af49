// Tests of the evaluator settings' JSON form (kept in checkpoints): round trip, older checkpoints, bad input.
#include "trainer/evaluator_factory.hpp"

#include <gtest/gtest.h>

namespace trainer {
namespace {

TEST(EvaluatorSettings, JsonRoundTripKeepsJoinCyclesAndReadsOlderCheckpoints) {
  EvaluatorSettings s;
  s.kind = "inprocess";
  s.join_cycles = 3;
  s.process.jobs = 2;
  const nlohmann::json j = to_json(s);
  const EvaluatorSettings back = evaluator_settings_from_json(j);
  EXPECT_EQ(back.kind, "inprocess");
  EXPECT_EQ(back.join_cycles, 3);
  EXPECT_EQ(back.process.jobs, 2);

  nlohmann::json older = j;
  older.erase("join_cycles");  // checkpoints from before the option: all players joined before the first cycle
  EXPECT_EQ(evaluator_settings_from_json(older).join_cycles, 0);

  nlohmann::json bad = j;
  bad["kind"] = "magic";
  EXPECT_THROW(evaluator_settings_from_json(bad), std::invalid_argument);
  bad = j;
  bad["join_cycles"] = "many";
  EXPECT_THROW(evaluator_settings_from_json(bad), std::invalid_argument);
}

}  // namespace
}  // namespace trainer
