// Command text encoding (rcssserver's player command grammar) and the hand-over of sent commands to the world model.
#include "rcss_client/skills/command.hpp"

#include <type_traits>

#include "rcss_client/world/world_model.hpp"

namespace rcss::client {

bool is_body_command(const Command& c) {
  return std::holds_alternative<cmd::Dash>(c) || std::holds_alternative<cmd::Turn>(c) ||
         std::holds_alternative<cmd::Kick>(c) || std::holds_alternative<cmd::Move>(c) ||
         std::holds_alternative<cmd::Catch>(c) || std::holds_alternative<cmd::Tackle>(c);
}

void write_command(const Command& c, protocol::CommandWriter& w) {
  std::visit(
      [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, cmd::Dash>) {
          if (m.dir_deg != 0.0)
            w.dash(m.power, m.dir_deg);
          else
            w.dash(m.power);
        } else if constexpr (std::is_same_v<T, cmd::Turn>) {
          w.turn(m.moment_deg);
        } else if constexpr (std::is_same_v<T, cmd::TurnNeck>) {
          w.turn_neck(m.moment_deg);
        } else if constexpr (std::is_same_v<T, cmd::Kick>) {
          w.kick(m.power, m.dir_deg);
        } else if constexpr (std::is_same_v<T, cmd::Move>) {
          w.move(m.pos.x, m.pos.y);
        } else if constexpr (std::is_same_v<T, cmd::Say>) {
          w.say(m.message);
        } else if constexpr (std::is_same_v<T, cmd::ChangeView>) {
          w.change_view(m.width, m.quality);
        } else if constexpr (std::is_same_v<T, cmd::Catch>) {
          w.catch_ball(m.dir_deg);
        } else if constexpr (std::is_same_v<T, cmd::Tackle>) {
          w.tackle(m.power_or_dir);
        } else if constexpr (std::is_same_v<T, cmd::PointTo>) {
          if (m.off)
            w.pointto_off();
          else
            w.pointto(m.dist, m.dir_deg);
        } else if constexpr (std::is_same_v<T, cmd::AttentionTo>) {
          if (m.off)
            w.attentionto_off();
          else
            w.attentionto(m.our ? protocol::TeamRef::kOur : protocol::TeamRef::kOpp, m.unum);
        } else if constexpr (std::is_same_v<T, cmd::Done>) {
          w.done();
        } else if constexpr (std::is_same_v<T, cmd::Bye>) {
          w.bye();
        }
      },
      c);
}

std::string commands_text(const Commands& cs) {
  protocol::CommandWriter w;
  for (const auto& c : cs) write_command(c, w);
  return w.take();
}

void note_sent(WorldModel& wm, const Command& c) {
  if (const auto* d = std::get_if<cmd::Dash>(&c))
    wm.on_dash(d->power, d->dir_deg);
  else if (const auto* t = std::get_if<cmd::Turn>(&c))
    wm.on_turn(t->moment_deg);
  else if (const auto* n = std::get_if<cmd::TurnNeck>(&c))
    wm.on_turn_neck(n->moment_deg);
  else if (const auto* k = std::get_if<cmd::Kick>(&c))
    wm.on_kick(k->power, k->dir_deg);
  else if (const auto* m = std::get_if<cmd::Move>(&c))
    wm.on_move(m->pos);
}

}  // namespace rcss::client
