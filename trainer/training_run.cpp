// TrainingRun: checkpoints (atomic), generations.csv, progress with ETA, final policy, result.json and plot.
#include "trainer/training_run.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>
#include <thread>

#include "trainer/final_benchmark.hpp"
#include "trainer/match_seeds.hpp"
#include "trainer/policy_export.hpp"
#include "trainer/run_files.hpp"
#include "trainer/subprocess.hpp"
#include "trainer/three_phase.hpp"

namespace trainer {
namespace {

namespace fs = std::filesystem;

std::string iso_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string format_duration(double s) {
  if (!(s >= 0.0)) return "?";
  const long long total = std::llround(s);
  char buf[48];
  if (total >= 3600) {
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", total / 3600, (total % 3600) / 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lldm%02llds", total / 60, total % 60);
  }
  return buf;
}

keepaway::Provenance provenance_of(const RunSpec& spec, const Individual& ind, int generation) {
  keepaway::Provenance p;
  p.trainer_seed = spec.ga.seed;
  p.generation = generation;
  p.fitness = ind.fitness;
  p.command = spec.command;
  p.created = iso_now();
  p.parameters = to_json(spec.ga);
  p.parameters["evaluator"] = spec.evaluator.kind;
  p.parameters["fitness_episodes"] = ind.episodes;
  return p;
}

}  // namespace

std::pair<RunSpec, GaState> load_run(const fs::path& dir) {
  const nlohmann::json j = read_checkpoint(dir);
  RunSpec spec;
  spec.dir = dir;
  try {
    spec.ga = ga_config_from_json(j.at("ga"));
    spec.evaluator = evaluator_settings_from_json(j.at("evaluator"));
    spec.command = j.at("command").get<std::string>();
    return {spec, ga_state_from_json(j.at("state"))};
  } catch (const std::exception& e) {
    throw std::runtime_error((dir / RunFiles::kCheckpoint).string() + ": " + e.what());
  }
}

TrainingRun::TrainingRun(RunSpec spec, std::shared_ptr<spdlog::logger> logger)
    : spec_(std::move(spec)), log_(std::move(logger)) {
  spec_.ga.validate();
}

GaState TrainingRun::start_state() const {
  if (fs::exists(spec_.dir / RunFiles::kCheckpoint)) {
    throw std::runtime_error(spec_.dir.string() + " already holds a run (use --resume " + spec_.dir.string() + ")");
  }
  fs::create_directories(spec_.dir);
  GaState s;
  s.streams = make_streams(spec_.ga.seed);
  return s;
}

void TrainingRun::after_step_(GaState& state, double step_wall_s) {
  const bool generation_step =
      !state.history.empty() && state.history.back().wall_s == 0.0 && state.phase != Phase::kDone;
  if (generation_step) {
    GenerationRow& row = state.history.back();
    row.wall_s = step_wall_s;
    if (row.episodes > 0) episode_wall_s_ = step_wall_s / static_cast<double>(row.episodes);
    if (row.generation > 0) {
      evolution_wall_s_ += step_wall_s;
      ++evolution_steps_;
    }
  }
  write_file_atomic(spec_.dir / RunFiles::kCheckpoint,
                    make_checkpoint(to_json(spec_.ga), to_json(spec_.evaluator), spec_.command, state).dump(1) + "\n");
  write_file_atomic(spec_.dir / RunFiles::kGenerations, generations_csv(state.history));
  if (!state.best_list.empty()) {
    write_genome_policy(spec_.ga.layout, state.best_list.front().genome, spec_.dir / RunFiles::kBestSoFar,
                        provenance_of(spec_, state.best_list.front(), state.generation));
  }
  if (generation_step) {
    const GenerationRow& row = state.history.back();
    const int remaining = state.phase == Phase::kEvolution ? spec_.ga.max_generations - state.generation : 0;
    const double per_gen = evolution_steps_ > 0 ? evolution_wall_s_ / evolution_steps_
                                                : episode_wall_s_ * spec_.ga.population * spec_.ga.episodes_generation;
    const double post = episode_wall_s_ * static_cast<double>(state.best_list.size()) * spec_.ga.episodes_final;
    log_->info(
        "generation {}/{}: best {:.2f} s, mean {:.2f} s, best list {:.2f}..{:.2f} s, {} episodes ({} in all), "
        "{:.1f} s, ETA {} (at most)",
        row.generation, spec_.ga.max_generations, row.best, row.mean, row.best_list_min, row.best_list_max,
        row.episodes, state.total_episodes, row.wall_s, format_duration(remaining * per_gen + post));
  }
}

