// The classic keepaway set-up tokens.
#include "trainer/classic_setup.hpp"

namespace trainer {

std::vector<std::string> classic_keepaway_tokens() {
  return {
      "server::synch_mode=true",          "server::keepaway=true",
      "server::keepaway_start=-1",        "server::half_time=-1",
      "server::use_offside=false",        "server::forbid_kick_off_offside=false",
      "server::stamina_inc_max=3500",     "server::synch_offset=80",
      "server::visible_angle=360",        "server::drop_ball_time=0",
      "server::game_logging=false",       "server::text_logging=false",
      // the trainer that starts play (and holds the clock on minisim) is an offline coach: rcssserver takes one only so
      "server::coach_w_referee=true",
  };
}

}  // namespace trainer
