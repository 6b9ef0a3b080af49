// trainer: evolves keeper network policies with the three-phase GA (issue 5); flags, config file, resume.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <algorithm>

#include "keepaway_agent/join_gaps.hpp"
#include "keepaway_agent/policy_file.hpp"
#include "trainer/mpi/mpi_session.hpp"
#include "trainer/policy_export.hpp"
#include "trainer/registry/evaluator_registry.hpp"
#include "trainer/run_files.hpp"
#include "trainer/training_run.hpp"

namespace {

namespace fs = std::filesystem;

fs::path self_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

std::vector<std::string> split_words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

/// The default program `name`: next to this executable if present there, else searched in PATH.
std::string sibling_program(const std::string& name) {
  const fs::path p = self_dir() / name;
  return fs::exists(p) ? p.string() : name;
}

int run_trainer(int argc, char** argv, trainer::mpi::MpiSession* mpi);

}  // namespace

int main(int argc, char** argv) {
  // Under mpirun or srun every rank starts here; rank 0 is the trainer, the others serve its MPI evaluator.
  auto start = trainer::registry::start_rank(&argc, &argv, "trainer");
  if (start.worker_exit) return *start.worker_exit;
  return run_trainer(argc, argv, start.session.get());
}

namespace {

int run_trainer(int argc, char** argv, trainer::mpi::MpiSession* mpi) {
  trainer::GaConfig ga;
  trainer::EvaluatorSettings ev;
  ev.kind = "inprocess";  // the default for training: matches in this process (issue 6)
  std::string out_dir;
  std::string resume_dir;
  std::string server_cmd;
  std::string player_cmd;
  std::string connect_wait;  // empty: sockets on minisim, gap with --rcssserver
  std::string kickoff;       // empty: held on minisim, trainer with --rcssserver
  std::string log_level = "info";
  std::string work_dir;
  std::string plot_script = TRAINER_DEFAULT_PLOT_SCRIPT;
  std::string init_policy;
  bool rcssserver = false;
  int stop_after = -1;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  CLI::App app{
      "trainer: evolves keepaway keeper policies (neural networks) with Eker and Akin's three-phase genetic "
      "algorithm, fitness = mean episode duration in seconds from matches on minisim or rcssserver."};
  app.set_config("--config", "", "read options from a TOML/INI file (keys = long option names)");
  app.allow_config_extras(false);  // a misspelt key in the file is an error, not ignored
  auto* out_opt = app.add_option("--out", out_dir, "run directory of a new run (checkpoint, generations.csv, policy)");
  auto* resume_opt = app.add_option("--resume", resume_dir,
                                    "continue the run in this directory (only --jobs, "
                                    "--log-level and --stop-after-generation apply)");
  out_opt->excludes(resume_opt);
  app.add_option("--seed", ga.seed, "master seed of every random stream")->capture_default_str();
  app.add_option("--jobs", jobs, "matches in parallel (default: number of cores)")->capture_default_str();
  app.add_option("--population", ga.population, "chromosomes per generation")->capture_default_str();
  app.add_option("--mutation-rate", ga.mutation_rate, "per-gene mutation probability")->capture_default_str();
  app.add_option("--mutation-sigma", ga.mutation_sigma,
                 "scale of the mutation step, gene units (Gaussian: its std. "
                 "dev.; Cauchy: its half-width)")
      ->capture_default_str();
  std::string mutation_distribution = "gaussian";
  app.add_option("--mutation-distribution", mutation_distribution,
                 "gaussian (the default) or cauchy (an extension: heavy-tailed steps, mostly about sigma, sometimes "
                 "far larger)")
      ->capture_default_str();
  app.add_option("--crossover-rate", ga.crossover_rate, "probability a parent pair is crossed")->capture_default_str();
  app.add_option("--nb", ga.episodes_best, "N_B: episodes for pre-evolution and best-list re-evaluation")
      ->capture_default_str();
  app.add_option("--nd", ga.episodes_generation, "N_D: episodes per chromosome per generation")->capture_default_str();
  app.add_option("--na", ga.episodes_final, "N_A: episodes per best-list chromosome in post-evolution")
      ->capture_default_str();
  app.add_option("--generations", ga.max_generations, "maximum number of generations")->capture_default_str();
  app.add_option("--convergence", ga.convergence_limit,
                 "stop when the best fitness has not improved for this many "
                 "generations")
      ->capture_default_str();
  app.add_option("--best-list", ga.best_list_size, "k, size of the best list")->capture_default_str();
  app.add_option("--init-policy", init_policy,
                 "an extension: start the population around this policy file's network "
                 "(same layout and input scaling as the trainer's; default: random genes)");
  app.add_option("--init-sigma", ga.init_sigma, "std. dev. of the noise added to --init-policy's genes")
      ->capture_default_str();
  app.add_flag("--remeasure-best-list", ga.remeasure_best_list,
               "an extension: every generation, measure each best-list member again with N_B new episodes, pooled "
               "with its earlier ones, so a member that entered on a lucky mean falls back and makes room (default: "
               "a member keeps its first measurement, the thesis)");
  app.add_option("--screen", ga.screen,
                 "an extension: pre-evolution draws this many random chromosomes and races them down to --population "
                 "by successive halving (each rung new episodes, pooled; the better half goes on), then measures the "
                 "survivors with N_B as usual (0: none, the thesis)")
      ->capture_default_str();
  app.add_option("--screen-episodes", ga.screen_episodes,
                 "with --screen: episodes per chromosome in the first rung, doubling in every later one")
      ->capture_default_str();
  app.add_option("--race-episodes", ga.race_episodes,
                 "an extension: each generation races its chromosomes instead of giving each N_D episodes: all play "
                 "this many, the better half twice as many new ones (pooled), and so on down to max(--cem-elite, "
                 "--best-list); ranked by how far they got, then by mean (0: N_D each, the thesis)")
      ->capture_default_str();
  app.add_option("--restart-every", ga.restart_every,
                 "an extension: every this many generations start afresh instead of breeding: a new population drawn "
                 "as pre-evolution draws it (with --screen, a new race), the best list kept, so one run searches "
                 "several basins (0: never, the thesis)")
      ->capture_default_str();
  app.add_option("--episodes-per-match", ga.episodes_per_match,
                 "an extension: play an evaluation as matches of at most this many episodes, each with its own seed "
                 "and so its own join gaps (0: one match per evaluation, the default)")
      ->capture_default_str();
  app.add_flag("--common-seeds", ga.common_seeds,
               "an extension: one evaluation seed per batch and, in-process, "
               "paired episodes (each reseeded from the seed), so chromosomes "
               "are compared on the same episodes");
  app.add_option("--elite", ga.elite,
                 "elitism (an extension; 0 = the thesis): the best N of the best list go into "
                 "every new generation unchanged")
      ->capture_default_str();
  app.add_flag("--roulette-window,!--no-roulette-window", ga.roulette_window,
               "roulette weights = fitness minus the generation's minimum (default); --no-roulette-window: raw "
               "fitness as in the thesis");
  app.add_option("--tournament", ga.tournament,
                 "an extension: choose each parent as the fittest of this many drawn at random (0: roulette wheel, "
                 "the thesis)")
      ->capture_default_str();
  app.add_option("--cem-elite", ga.cem_elite,
                 "an extension: cross-entropy breeding; each generation is drawn from one normal distribution per gene "
                 "fitted to the previous generation's N fittest (its mean is the first child; 0: selection, crossover "
                 "and mutation, the thesis)")
      ->capture_default_str();
  app.add_option("--cem-sigma-floor", ga.cem_sigma_floor,
                 "with --cem-elite: added to every fitted standard deviation, gene units, so the search keeps "
                 "exploring")
      ->capture_default_str();
  app.add_option("--cem-sigma-floor-end", ga.cem_sigma_floor_end,
                 "with --cem-elite, an extension: the floor falls linearly from --cem-sigma-floor at generation 1 to "
                 "this at --generations (wide early so the search does not settle on the first local optimum, "
                 "narrow late; default: constant)");
  app.add_option("--cem-sigma-cap", ga.cem_sigma_cap,
                 "with --cem-elite, an extension: hold every fitted standard deviation to at most this, gene units, so "
                 "the distribution narrows even when noise keeps the elite spread out (default: no cap)");
  app.add_option("--cem-sigma-cap-end", ga.cem_sigma_cap_end,
                 "with --cem-sigma-cap: the cap falls linearly from --cem-sigma-cap at generation 1 to this at "
                 "--generations (default: constant)");
  app.add_option("--gene-min", ga.bounds.lo, "lower bound of every gene")->capture_default_str();
  app.add_option("--gene-max", ga.bounds.hi, "upper bound of every gene")->capture_default_str();
  app.add_option("--keepers", ga.layout.keepers, "keepers (n)")->capture_default_str();
  app.add_option("--takers", ga.layout.takers, "takers (t)")->capture_default_str();
  app.add_option("--hidden", ga.layout.hidden_sizes, "hidden layer widths (none: a linear network)");
  app.add_flag("--biases", ga.layout.biases, "evolve biases too (default: weights only, 117 genes for 3v2)");
  app.add_flag("--shared-network", ga.layout.shared,
               "an extension: one network that every keeper uses (39 genes for "
               "3v2, 42 with --biases; default: one per keeper, as the thesis)");
  app.add_flag("--tied-passes", ga.layout.tied_passes,
               "an extension: each action scored by its own small network (linear, or with --hidden's widths) from "
               "its own subject's inputs, holding from the ball holder's (distance from the centre, the takers' "
               "distances), every pass with one shared network from its teammate's (distance from the holder and "
               "the centre, nearest taker, open angle): 9 genes a network for 3v2, 10 with --biases, 27 with "
               "--hidden 2 --biases (policies/FORMAT.md)");
  app.add_option("--tied-pass-scale", ga.layout.pass_scale,
                 "an extension, with --tied-passes: the pass network's output weights are this times their genes; a "
                 "small scale (0.01) leaves whether to hold to the hold score's sign and whom to pass to the pass "
                 "network")
      ->capture_default_str();
  app.add_option(
         "--evaluator", ev.kind,
         "inprocess (matches in this process, deterministic), mpi (in-process matches on every rank of an MPI job: "
         "mpirun -np N trainer --evaluator mpi ...; the same results as inprocess), process (matches as processes) "
         "or fake (a function of the genes, for tests)")
      ->capture_default_str();
  app.add_option("--mpi-batch", ev.mpi.batch,
                 "with --evaluator mpi: matches per batch handed to a rank's thread (small batches balance long and "
                 "short matches)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--mpi-timeout", ev.mpi.timeout_s,
                 "with --evaluator mpi: a rank that holds work and sends nothing for this many seconds stops the run "
                 "(then --resume)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1e6));
  app.add_option("--mpi-rank-evaluator", ev.mpi.inner,
                 "with --evaluator mpi: what each rank plays, inprocess (default) or fake (instant, for measuring "
                 "the dispatch)")
      ->capture_default_str()
      ->check(CLI::IsMember({"inprocess", "fake"}));
  std::string join_cycles = "seeded";
  app.add_option("--join-cycles", join_cycles,
                 "cycles between one player's join and the next's, so the players' vision timers start at different "
                 "cycles, as in a match whose players join a running server: seeded (default: each match draws its "
                 "gaps, 1-3, from its seed, covering the arrangements a real match can have), or a number 0..1000 "
                 "for every gap (0: all join before the first cycle)")
      ->capture_default_str();
  app.add_option("--server-cmd", server_cmd, "server program and leading arguments (default: minisim beside trainer)");
  app.add_option("--player-cmd", player_cmd, "player program and leading arguments (default: keepaway_player)");
  app.add_option("--server-arg", ev.process.server_args,
                 "extra server token, e.g. server::min_dash_power=-100 "
                 "(repeatable; overrides the classic set-up)");
  app.add_flag("--rcssserver", rcssserver,
               "the server is a real rcssserver: do not pass minisim's --max-episodes/"
               "--seed/--synch-timeout-ms; --kickoff defaults to trainer");
  app.add_option("--match-timeout", ev.process.match_timeout_s, "seconds per match attempt (0: 60 + 10 per episode)")
      ->capture_default_str();
  app.add_option("--work-dir", work_dir, "directory of match logs (default: RUN/matches)");
  app.add_flag("--keep-logs", ev.process.keep_logs, "keep the logs of successful matches too");
  app.add_option("--taker-policy", ev.process.taker_policy, "takers' --policy")->capture_default_str();
  app.add_option("--connect-wait", connect_wait,
                 "sockets (wait for each connection: the default on minisim, which opens a socket per client) or gap "
                 "(fixed pauses: the default with --rcssserver, whose client sockets exist before the clients)");
  app.add_option("--kickoff", kickoff,
                 "held (default on minisim: connect as trainer with (eye on) first, whose pending (done) holds the "
                 "synchronous clock while the players join one by one, then (start): a result depends only on the "
                 "genome and the seed, as with --evaluator inprocess), trainer (default with --rcssserver, which waits "
                 "at most 1.25 s for a trainer's (done) and so cannot be held: connect as offline coach once all "
                 "players joined and send (start); players join while cycles run, results per seed vary) or server "
                 "(it starts by itself, e.g. --server-arg server::keepaway_start=1)");
  app.add_option("--launch-gap-ms", ev.process.launch_gap_ms, "pause between player launches, ms")
      ->capture_default_str();
  ev.final_episodes = 1000;
  app.add_option("--final-episodes", ev.final_episodes,
                 "after post-evolution, benchmark the result against hand-coded with this many fresh episodes per "
                 "policy, in-process on minisim and on --final-rcssserver when given; into result.json (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  app.add_option("--final-matches", ev.final_matches, "matches the final benchmark's episodes are spread over")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  const char* rcss_env = std::getenv("RCSSSERVER");
  std::string final_rcssserver = rcss_env != nullptr ? rcss_env : "";
  app.add_option("--final-rcssserver", final_rcssserver,
                 "rcssserver program for the final benchmark (default: $RCSSSERVER when set; empty: minisim only)");
  app.add_option("--plot-script", plot_script, "learning-curve script (empty: none)")->capture_default_str();
  app.add_option("--stop-after-generation", stop_after, "exit after checkpointing this generation (then --resume)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off")
      ->capture_default_str()
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto log = std::make_shared<spdlog::logger>("trainer", console);
  log->set_level(spdlog::level::from_str(log_level));
  try {
    if (out_dir.empty() == resume_dir.empty())
      throw CLI::ValidationError("give exactly one of --out DIR, --resume DIR");
    if (connect_wait.empty()) connect_wait = rcssserver ? "gap" : "sockets";
    if (connect_wait != "sockets" && connect_wait != "gap") {
      throw CLI::ValidationError("--connect-wait " + connect_wait + " is not known (allowed: sockets, gap)");
    }
    if (kickoff.empty()) kickoff = rcssserver ? "trainer" : "held";
    const trainer::Kickoff kickoff_mode = trainer::kickoff_from_name(kickoff);
    if (kickoff_mode == trainer::Kickoff::kHeld && rcssserver) {
      throw CLI::ValidationError(
          "--kickoff held needs minisim: rcssserver waits at most 1.25 s for a trainer's "
          "(done), so it cannot hold the clock (use --kickoff trainer or server)");
    }
    try {
      ga.mutation_distribution = trainer::mutation_distribution_from_name(mutation_distribution);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError(e.what());
    }
    try {
      ev.join_cycles = keepaway::parse_join_cycles(join_cycles);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError(e.what());
    }
    if (jobs < 1 || jobs > 256)
      throw CLI::ValidationError("--jobs " + std::to_string(jobs) + " is out of range (1..256)");
    if (stop_after < -1) throw CLI::ValidationError("--stop-after-generation must be >= 0");
    std::string command;
    for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);

    trainer::RunSpec spec;
    trainer::GaState state;
    bool resuming = !resume_dir.empty();
    if (resuming) {
      try {
        std::tie(spec, state) = trainer::load_run(resume_dir);
      } catch (const std::exception& e) {
        throw CLI::ValidationError(std::string("--resume: ") + e.what());  // a named input that is not a run: exit 2
      }
      spec.command += " # resumed: " + command;
    } else {
      if (!init_policy.empty()) {
        keepaway::PolicyFile start;
        try {
          start = keepaway::load_policy_file(init_policy);
        } catch (const keepaway::PolicyFileError& e) {
          throw CLI::ValidationError(std::string("--init-policy: ") + e.what());
        }
        if (start.input_scaling != trainer::trainer_input_scaling(ga.layout)) {
          throw CLI::ValidationError("--init-policy " + init_policy +
                                     ": its input_scaling is not the trainer's "
                                     "(distances x 0.1, angles x 1/90)");
        }
        try {
          ga.init_genes = trainer::policy_to_genome(ga.layout, start).genes;
        } catch (const std::invalid_argument& e) {
          throw CLI::ValidationError("--init-policy " + init_policy + ": " + e.what() +
                                     " (check --keepers, --takers, --hidden, --biases)");
        }
      }
      ga.validate();
      spec.dir = out_dir;
      spec.ga = ga;
      ev.process.server_cmd =
          server_cmd.empty() ? std::vector<std::string>{sibling_program("minisim")} : split_words(server_cmd);
      ev.process.player_cmd =
          player_cmd.empty() ? std::vector<std::string>{sibling_program("keepaway_player")} : split_words(player_cmd);
      if (ev.process.server_cmd.empty()) throw CLI::ValidationError("--server-cmd must not be empty");
      if (ev.process.player_cmd.empty()) throw CLI::ValidationError("--player-cmd must not be empty");
      ev.process.minisim_flags = !rcssserver;
      ev.process.connect_wait = connect_wait == "gap" ? trainer::ConnectWait::kGap : trainer::ConnectWait::kSockets;
      ev.process.kickoff = kickoff_mode;
      if (ev.process.launch_gap_ms < 0) throw CLI::ValidationError("--launch-gap-ms must be >= 0");
      if (ev.process.match_timeout_s < 0) throw CLI::ValidationError("--match-timeout must be >= 0");
      ev.final_rcssserver_cmd = split_words(final_rcssserver);
      if (!ev.final_rcssserver_cmd.empty() && ev.final_rcssserver_cmd.front().find('/') != std::string::npos) {
        ev.final_rcssserver_cmd.front() = fs::absolute(ev.final_rcssserver_cmd.front()).string();
      }
      ev.process.work_dir = work_dir.empty() ? fs::absolute(fs::path(out_dir) / "matches") : fs::absolute(work_dir);
      spec.evaluator = ev;
      spec.command = command;
    }
    spec.evaluator.process.jobs = jobs;
    if (mpi != nullptr && mpi->size() > 1 && spec.evaluator.kind != "mpi") {
      throw CLI::ValidationError("started by an MPI launcher with " + std::to_string(mpi->size()) +
                                 " ranks but the evaluator is " + spec.evaluator.kind +
                                 ": ranks 1.. would idle (use --evaluator mpi)");
    }
    trainer::registry::validate_settings(spec.evaluator);
    spec.evaluator_factory = trainer::registry::evaluator_factory(spec.ga.common_seeds, mpi);
    spec.plot_script = plot_script.find('/') == std::string::npos ? fs::path(plot_script) : fs::absolute(plot_script);
    spec.stop_after_generation = stop_after;

    fs::create_directories(spec.dir);
    log->sinks().push_back(
        std::make_shared<spdlog::sinks::basic_file_sink_mt>((spec.dir / trainer::RunFiles::kLog).string(), false));
    log->flush_on(spdlog::level::info);
    trainer::TrainingRun run(spec, log);
    if (!resuming) state = run.start_state();
    log->info(
        "trainer {} seed {} (GA streams ga.init, ga.selection, ga.crossover, ga.mutation, ga.evaluation), "
        "jobs {}",
        resuming ? "resuming" : "starting", spec.ga.seed, jobs);
    run.run(state);
    return 0;
  } catch (const CLI::ValidationError& e) {
    std::cerr << "trainer: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "trainer: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 1;
  }
}

}  // namespace
