// Scenes from game logs, episode logs and belief logs.
#include "render/scene_builder.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace render {

using rcss::protocol::Side;

std::vector<EpisodeSpan> episode_spans(const trainer::KwyLog& kwy) {
  std::vector<EpisodeSpan> out;
  for (const auto& e : kwy.episodes) out.push_back({e.episode, e.start_cycle, e.end_cycle, e.end_reason});
  return out;
}

std::optional<EpisodeSpan> longest_episode(const std::vector<EpisodeSpan>& spans) {
  std::optional<EpisodeSpan> best;
  for (const auto& s : spans) {
    if (!best || s.end - s.start > best->end - best->start) best = s;
  }
  return best;
}

SceneBuilder::SceneBuilder(const rcss::protocol::GameLog& log, std::vector<EpisodeSpan> episodes,
                           std::vector<keepaway::BeliefLine> beliefs)
    : log_(log), episodes_(std::move(episodes)), beliefs_(std::move(beliefs)) {
  if (log_.shows.empty()) throw std::invalid_argument("the game log has no (show ...) lines");
  if (log_.server_params) {
    length_m_ = log_.server_params->keepaway_length;
    width_m_ = log_.server_params->keepaway_width;
    cycle_s_ = log_.server_params->simulator_step / 1000.0;
  }
  std::stable_sort(beliefs_.begin(), beliefs_.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
}

std::optional<EpisodeSpan> SceneBuilder::episode_at(int time) const {
  for (const auto& e : episodes_) {
    if (time >= e.start && time < e.end) return e;  // the end cycle's show is the next episode's reset
  }
  return std::nullopt;
}

std::vector<int> SceneBuilder::times(int from, int to) const {
  std::vector<int> out;
  for (const auto& s : log_.shows) {
    if (s.time >= from && s.time <= to && (out.empty() || out.back() != s.time)) out.push_back(s.time);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::optional<Scene> SceneBuilder::at(int time, std::optional<int> trail_from) const {
  const rcss::protocol::GameLogShow* show = log_.show_at(time);
  if (!show) return std::nullopt;
  Scene sc;
  sc.cycle = time;
  sc.region_length_m = length_m_;
  sc.region_width_m = width_m_;
  sc.ball = show->ball_pos;
  for (const auto& p : show->players) {
    if (!p.enabled()) continue;
    sc.players.push_back({p.side == Side::kLeft, p.unum, p.pos, p.body_deg});
  }
  const auto ep = episode_at(time);
  const int from = trail_from ? *trail_from : ep ? ep->start : time;
  for (int t : times(from, time - 1)) sc.ball_trail.push_back(log_.show_at(t)->ball_pos);
  char caption[160];
  if (ep) {
    std::snprintf(caption, sizeof caption, "episode %d  cycle %d  (%.1f s)", ep->episode, time,
                  (time - ep->start) * cycle_s_);
    if (time == ep->end - 1) sc.ended = ep->reason == 't' ? "taken" : "out";
  } else {
    std::snprintf(caption, sizeof caption, "cycle %d", time);
  }
  sc.caption = caption;
  // The player's last belief at or before this cycle (within 3 cycles: a belief is drawn only while it is current).
  const keepaway::BeliefLine* belief = nullptr;
  for (const auto& b : beliefs_) {
    if (b.time > time) break;
    if (time - b.time <= 3) belief = &b;
  }
  if (belief) {
    SceneBelief sb;
    sb.keeper = belief->side == Side::kLeft;
    sb.unum = belief->unum;
    if (belief->ball_conf > 0.0) sb.ball = belief->ball_pos;
    sb.players.push_back({sb.keeper, belief->unum, belief->self_pos, belief->self_body_deg});
    for (const auto& o : belief->players) sb.players.push_back({o.side == Side::kLeft, o.unum, o.pos, 0.0});
    sc.belief = std::move(sb);
  }
  return sc;
}

}  // namespace render
