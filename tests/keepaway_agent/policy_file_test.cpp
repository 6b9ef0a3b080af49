// Tests of policy files: exact round trip, and a table of corrupt files with the fault each must name.
#include "keepaway_agent/policy_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

namespace keepaway {
namespace {

using ::testing::HasSubstr;

PolicyFile random_policy(int keepers, int takers, std::vector<int> hidden, std::uint64_t seed) {
  PolicyFile p = make_zero_policy(keepers, takers, hidden);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  for (auto& b : p.blocks) {
    for (auto& l : b.layers) {
      for (double& w : l.weights) w = g(rng) / 3.0;
      for (double& x : l.biases) x = g(rng) * 1e-7;
    }
  }
  InputScaling s;
  for (int i = 0; i < p.layer_sizes.front(); ++i) {
    s.offset.push_back(g(rng));
    s.scale.push_back(1.0 / 3.0 + i);
  }
  p.input_scaling = s;
  p.provenance.trainer_seed = 18446744073709551615ULL;
  p.provenance.generation = 42;
  p.provenance.fitness = 14.780000000000001;
  p.provenance.command = "trainer --seed 1 --population \"50\"";
  p.provenance.created = "2026-12-14T02:00:00Z";
  p.provenance.parameters = {{"population", 50}, {"mutation_sigma", 0.1}};
  return p;
}

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("ka_policy_test_" + std::to_string(::getpid()) + "_" + name);
}

TEST(PolicyFile, StateSizeIs4nPlus2tMinus3) {
  EXPECT_EQ(state_size(3, 2), 13);
  EXPECT_EQ(state_size(4, 3), 19);
  EXPECT_EQ(state_size(5, 4), 25);
}

TEST(PolicyFile, ZeroPolicyHasTheDeclaredShape) {
  const PolicyFile p = make_zero_policy(4, 3, {10, 5});
  EXPECT_EQ(p.layer_sizes, (std::vector<int>{19, 10, 5, 4}));
  ASSERT_EQ(p.blocks.size(), 4u);
  EXPECT_EQ(p.blocks[2].uniform, 3);
  ASSERT_EQ(p.blocks[0].layers.size(), 3u);
  EXPECT_EQ(p.blocks[0].layers[1].weights.size(), 50u);
  EXPECT_THROW(make_zero_policy(1, 2), std::invalid_argument);
}

TEST(PolicyFile, RoundTripIsExact) {
  for (auto hidden : {std::vector<int>{}, std::vector<int>{7}, std::vector<int>{6, 4}}) {
    const PolicyFile p = random_policy(3, 2, hidden, 99);
    const auto path = temp_path("rt.json");
    save_policy_file(path, p);
    const PolicyFile q = load_policy_file(path);
    std::filesystem::remove(path);
    EXPECT_EQ(q, p);
    EXPECT_EQ(q.blocks[1].layers[0].weights[5], p.blocks[1].layers[0].weights[5]);  // bit-exact
    EXPECT_EQ(policy_to_json(q), policy_to_json(p));
  }
}

TEST(PolicyFile, BlocksAreSortedByUniformAndFoundByIt) {
  PolicyFile p = random_policy(3, 2, {}, 5);
  std::swap(p.blocks[0], p.blocks[2]);
  const PolicyFile q = parse_policy_json(policy_to_json(p), "x");
  EXPECT_EQ(q.blocks[0].uniform, 1);
  ASSERT_NE(q.block_for(3), nullptr);
  EXPECT_EQ(q.block_for(3)->layers[0].weights, p.blocks[0].layers[0].weights);
  EXPECT_EQ(q.block_for(4), nullptr);
}

TEST(PolicyFile, ExampleInFormatMdLoads) {
  const char* text = R"({"format":"keepaway-policy","format_version":1,"keepers":2,"takers":1,"layer_sizes":[7,2],
    "activation":"tanh","blocks":[{"uniform":1,"layers":[{"weights":[[0,0,0,0,0,0,0],[0,0,0,0,1,0,0]],"biases":[1,0]}]},
    {"uniform":2,"layers":[{"weights":[[0,0,0,0,0,0,0],[0,0,0,0,1,0,0]],"biases":[1,0]}]}],
    "provenance":{"trainer_seed":7,"generation":3,"fitness":9.5,"command":"trainer --seed 7"}})";
  const PolicyFile p = parse_policy_json(text, "example");
  EXPECT_EQ(p.keepers, 2);
  EXPECT_EQ(p.blocks[1].layers[0].weights[7 + 4], 1.0);
  EXPECT_EQ(*p.provenance.fitness, 9.5);
  EXPECT_FALSE(p.input_scaling.has_value());
}

TEST(PolicyFile, MissingFileNamesThePath) {
  try {
    load_policy_file("/nonexistent/dir/p.json");
    FAIL();
  } catch (const PolicyFileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/dir/p.json"));
    EXPECT_THAT(e.what(), HasSubstr("cannot open"));
  }
}

struct CorruptCase {
  const char* name;
  std::function<void(nlohmann::json&)> edit;  // applied to a valid 3v2 file (one hidden layer of 4)
  const char* fault;                          // substring the error must contain
};

class CorruptFiles : public ::testing::TestWithParam<CorruptCase> {};

