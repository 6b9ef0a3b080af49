// The MPI evaluator's messages carry requests and results exactly (every double bit for bit) and refuse garbage.
#include "trainer/mpi/mpi_wire.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

namespace trainer::mpi {
namespace {

TEST(MpiWire, BatchRoundTripKeepsGenesSeedsAndPolicies) {
  const Genome g{{0.1, -1.0 / 3.0, 1e-300, std::nextafter(1.0, 2.0), -0.0}};
  const std::vector<EvalRequest> requests{
      EvalRequest{&g, 10, std::numeric_limits<std::uint64_t>::max(), "g3-i17-nd"},
      EvalRequest{nullptr, 3, 42, "bench-hand", "hand"},
  };
  const Batch b = decode_batch(encode_batch(7, (5ull << 32) | 9, requests));
  EXPECT_EQ(b.evaluator, 7);
  EXPECT_EQ(b.id, (5ull << 32) | 9);
  ASSERT_EQ(b.requests.size(), 2u);
  ASSERT_NE(b.requests[0].genome, nullptr);
  EXPECT_EQ(b.requests[0].genome, &b.genomes[0]);
  ASSERT_EQ(b.requests[0].genome->genes.size(), g.genes.size());
  for (std::size_t i = 0; i < g.genes.size(); ++i) {
    EXPECT_EQ(std::signbit(b.requests[0].genome->genes[i]), std::signbit(g.genes[i]));
    EXPECT_EQ(b.requests[0].genome->genes[i], g.genes[i]);
  }
  EXPECT_EQ(b.requests[0].episodes, 10);
  EXPECT_EQ(b.requests[0].seed, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(b.requests[0].label, "g3-i17-nd");
  EXPECT_EQ(b.requests[1].genome, nullptr);
  EXPECT_EQ(b.requests[1].keeper_policy, "hand");
  // Moving the batch (as the pool does) keeps the requests pointing at its genomes.
  Batch moved = std::move(const_cast<Batch&>(b));
  EXPECT_EQ(moved.requests[0].genome, &moved.genomes[0]);
}

TEST(MpiWire, ResultRoundTripKeepsDurationsAndErrors) {
  BatchResult r;
  r.id = 3;
  r.results = {EvalResult{{4.2, 0.1 + 0.2}}, EvalResult{{17.3}}};
  r.busy_s = 0.25;
  r.episodes = 3;
  const BatchResult back = decode_result(encode_result(r));
  EXPECT_EQ(back.id, 3u);
  ASSERT_EQ(back.results.size(), 2u);
  EXPECT_EQ(back.results[0].durations_s, r.results[0].durations_s);
  EXPECT_EQ(back.results[1].durations_s, r.results[1].durations_s);
  EXPECT_EQ(back.episodes, 3);
  BatchResult failed;
  failed.id = 4;
  failed.error = "in-process match g1-i2-nd (seed 9): boom";
  EXPECT_EQ(decode_result(encode_result(failed)).error, failed.error);
}

TEST(MpiWire, MalformedBytesAreATypedError) {
  EXPECT_THROW(decode_batch({0xc1, 0x00}), std::invalid_argument);
  EXPECT_THROW(decode_result({}), std::invalid_argument);
  const auto not_a_batch = nlohmann::json::to_msgpack(nlohmann::json{{"id", 1}});
  EXPECT_THROW(decode_batch(not_a_batch), std::invalid_argument);
}

}  // namespace
}  // namespace trainer::mpi
