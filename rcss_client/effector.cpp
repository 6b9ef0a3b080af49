// Effector: the one place a player's cycle commands are written and handed to the world model.
#include "rcss_client/effector.hpp"

#include <variant>

#include "rcss_client/world/world_model.hpp"

namespace rcss::client {

bool Effector::add(const Command& c) {
  if (std::holds_alternative<cmd::Done>(c) || std::holds_alternative<cmd::Bye>(c)) return false;
  if (is_body_command(c)) {
    if (body_written_) {
      ++dropped_body_commands_;
      return false;
    }
    body_written_ = true;
  }
  write_command(c, writer_);
  note_sent(world_, c);
  return true;
}

}  // namespace rcss::client
