// FinalBenchmark: paired requests (genome and "hand") per match seed, then means, CIs and the gain.
#include "trainer/final_benchmark.hpp"

#include <algorithm>
#include <cmath>

#include "trainer/match_seeds.hpp"

namespace trainer {

nlohmann::json to_json(const BenchmarkResult& r) {
  const auto stats = [](const DurationStats& s) {
    return nlohmann::json{{"episodes", s.episodes}, {"mean_s", s.mean_s}, {"std_s", s.std_s}, {"ci95_s", s.ci95_s}};
  };
  return {{"server", r.server}, {"evolved", stats(r.evolved)}, {"hand", stats(r.hand)},
          {"gain", r.gain},     {"diff_s", r.diff_s},          {"diff_ci95_s", r.diff_ci95_s}};
}

BenchmarkResult run_final_benchmark(Evaluator& evaluator, const std::string& server, const Genome& genome, int episodes,
                                    int matches, std::uint64_t seed) {
  matches = std::clamp(matches, 1, std::max(episodes, 1));
  std::vector<EvalRequest> requests;
  for (int m = 0; m < matches; ++m) {
    const int n = episodes / matches + (m < episodes % matches ? 1 : 0);
    EvalRequest r;
    r.episodes = n;
    r.seed = match_stream_seed(seed, "final-benchmark" + std::to_string(m));
    r.genome = &genome;
    r.label = "final-" + server + "-evolved-" + std::to_string(m);
    requests.push_back(r);
    r.genome = nullptr;
    r.keeper_policy = "hand";
    r.label = "final-" + server + "-hand-" + std::to_string(m);
    requests.push_back(r);
  }
  const std::vector<EvalResult> results = evaluator.evaluate(requests);
  if (results.size() != requests.size()) throw EvaluationError("final benchmark: wrong number of results");
  std::vector<double> evolved, hand;
  for (std::size_t i = 0; i < results.size(); ++i) {
    auto& into = i % 2 == 0 ? evolved : hand;
    into.insert(into.end(), results[i].durations_s.begin(), results[i].durations_s.end());
  }
  BenchmarkResult b;
  b.server = server;
  b.evolved = duration_stats(evolved);
  b.hand = duration_stats(hand);
  b.gain = b.hand.mean_s > 0.0 ? b.evolved.mean_s / b.hand.mean_s : 0.0;
  b.diff_s = b.evolved.mean_s - b.hand.mean_s;
  b.diff_ci95_s = std::hypot(b.evolved.ci95_s, b.hand.ci95_s);
  return b;
}

}  // namespace trainer
