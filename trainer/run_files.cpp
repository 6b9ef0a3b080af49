// Run directory files: temp-file-and-rename writes, the CSV of generations, checkpoint envelope.
#include "trainer/run_files.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace trainer {

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
}

std::string generations_csv(const std::vector<GenerationRow>& history) {
  std::string out = "generation,best,mean,best_list_min,best_list_max,evaluations,episodes,wall_seconds\n";
  char line[256];
  for (const GenerationRow& r : history) {
    std::snprintf(line, sizeof line, "%d,%.6f,%.6f,%.6f,%.6f,%lld,%lld,%.3f\n", r.generation, r.best, r.mean,
                  r.best_list_min, r.best_list_max, static_cast<long long>(r.evaluations),
                  static_cast<long long>(r.episodes), r.wall_s);
    out += line;
  }
  return out;
}

nlohmann::json make_checkpoint(const nlohmann::json& ga_config, const nlohmann::json& evaluator,
                               const std::string& command, const GaState& state) {
  return {{"format", "keepaway-trainer-checkpoint"},
          {"format_version", 1},
          {"ga", ga_config},
          {"evaluator", evaluator},
          {"command", command},
          {"state", to_json(state)}};
}

nlohmann::json read_checkpoint(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / RunFiles::kCheckpoint;
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": no checkpoint to resume from");
  std::stringstream buf;
  buf << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(buf.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != "keepaway-trainer-checkpoint") {
    throw std::runtime_error(path.string() + ": not a trainer checkpoint");
  }
  if (j.value("format_version", 0) != 1) throw std::runtime_error(path.string() + ": unsupported checkpoint version");
  return j;
}

}  // namespace trainer
