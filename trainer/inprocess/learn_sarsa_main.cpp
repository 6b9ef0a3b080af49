// learn_sarsa: the classic Sarsa(lambda) keepers learning online in one in-process match (fast, seeded); writes the
// weight file and the learning curve's episodes.
#include <cstdio>
#include <fstream>
#include <iostream>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "trainer/inprocess/sarsa_learning.hpp"

int main(int argc, char** argv) {
  trainer::inprocess::SarsaLearning l;
  std::string join_text = "seeded", curve;
  CLI::App app{
      "learn_sarsa: every keeper learns with SMDP Sarsa(lambda) over tile coding (Stone, Sutton and Kuhlmann's "
      "keepers: 32 tilings per state variable, alpha 0.125, lambda 0, epsilon 0.01) in one in-process match "
      "against the hand-coded takers, for --hours of simulated play. The weights go to --weights (continued if "
      "it exists); play them with --policy sarsa:FILE (greedy) in keepaway_player, evaluate_policy or the "
      "benchmark scripts. Over UDP, learn with keepaway_player --policy sarsa:FILE --learn."};
  app.add_option("--weights", l.weights, "the weight file (policies/FORMAT.md)")->required();
  app.add_option("--hours", l.hours, "simulated hours of play to learn for")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 10000.0));
  app.add_option("--seed", l.seed, "the match seed (the same seed and file give the same run)")->capture_default_str();
  app.add_option("--keepers", l.keepers, "keepers (n)")->capture_default_str()->check(CLI::Range(2, 11));
  app.add_option("--takers", l.takers, "takers (t)")->capture_default_str()->check(CLI::Range(1, 11));
  app.add_option("--server-arg", l.server_args, "extra server token, e.g. server::keepaway_length=25 (repeatable)");
  app.add_option("--join-cycles", join_text, "join gaps of the players: seeded or a number of cycles")
      ->capture_default_str();
  app.add_option("--save-every", l.save_every_episodes, "each keeper saves its table after this many episodes")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  app.add_option("--curve", curve,
                 "write the episodes as CSV: episode,hours,duration_s,reason (scripts/learning_curve reads it)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  spdlog::set_level(spdlog::level::warn);
  std::ofstream out;
  try {
    l.join_cycles = keepaway::parse_join_cycles(join_text);
    trainer::inprocess::validate(l);
    if (!curve.empty()) {
      out.open(curve);
      if (!out) throw std::invalid_argument("--curve: cannot write " + curve);
      out << "episode,hours,duration_s,reason\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "learn_sarsa: " << e.what() << "\n";
    return 2;
  }
  std::fprintf(stderr, "learn_sarsa: %dv%d, seed %llu, %.2f simulated hours into %s\n", l.keepers, l.takers,
               static_cast<unsigned long long>(l.seed), l.hours, l.weights.c_str());
  std::size_t written = 0;
  double next_report = 0.0;
  auto progress = [&](const std::vector<trainer::inprocess::LearningEpisode>& eps) {
    for (; written < eps.size() && out; ++written) {
      const auto& e = eps[written];
      out << e.episode << ',' << e.hours << ',' << e.duration_s << ',' << e.reason << '\n';
    }
    if (eps.empty() || eps.back().hours < next_report) return;
    next_report = eps.back().hours + l.hours / 20.0;
    const std::size_t from = eps.size() > 1000 ? eps.size() - 1000 : 0;
    double s = 0.0;
    for (std::size_t i = from; i < eps.size(); ++i) s += eps[i].duration_s;
    std::fprintf(stderr, "learn_sarsa: %.2f of %.2f h, %zu episodes, last %zu: mean %.2f s\n", eps.back().hours,
                 l.hours, eps.size(), eps.size() - from, s / static_cast<double>(eps.size() - from));
  };
  try {
    const auto eps = trainer::inprocess::learn_sarsa_in_process(l, progress);
    progress(eps);
    out.flush();
    if (!curve.empty() && !out) throw std::runtime_error("--curve: write error on " + curve);
    std::fprintf(stderr, "learn_sarsa: done, %zu episodes; weights in %s\n", eps.size(), l.weights.c_str());
  } catch (const std::exception& e) {
    std::cerr << "learn_sarsa: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
