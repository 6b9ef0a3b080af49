// evaluate_policy: mean episode duration of keeper policies over in-process matches (fast, deterministic per seed).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "keepaway_agent/join_gaps.hpp"
#include "keepaway_agent/policy.hpp"
#include "trainer/duration_stats.hpp"
#include "trainer/inprocess/policy_evaluation.hpp"

namespace {

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, ',');) {
    if (!part.empty()) out.push_back(part);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string policies = "hold,random,hand";
  int episodes = 1000;
  int per_match = 50;
  std::string join_text = "seeded";
  std::uint64_t seed = 1;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int keepers = 3, takers = 2;
  std::vector<std::string> server_args;
  std::string csv;
  CLI::App app{
      "evaluate_policy: plays keepaway episodes in-process (minisim's server and the keepaway agents in one "
      "process, the trainer's evaluator) and prints each keeper policy's mean episode duration, std and 95 % "
      "CI. For the UDP benchmark use scripts/benchmark_policies.sh."};
  app.add_option("--policies", policies, "comma-separated keeper policies: hand, random, hold, nn:FILE")
      ->capture_default_str();
  app.add_option("--episodes", episodes, "episodes per policy")->capture_default_str()->check(CLI::Range(1, 10000000));
  app.add_option("--episodes-per-match", per_match, "episodes of one match (matches run in parallel)")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  app.add_option("--join-cycles", join_text,
                 "cycles between one player's join and the next's, so the players' vision "
                 "timers start at different cycles as when processes join a running server: "
                 "seeded (each match draws its gaps from its seed, as "
                 "scripts/benchmark_policies.sh does) or a number 0..1000 for every gap")
      ->capture_default_str();
  app.add_option("--seed", seed, "seed of the matches (the same seed gives the same episodes)")->capture_default_str();
  app.add_option("--jobs", jobs, "matches in parallel (threads)")->capture_default_str()->check(CLI::Range(1, 256));
  app.add_option("--keepers", keepers, "keepers (n)")->capture_default_str()->check(CLI::Range(2, 11));
  app.add_option("--takers", takers, "takers (t)")->capture_default_str()->check(CLI::Range(1, 11));
  app.add_option("--server-arg", server_args, "extra server token, e.g. server::keepaway_length=25 (repeatable)");
  app.add_option("--csv", csv, "also write policy,episode,duration_s rows to this file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  int join_cycles = 0;
  try {
    join_cycles = keepaway::parse_join_cycles(join_text);
  } catch (const std::invalid_argument& e) {
    std::cerr << "evaluate_policy: " << e.what() << "\n";
    return 2;
  }
  spdlog::set_level(spdlog::level::warn);
  const std::vector<std::string> specs = split_commas(policies);
  if (specs.empty()) {
    std::cerr << "evaluate_policy: --policies is empty\n";
    return 2;
  }
  std::vector<trainer::inprocess::PolicyEvaluation> evaluations;
  try {
    for (const auto& spec : specs) {
      trainer::inprocess::PolicyEvaluation e;
      e.policy = spec;
      e.episodes = episodes;
      e.episodes_per_match = per_match;
      e.join_cycles = join_cycles;
      e.seed = seed;
      e.jobs = jobs;
      e.keepers = keepers;
      e.takers = takers;
      e.server_args = server_args;
      trainer::inprocess::validate(e);  // bad specs and server tokens fail before any output
      evaluations.push_back(std::move(e));
    }
  } catch (const std::exception& e) {
    std::cerr << "evaluate_policy: " << e.what() << "\n";
    return 2;
  }
  std::ofstream csv_out;
  if (!csv.empty()) {
    csv_out.open(csv);
    if (!csv_out) {
      std::cerr << "evaluate_policy: cannot write " << csv << "\n";
      return 2;
    }
    csv_out << "policy,episode,duration_s\n";
  }
  std::printf("%dv%d in-process, seed %llu, %d episodes per policy in matches of %d\n", keepers, takers,
              static_cast<unsigned long long>(seed), episodes, per_match);
  std::printf("%-40s %8s %8s %8s %8s\n", "policy", "episodes", "mean_s", "std_s", "ci95_s");
  try {
    for (const auto& e : evaluations) {
      const std::string& spec = e.policy;
      const std::vector<double> d = trainer::inprocess::evaluate_policy_durations(e);
      const trainer::DurationStats s = trainer::duration_stats(d);
      std::printf("%-40s %8zu %8.2f %8.2f %8.2f\n", spec.c_str(), d.size(), s.mean_s, s.std_s, s.ci95_s);
      std::fflush(stdout);
      for (std::size_t i = 0; i < d.size() && !csv.empty(); ++i) csv_out << spec << ',' << i + 1 << ',' << d[i] << '\n';
    }
    if (!csv.empty() && !csv_out.flush()) throw std::runtime_error("--csv: write error on " + csv);
  } catch (const std::exception& e) {
    std::cerr << "evaluate_policy: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