TEST_P(CorruptFiles, AreRefusedWithTheFaultAndThePath) {
  nlohmann::json doc = nlohmann::json::parse(policy_to_json(random_policy(3, 2, {4}, 3)));
  GetParam().edit(doc);
  const auto path = temp_path(std::string(GetParam().name) + ".json");
  {
    std::ofstream out(path);
    out << doc.dump();
  }
  try {
    load_policy_file(path);
    std::filesystem::remove(path);
    FAIL() << "accepted " << GetParam().name;
  } catch (const PolicyFileError& e) {
    std::filesystem::remove(path);
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
    EXPECT_THAT(e.what(), HasSubstr(GetParam().fault));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, CorruptFiles,
    ::testing::Values(
        CorruptCase{"wrong_version", [](auto& d) { d["format_version"] = 2; }, "format_version 2 is not supported"},
        CorruptCase{"no_version", [](auto& d) { d.erase("format_version"); }, "format_version: missing"},
        CorruptCase{"wrong_format", [](auto& d) { d["format"] = "other"; }, "format: expected"},
        CorruptCase{"too_few_blocks", [](auto& d) { d["blocks"].erase(2); },
                    "expected 3 blocks (one per keeper), got 2"},
        CorruptCase{"keepers_vs_inputs", [](auto& d) { d["keepers"] = 4; },
                    "layer_sizes[0]: expected 17 inputs (4n+2t-3), got 13"},
        CorruptCase{"wrong_keeper_count",
                    [](auto& d) {
                      d["keepers"] = 4;
                      d["layer_sizes"] = {17, 4, 4};
                      d.erase("input_scaling");
                    },
                    "blocks: expected 4 blocks (one per keeper), got 3"},
        CorruptCase{"keepers_out_of_range", [](auto& d) { d["keepers"] = 1; }, "keepers: 1 is out of range"},
        CorruptCase{"wrong_outputs",
                    [](auto& d) {
                      d["layer_sizes"] = {13, 4, 2};
                    },
                    "expected 3 outputs"},
        CorruptCase{"wrong_rows", [](auto& d) { d["blocks"][1]["layers"][0]["weights"].erase(0); },
                    "blocks[1].layers[0].weights: expected 4 rows, got 3"},
        CorruptCase{"short_row", [](auto& d) { d["blocks"][0]["layers"][1]["weights"][2].erase(0); },
                    "blocks[0].layers[1].weights[2]: expected 4 numbers, got 3"},
        CorruptCase{"short_biases", [](auto& d) { d["blocks"][2]["layers"][1]["biases"].erase(0); },
                    "blocks[2].layers[1].biases: expected 3 numbers, got 2"},
        CorruptCase{"missing_layer", [](auto& d) { d["blocks"][0]["layers"].erase(1); }, "expected 2 layers, got 1"},
        CorruptCase{"string_weight", [](auto& d) { d["blocks"][0]["layers"][0]["weights"][0][0] = "NaN"; },
                    "weights[0][0]: expected a number, got string"},
        CorruptCase{"null_weight", [](auto& d) { d["blocks"][0]["layers"][0]["biases"][1] = nullptr; },
                    "biases[1]: expected a number, got null"},
        CorruptCase{"duplicate_uniform", [](auto& d) { d["blocks"][1]["uniform"] = 1; }, "uniform: 1 appears twice"},
        CorruptCase{"uniform_out_of_range", [](auto& d) { d["blocks"][1]["uniform"] = 4; },
                    "uniform: 4 is out of range"},
        CorruptCase{"bad_activation", [](auto& d) { d["activation"] = "softsign"; }, "unknown activation 'softsign'"},
        CorruptCase{"scaling_size", [](auto& d) { d["input_scaling"]["scale"].erase(0); },
                    "input_scaling.scale: expected 13 numbers"},
        CorruptCase{"not_object", [](auto& d) { d = nlohmann::json::array(); }, "expected a JSON object"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(PolicyFile, TruncatedJsonIsRefused) {
  const std::string text = policy_to_json(random_policy(3, 2, {}, 1));
  const auto path = temp_path("trunc.json");
  {
    std::ofstream out(path);
    out << text.substr(0, text.size() / 2);
  }
  try {
    load_policy_file(path);
    FAIL();
  } catch (const PolicyFileError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
    EXPECT_THAT(e.what(), HasSubstr("not valid JSON"));
  }
  std::filesystem::remove(path);
}

TEST(PolicyFile, NaNAndInfinityAreRefused) {
  // JSON cannot spell NaN; a literal NaN token is a syntax error, an overflowing number is not finite.
  std::string text = policy_to_json(random_policy(2, 1, {}, 1));
  const auto pos = text.find("\"biases\"");
  ASSERT_NE(pos, std::string::npos);
  const auto open = text.find('[', pos);
  std::string nan_text = text;
  nan_text.insert(open + 1, "NaN,");
  EXPECT_THROW(parse_policy_json(nan_text, "nan"), PolicyFileError);
  std::string inf_text = text;
  const auto num_end = inf_text.find_first_of(",]", open + 1);
  inf_text.replace(open + 1, num_end - open - 1, "1e999");
  try {
    parse_policy_json(inf_text, "inf");
    FAIL();
  } catch (const PolicyFileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("number overflow"));
  }
  PolicyFile p = random_policy(2, 1, {}, 1);
  p.blocks[0].layers[0].weights[0] = std::nan("");
  EXPECT_THROW(policy_to_json(p), PolicyFileError);
}

}  // namespace
}  // namespace keepaway