void TrainingRun::finish_(const GaState& state) {
  const Individual& best = ThreePhaseGa::result(state);
  write_genome_policy(spec_.ga.layout, best.genome, spec_.dir / RunFiles::kBestPolicy,
                      provenance_of(spec_, best, state.generation));
  nlohmann::json finals = nlohmann::json::array();
  for (const Individual& ind : state.final_scores) {
    finals.push_back({{"id", ind.id}, {"born", ind.born}, {"fitness", ind.fitness}, {"episodes", ind.episodes}});
  }
  const nlohmann::json result = {{"seed", spec_.ga.seed},
                                 {"generations", state.generation},
                                 {"stop_reason", state.stop_reason},
                                 {"best_id", best.id},
                                 {"best_fitness", best.fitness},
                                 {"best_episodes", best.episodes},
                                 {"evaluations", state.total_evaluations},
                                 {"episodes", state.total_episodes},
                                 {"final_scores", finals},
                                 {"command", spec_.command},
                                 {"benchmark", final_benchmark_(best)}};
  write_file_atomic(spec_.dir / RunFiles::kResult, result.dump(1) + "\n");
  log_->info("done after {} generations ({}): best {:.2f} s over {} episodes (id {}), {} episodes in all; policy {}",
             state.generation, state.stop_reason, best.fitness, best.episodes, best.id, state.total_episodes,
             (spec_.dir / RunFiles::kBestPolicy).string());
  if (!spec_.plot_script.empty()) {
    try {
      // The script runs in the run folder, so it gets the files' names (a relative --out stays right).
      ChildProcess plot(
          {spec_.plot_script.string(), std::string(RunFiles::kGenerations), std::string(RunFiles::kLearningCurve)},
          spec_.dir, spec_.dir / "plot.log");
      while (!plot.poll()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      const ExitInfo e = plot.stop();
      if (!e.success())
        log_->warn("plot_learning_curve failed ({}); see {}", e.describe(), (spec_.dir / "plot.log").string());
    } catch (const std::exception& e) {
      log_->warn("no learning curve: {}", e.what());
    }
  }
}

std::unique_ptr<Evaluator> TrainingRun::build_evaluator_(const EvaluatorSettings& settings) const {
  return spec_.evaluator_factory ? spec_.evaluator_factory(settings, spec_.ga.layout, log_)
                                 : make_evaluator(settings, spec_.ga.layout, log_);
}

nlohmann::json TrainingRun::final_benchmark_(const Individual& best) const {
  nlohmann::json out = nlohmann::json::array();
  const EvaluatorSettings& ev = spec_.evaluator;
  if (ev.final_episodes <= 0 || ev.kind == "fake") return out;
  std::vector<std::pair<std::string, EvaluatorSettings>> servers;
  EvaluatorSettings minisim = ev;
  if (minisim.kind != "mpi") minisim.kind = "inprocess";  // the MPI evaluator plays in-process matches on every rank
  servers.emplace_back("minisim", minisim);
  if (!ev.final_rcssserver_cmd.empty()) {
    EvaluatorSettings rcss = ev;
    rcss.kind = "process";
    rcss.process.server_cmd = ev.final_rcssserver_cmd;
    rcss.process.minisim_flags = false;
    rcss.process.kickoff = Kickoff::kTrainer;
    rcss.process.connect_wait = ConnectWait::kGap;
    rcss.process.work_dir = spec_.dir / "final-benchmark";
    servers.emplace_back("rcssserver", rcss);
  }
  const std::uint64_t seed = match_stream_seed(spec_.ga.seed, "final-benchmark");
  for (const auto& [server, settings] : servers) {
    log_->info("final benchmark on {}: the result and hand-coded, {} episodes each over {} matches ...", server,
               ev.final_episodes, ev.final_matches);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      const auto evaluator = build_evaluator_(settings);
      const BenchmarkResult b =
          run_final_benchmark(*evaluator, server, best.genome, ev.final_episodes, ev.final_matches, seed);
      log_->info(
          "final benchmark on {}: evolved {:.2f} s (+/-{:.2f}), hand-coded {:.2f} s (+/-{:.2f}), gain {:.3f}, "
          "difference {:+.2f} s (+/-{:.2f}), {:.0f} s",
          server, b.evolved.mean_s, b.evolved.ci95_s, b.hand.mean_s, b.hand.ci95_s, b.gain, b.diff_s, b.diff_ci95_s,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      out.push_back(to_json(b));
    } catch (const std::exception& e) {
      // The run's result stands; a benchmark that could not be played is reported, not faked.
      log_->error("final benchmark on {} failed: {}", server, e.what());
      out.push_back({{"server", server}, {"error", e.what()}});
    }
  }
  return out;
}

bool TrainingRun::run(GaState& state) {
  const std::unique_ptr<Evaluator> evaluator = build_evaluator_(spec_.evaluator);
  ThreePhaseGa ga(spec_.ga, *evaluator, log_);
  log_->info("run {}: seed {}, evaluator {}, phase {}, generation {}", spec_.dir.string(), spec_.ga.seed,
             evaluator->name(), phase_name(state.phase), state.generation);
  while (state.phase != Phase::kDone) {
    const auto t0 = std::chrono::steady_clock::now();
    ga.step(state);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    after_step_(state, wall > 0.0 ? wall : 1e-9);
    if (spec_.stop_after_generation >= 0 && state.phase == Phase::kEvolution &&
        state.generation >= spec_.stop_after_generation) {
      log_->info("stopping after generation {} as asked; continue with --resume {}", state.generation,
                 spec_.dir.string());
      return false;
    }
  }
  finish_(state);
  return true;
}

}  // namespace trainer
