// Tests of the evaluator settings' JSON form (kept in checkpoints): round trip, older checkpoints, bad input.
#include "trainer/evaluator_factory.hpp"

#include <gtest/gtest.h>

#include "keepaway_agent/join_gaps.hpp"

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

  s.join_cycles = keepaway::kSeededJoinGaps;
  EXPECT_EQ(to_json(s).at("join_cycles"), "seeded");
  EXPECT_EQ(evaluator_settings_from_json(to_json(s)).join_cycles, keepaway::kSeededJoinGaps);

  nlohmann::json numeric = j;
  numeric["join_cycles"] = 2;  // checkpoints from before "seeded" hold a number
  EXPECT_EQ(evaluator_settings_from_json(numeric).join_cycles, 2);
  numeric["join_cycles"] = -1;
  EXPECT_THROW(evaluator_settings_from_json(numeric), std::invalid_argument);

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
