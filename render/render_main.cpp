// render: pictures of a keepaway match from its game log: one cycle as a PNG, an episode as a PNG strip or an
// animated GIF, with a player's beliefs beside the truth.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <utility>

#include "keepaway_agent/file_text.hpp"
#include "render/field_painter.hpp"
#include "render/gif_writer.hpp"
#include "render/scene_builder.hpp"

namespace {

int usage_error(const std::string& msg) {
  std::cerr << "render: " << msg << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string game_log, kwy, beliefs, png, strip, gif, cycles;
  std::optional<int> cycle, episode;
  bool longest = false;
  int every = 1, columns = 6, delay_ms = 100;
  render::View view;
  CLI::App app{
      "render: pictures of a keepaway match from its game log (rcssserver 15.0.1's version-5 .rcg, written by "
      "rcssserver or minisim): the region, keepers (blue) and takers (red) with their numbers and body "
      "directions, the ball (white) and its trail, the cycle and the episode's end; with --beliefs, that "
      "player's believed ball and players (yellow rings, joined to the truth)."};
  app.add_option("--game-log", game_log, "the .rcg game log")->required();
  app.add_option("--kwy", kwy, "the match's .kwy episode log (for --episode, --longest and episode captions)");
  app.add_option("--beliefs", beliefs, "a player's debug log (keepaway_player --log-level debug) to draw its beliefs");
  app.add_option("--cycle", cycle, "one cycle");
  app.add_option("--episode", episode, "one episode (its number in the .kwy)");
  app.add_flag("--longest", longest, "the longest episode of the .kwy");
  app.add_option("--cycles", cycles, "a range of cycles A-B");
  app.add_option("--png", png, "a PNG of the cycle (or of the range's first cycle)");
  app.add_option("--strip", strip, "a PNG strip of the episode or range: every --every-th cycle, --columns a row");
  app.add_option("--gif", gif, "an animated GIF of the episode or range: one frame per --every cycles");
  app.add_option("--every", every, "cycles between the frames of a strip or GIF")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  app.add_option("--columns", columns, "pictures per row of a strip")->capture_default_str()->check(CLI::Range(1, 100));
  app.add_option("--delay-ms", delay_ms, "time a GIF frame shows (ms; GIFs count in 10 ms)")
      ->capture_default_str()
      ->check(CLI::Range(10, 10000));
  app.add_option("--scale", view.pixels_per_m, "pixels per metre")
      ->capture_default_str()
      ->check(CLI::Range(2.0, 200.0));
  app.add_option("--margin", view.margin_m, "metres of grass around the region")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 50.0));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  const int selections = (cycle ? 1 : 0) + (episode ? 1 : 0) + (longest ? 1 : 0) + (cycles.empty() ? 0 : 1);
  if (selections != 1) return usage_error("give exactly one of --cycle, --episode, --longest and --cycles");
  if (png.empty() && strip.empty() && gif.empty()) return usage_error("give an output: --png, --strip or --gif");
  try {
    for (const auto& [flag, path] : {std::pair{"--png", png}, {"--strip", strip}, {"--gif", gif}}) {
      if (!path.empty()) keepaway::require_writable(path, flag);
    }
  } catch (const std::invalid_argument& e) {
    return usage_error(e.what());
  }
  if (cycle && (!strip.empty() || !gif.empty()))
    return usage_error("--cycle makes a --png; use --cycles A-B for a strip or GIF");
  if ((episode || longest) && kwy.empty()) return usage_error("--episode and --longest need the match's --kwy");
  int from = 0, to = 0;
  if (!cycles.empty()) {
    char dash = 0;
    if (std::sscanf(cycles.c_str(), "%d%c%d", &from, &dash, &to) != 3 || dash != '-' || from < 0 || to < from) {
      return usage_error("--cycles: expected A-B with 0 <= A <= B, got '" + cycles + "'");
    }
  }

  rcss::protocol::GameLog log;
  if (auto err = rcss::protocol::GameLogReader().read_file(game_log, log)) {
    return usage_error("--game-log " + game_log + ": " + err->to_string());
  }
  std::vector<render::EpisodeSpan> spans;
  if (!kwy.empty()) {
    const auto k = trainer::read_kwy(kwy);
    if (!k) return usage_error("--kwy " + kwy + ": cannot open");
    if (!k->errors.empty()) return usage_error("--kwy " + kwy + ": " + k->errors.front());
    spans = render::episode_spans(*k);
  }
  std::vector<keepaway::BeliefLine> belief_lines;
  if (!beliefs.empty()) {
    std::ifstream in(beliefs);
    if (!in) return usage_error("--beliefs " + beliefs + ": cannot open");
    try {
      belief_lines = keepaway::read_belief_log(in, beliefs);
    } catch (const std::exception& e) {
      return usage_error(std::string("--beliefs: ") + e.what());
    }
  }
  std::string what;
  if (cycle) {
    from = to = *cycle;
    what = "cycle " + std::to_string(*cycle);
  } else if (episode || longest) {
    std::optional<render::EpisodeSpan> span;
    if (longest) {
      span = render::longest_episode(spans);
    } else {
      for (const auto& s : spans) {
        if (s.episode == *episode) span = s;
      }
    }
    if (!span) {
      return usage_error(longest ? "--kwy " + kwy + " has no episode"
                                 : "--episode " + std::to_string(*episode) + ": not in " + kwy);
    }
    // The end cycle's show already has the referee's reset: the episode's last picture is the cycle before.
    from = span->start;
    to = std::max(span->start, span->end - 1);
    char buf[120];
    std::snprintf(buf, sizeof buf, "episode %d (cycles %d-%d, %s)", span->episode, from, to,
                  span->reason == 't' ? "taken" : "out");
    what = buf;
  } else {
    what = "cycles " + cycles;
  }
  try {
    const render::SceneBuilder builder(log, spans, belief_lines);
    std::vector<int> times = builder.times(from, to);
    if (times.empty()) return usage_error(game_log + " has no show in " + what);
    const std::optional<int> trail_from = cycles.empty() ? std::nullopt : std::optional<int>(from);
    auto picture = [&](int t) { return render::paint(*builder.at(t, trail_from), view); };
    if (!png.empty()) {
      render::write_png(picture(times.front()), png);
      std::printf("render: %s: cycle %d -> %s\n", what.c_str(), times.front(), png.c_str());
    }
    std::vector<int> frames;
    for (std::size_t i = 0; i < times.size(); i += static_cast<std::size_t>(every)) frames.push_back(times[i]);
    if (frames.back() != times.back()) frames.push_back(times.back());  // the end is always shown
    if (!strip.empty()) {
      std::vector<render::Image> images;
      images.reserve(frames.size());
      render::View small = view;
      for (int t : frames) images.push_back(render::paint(*builder.at(t, trail_from), small));
      render::write_png(render::tile(images, columns), strip);
      std::printf("render: %s: %zu pictures -> %s\n", what.c_str(), images.size(), strip.c_str());
    }
    if (!gif.empty()) {
      std::vector<render::Image> images;
      images.reserve(frames.size());
      for (int t : frames) images.push_back(picture(t));
      render::write_gif(images, gif, delay_ms / 10);
      std::printf("render: %s: %zu frames -> %s\n", what.c_str(), images.size(), gif.c_str());
    }
  } catch (const std::exception& e) {
    std::cerr << "render: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
