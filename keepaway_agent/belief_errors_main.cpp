// belief_errors: how far the players' beliefs at their decisions were from the truth of a game log (median, p90).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "keepaway_agent/belief_errors.hpp"
#include "keepaway_agent/file_text.hpp"
#include "rcss_client/protocol/game_log_reader.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "belief_errors: compares the belief lines of keepaway_player debug logs (--log-level debug or trace) "
      "with a game log (.rcg, version 5) and reports the errors of self, ball and other players' positions "
      "per player and overall (median and 90th percentile, m)"};
  std::string game_log, csv, samples, frame = "field", level = "info";
  std::vector<std::string> player_logs;
  app.add_option("--game-log", game_log, "the server's game log (.rcg, version 5)")->required();
  app.add_option("player_logs", player_logs, "one or more player debug logs")->required();
  app.add_option("--csv", csv, "also write the summary as CSV to this file (player,kind,count,median_m,p90_m)");
  app.add_option("--samples", samples, "also write every compared value as CSV to this file");
  app.add_option("--right-frame", frame,
                 "frame of side-r beliefs: field (our world model, rcssserver 15.0.1) or mirrored ((x, y) -> (-x, -y))")
      ->check(CLI::IsMember({"field", "mirrored"}));
  app.add_option("--log-level", level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  auto log = spdlog::stderr_color_mt("belief_errors");
  log->set_level(spdlog::level::from_str(level));
  log->set_pattern("[%n] [%l] %v");

  // Exit 2: a named input or output is missing or not what it should be; exit 1: writing the report failed.
  keepaway::BeliefErrors errors(frame == "mirrored" ? keepaway::RightFrame::kMirrored : keepaway::RightFrame::kField);
  try {
    if (!csv.empty()) keepaway::require_writable(csv, "--csv");
    if (!samples.empty()) keepaway::require_writable(samples, "--samples");
    rcss::protocol::GameLogReader reader;
    rcss::protocol::GameLog truth;
    if (auto err = reader.read_file(game_log, truth))
      throw std::runtime_error(err->line == 0 ? err->detail : "game log '" + game_log + "': " + err->to_string());
    if (truth.shows.empty()) throw std::runtime_error("game log '" + game_log + "' has no (show ...) lines");
    log->info("game log {}: {} shows, times {}-{}", game_log, truth.shows.size(), truth.shows.front().time,
              truth.shows.back().time);
    for (const auto& path : player_logs) {
      std::ifstream in(path);
      if (!in) throw std::runtime_error("cannot open player log '" + path + "'");
      const auto beliefs = keepaway::read_belief_log(in, path);
      if (beliefs.empty())
        throw std::runtime_error("player log '" + path +
                                 "' has no belief lines (run keepaway_player with --log-level debug)");
      log->info("player log {}: {} beliefs", path, beliefs.size());
      errors.add(truth, beliefs);
    }
    if (keepaway::summarize(errors.overall("self")).count == 0)
      throw std::runtime_error("no belief matched a show of the game log (another match?)");
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 2;
  }
  try {
    if (const auto r = errors.right_self_medians(); r && r->second < 0.5 * r->first)
      log->warn("side-r self errors would be much smaller with --right-frame {}",
                frame == "field" ? "mirrored" : "field");
    std::cout << errors.format_text();
    auto write = [&](const std::string& path, auto&& fn) {
      if (path.empty()) return;
      std::ofstream out(path);
      if (!out) throw std::runtime_error("cannot write '" + path + "'");
      fn(out);
      if (!out.flush()) throw std::runtime_error("write to '" + path + "' failed");
    };
    write(csv, [&](std::ostream& o) { errors.write_csv(o); });
    write(samples, [&](std::ostream& o) { errors.write_samples_csv(o); });
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 1;
  }
  return 0;
}
