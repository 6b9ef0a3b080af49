// Tests of render: scenes from a constructed game log put the objects where the log does (pixel checks), episodes
// come from the .kwy, a GIF of an episode has one frame per cycle, and the CLI names its errors.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/field_painter.hpp"
#include "render/gif_writer.hpp"
#include "render/scene_builder.hpp"
#include "tests/support/process_support.hpp"

namespace render {
namespace {

namespace fs = std::filesystem;

std::string player(char side, int unum, double x, double y, double body) {
  std::ostringstream s;
  s << "((" << side << " " << unum << ") 0 0x1 " << x << " " << y << " 0 0 " << body
    << " 0 (v h 360) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0))";
  return s.str();
}

// Cycles 0..29: the ball moves right 0.2 m a cycle from (-5, 0); keeper 1 at the centre, taker 1 at (5, 5).
std::string constructed_log() {
  std::ostringstream s;
  s << "ULG5\n";
  for (int t = 0; t < 30; ++t) {
    s << "(show " << t << " ((b) " << -5 + 0.2 * t << " 0 0.2 0) " << player('l', 1, 0, 0, 0) << " "
      << player('r', 1, 5, 5, 90) << ")\n";
  }
  return s.str();
}

rcss::protocol::GameLog read_log(const std::string& text) {
  rcss::protocol::GameLog log;
  const auto err = rcss::protocol::GameLogReader().read(text, log);
  EXPECT_FALSE(err.has_value()) << err->to_string();
  return log;
}

TEST(Render, ObjectsAreWhereTheLogPutsThem) {
  const auto log = read_log(constructed_log());
  const SceneBuilder b(log, {{1, 0, 20, 't'}, {2, 20, 30, 'o'}});
  const auto scene = b.at(0);
  ASSERT_TRUE(scene);
  View v;
  const Image img = paint(*scene, v);
  EXPECT_EQ(img.width, static_cast<int>((20 + 2 * v.margin_m) * v.pixels_per_m));
  auto pixel = [&](Vec2 f) {
    const Vec2 p = to_pixel(*scene, v, f);
    return img.at(static_cast<int>(p.x), static_cast<int>(p.y));
  };
  EXPECT_EQ(pixel({0, 0.3}), kKeeper);  // below the keeper's centre (its body line points right)
  EXPECT_EQ(pixel({5, 4.7}), kTaker);   // above the taker's centre (it faces down, y grows downwards)
  EXPECT_EQ(pixel({-5, 0}), kBall);
  EXPECT_EQ(pixel({-11, -11}), kGrass);  // outside the region
  EXPECT_EQ(pixel({0, -10}), kLine);     // the region's top line
  EXPECT_EQ(scene->caption, "episode 1  cycle 0  (0.0 s)");
  // A later cycle: the ball has moved and left a trail from the episode's start.
  const auto later = b.at(15);
  EXPECT_EQ(later->ball_trail.size(), 15u);
  const Image img2 = paint(*later, v);
  const Vec2 bp = to_pixel(*later, v, {-5 + 0.2 * 15, 0});
  EXPECT_EQ(img2.at(static_cast<int>(bp.x), static_cast<int>(bp.y)), kBall);
  EXPECT_EQ(b.at(19)->ended, "taken");         // the cycle before the reset
  EXPECT_EQ(b.at(20)->ball_trail.size(), 0u);  // episode 2 starts a new trail
  EXPECT_FALSE(b.at(99).has_value());
}

TEST(Render, BeliefsAreDrawnBesideTheTruth) {
  const auto log = read_log(constructed_log());
  keepaway::BeliefLine bl;
  bl.time = 4;
  bl.side = rcss::protocol::Side::kLeft;
  bl.unum = 1;
  bl.ball_pos = {-2, 3};
  bl.ball_conf = 1.0;
  const SceneBuilder b(log, {}, {bl});
  const auto scene = b.at(5);
  ASSERT_TRUE(scene && scene->belief);
  View v;
  const Image img = paint(*scene, v);
  const Vec2 ring = to_pixel(*scene, v, {-2, 3});
  const double r = std::max(2.5, 0.4 * v.pixels_per_m);
  EXPECT_EQ(img.at(static_cast<int>(ring.x + r), static_cast<int>(ring.y)), kBelief);
  EXPECT_FALSE(b.at(20)->belief.has_value());  // 16 cycles old: not drawn
}

TEST(Render, AGifOfAnEpisodeHasOneFramePerCycle) {
  const auto log = read_log(constructed_log());
  const SceneBuilder b(log, {{1, 0, 20, 't'}});
  std::vector<Image> frames;
  View v;
  v.pixels_per_m = 4;
  for (int t : b.times(0, 19)) frames.push_back(paint(*b.at(t), v));
  const fs::path gif = fs::temp_directory_path() / ("ka_render_" + std::to_string(::getpid()) + ".gif");
  write_gif(frames, gif, 10);
  EXPECT_EQ(gif_frame_count(gif), 20);
  EXPECT_THROW(write_gif({}, gif, 10), std::invalid_argument);
  EXPECT_THROW(write_gif(frames, "/nonexistent/dir/x.gif", 10), std::runtime_error);
  fs::remove(gif);
  // A strip tiles the pictures.
  const Image strip = tile({frames[0], frames[1], frames[2]}, 2);
  EXPECT_EQ(strip.width, 2 * frames[0].width);
  EXPECT_EQ(strip.height, 2 * frames[0].height);
}

TEST(RenderCli, WritesPicturesAndNamesBadInput) {
  const fs::path dir = fs::temp_directory_path() / ("ka_render_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "g.rcg") << constructed_log();
  std::ofstream(dir / "k.kwy") << "# Keepers: 3\n1\t0\t20\t20\tt\n2\t20\t30\t10\to\n";
  const std::string bin = std::string(KA_BIN_DIR) + "/render";
  auto run = [&](std::vector<std::string> args) {
    args.insert(args.begin(), bin);
    return ka::test::run_program(args, std::chrono::seconds(60));
  };
  auto ok = run({"--game-log", (dir / "g.rcg").string(), "--kwy", (dir / "k.kwy").string(), "--longest", "--gif",
                 (dir / "e.gif").string(), "--png", (dir / "e.png").string()});
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_EQ(gif_frame_count(dir / "e.gif"), 20);
  EXPECT_GT(fs::file_size(dir / "e.png"), 1000u);
  for (const auto& [args, fault] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--game-log", (dir / "none.rcg").string(), "--cycle", "1", "--png", "x.png"}, "--game-log"},
           {{"--game-log", (dir / "g.rcg").string(), "--longest", "--png", "x.png"}, "--kwy"},
           {{"--game-log", (dir / "g.rcg").string(), "--cycles", "9-3", "--gif", "x.gif"}, "--cycles"},
           {{"--game-log", (dir / "g.rcg").string(), "--cycle", "3"}, "output"},
           {{"--game-log", (dir / "g.rcg").string(), "--cycle", "500", "--png", "x.png"}, "no show"},
           {{"--game-log", (dir / "g.rcg").string(), "--kwy", (dir / "k.kwy").string(), "--episode", "7", "--png",
             "x.png"},
            "--episode 7"}}) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(fault), std::string::npos) << r.output;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace render
