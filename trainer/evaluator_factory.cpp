// Evaluator settings <-> JSON, and construction of the chosen evaluator.
#include "trainer/evaluator_factory.hpp"

#include <stdexcept>

#include "keepaway_agent/join_gaps.hpp"
#include "trainer/fake_evaluator.hpp"
#include "trainer/policy_export.hpp"

namespace trainer {

nlohmann::json to_json(const EvaluatorSettings& s) {
  const ProcessEvaluatorOptions& p = s.process;
  return {{"kind", s.kind},
          {"server_cmd", p.server_cmd},
          {"player_cmd", p.player_cmd},
          {"server_args", p.server_args},
          {"minisim_flags", p.minisim_flags},
          {"jobs", p.jobs},
          {"match_timeout_s", p.match_timeout_s},
          {"work_dir", p.work_dir.string()},
          {"keep_logs", p.keep_logs},
          {"taker_policy", p.taker_policy},
          {"connect_wait", p.connect_wait == ConnectWait::kSockets ? "sockets" : "gap"},
          {"kickoff", kickoff_name(p.kickoff)},
          {"launch_gap_ms", p.launch_gap_ms},
          {"connect_timeout_s", p.connect_timeout_s},
          {"join_cycles", keepaway::join_cycles_name(s.join_cycles)},
          {"final_episodes", s.final_episodes},
          {"final_matches", s.final_matches},
          {"final_rcssserver_cmd", s.final_rcssserver_cmd},
          {"mpi", {{"batch", s.mpi.batch}, {"timeout_s", s.mpi.timeout_s}, {"inner", s.mpi.inner}}}};
}

EvaluatorSettings evaluator_settings_from_json(const nlohmann::json& j) {
  try {
    EvaluatorSettings s;
    s.kind = j.at("kind").get<std::string>();
    if (s.kind != "process" && s.kind != "fake" && s.kind != "inprocess" && s.kind != "mpi")
      throw std::invalid_argument("unknown evaluator \"" + s.kind + "\"");
    ProcessEvaluatorOptions& p = s.process;
    p.server_cmd = j.at("server_cmd").get<std::vector<std::string>>();
    p.player_cmd = j.at("player_cmd").get<std::vector<std::string>>();
    p.server_args = j.at("server_args").get<std::vector<std::string>>();
    p.minisim_flags = j.at("minisim_flags").get<bool>();
    p.jobs = j.at("jobs").get<int>();
    p.match_timeout_s = j.at("match_timeout_s").get<double>();
    p.work_dir = j.at("work_dir").get<std::string>();
    p.keep_logs = j.at("keep_logs").get<bool>();
    p.taker_policy = j.at("taker_policy").get<std::string>();
    p.connect_wait = j.at("connect_wait").get<std::string>() == "gap" ? ConnectWait::kGap : ConnectWait::kSockets;
    p.kickoff = kickoff_from_name(j.at("kickoff").get<std::string>());
    p.launch_gap_ms = j.at("launch_gap_ms").get<int>();
    p.connect_timeout_s = j.at("connect_timeout_s").get<double>();
    // Absent in checkpoints written before the option existed; a number in those written before "seeded".
    if (!j.contains("join_cycles")) {
      s.join_cycles = 0;
    } else if (j.at("join_cycles").is_number_integer()) {
      s.join_cycles = keepaway::parse_join_cycles(std::to_string(j.at("join_cycles").get<int>()));
    } else {
      s.join_cycles = keepaway::parse_join_cycles(j.at("join_cycles").get<std::string>());
    }
    // Absent in checkpoints written before the final benchmark existed: none.
    s.final_episodes = j.value("final_episodes", 0);
    s.final_matches = j.value("final_matches", 10);
    s.final_rcssserver_cmd = j.value("final_rcssserver_cmd", std::vector<std::string>{});
    // Absent in checkpoints written before the MPI evaluator existed: its defaults.
    if (j.contains("mpi")) {
      const auto& m = j.at("mpi");
      s.mpi.batch = m.value("batch", 1);
      s.mpi.timeout_s = m.value("timeout_s", 600.0);
      s.mpi.inner = m.value("inner", std::string("inprocess"));
    }
    if (s.mpi.batch < 1 || !(s.mpi.timeout_s > 0) || (s.mpi.inner != "inprocess" && s.mpi.inner != "fake"))
      throw std::invalid_argument("mpi settings out of range");
    if (s.final_episodes < 0 || s.final_matches < 1)
      throw std::invalid_argument("final_episodes/final_matches out of range");
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("malformed evaluator settings: ") + e.what());
  }
}

std::unique_ptr<Evaluator> make_evaluator(const EvaluatorSettings& settings, const GenomeLayout& layout,
                                          std::shared_ptr<spdlog::logger> logger) {
  if (settings.kind == "fake") return std::make_unique<FakeEvaluator>();
  if (settings.kind == "process") {
    ProcessEvaluatorOptions options = settings.process;
    options.join_cycles = settings.join_cycles;
    options.keepers = layout.keepers;
    options.takers = layout.takers;
    options.write_policy = [layout](const Genome& genome, const std::filesystem::path& path) {
      write_genome_policy(layout, genome, path);
    };
    return std::make_unique<ProcessEvaluator>(std::move(options), std::move(logger));
  }
  throw std::invalid_argument("--evaluator " + settings.kind + " is not known (allowed: process, fake)");
}

}  // namespace trainer
