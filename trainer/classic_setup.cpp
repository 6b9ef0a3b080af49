// The classic keepaway set-up tokens and the cycle length of a token list.
#include "trainer/classic_setup.hpp"

#include <stdexcept>
#include <string_view>

namespace trainer {

std::vector<std::string> classic_keepaway_tokens() {
  return {
      "server::synch_mode=true",
      "server::keepaway=true",
      "server::keepaway_start=-1",
      "server::half_time=-1",
      "server::use_offside=false",
      "server::forbid_kick_off_offside=false",
      "server::stamina_inc_max=3500",
      "server::synch_offset=80",
      "server::visible_angle=360",
      "server::drop_ball_time=0",
      "server::game_logging=false",
      "server::text_logging=false",
      // the trainer that starts play (and holds the clock on minisim) is an offline coach: rcssserver takes one only so
      "server::coach_w_referee=true",
  };
}

double cycle_seconds(const std::vector<std::string>& server_tokens) {
  constexpr std::string_view kKey = "server::simulator_step=";
  int step_ms = 100;
  for (const std::string& t : server_tokens) {
    if (t.rfind(kKey, 0) != 0) continue;
    const std::string value = t.substr(kKey.size());
    const bool digits =
        !value.empty() && value.size() <= 6 && value.find_first_not_of("0123456789") == std::string::npos;
    const int ms = digits ? std::stoi(value) : 0;
    if (ms < 1 || ms > 100000) {
      throw std::invalid_argument("bad " + t + ": server::simulator_step must be a whole number of ms in 1..100000");
    }
    step_ms = ms;
  }
  return step_ms / 1000.0;
}

}  // namespace trainer
