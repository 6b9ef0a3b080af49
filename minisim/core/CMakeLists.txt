# minisim_core: parameters, world state, physics, command effects, sensors as records, keepaway referee, episode log.
add_library(minisim_core
  play_mode.cpp
  param_ranges.cpp
  param_tokens.cpp
  match_params.cpp
  random_streams.cpp
  simulation.cpp
  commands_apply.cpp
  physics.cpp
  quantize.cpp
  fast_angle.cpp
  vision.cpp
  referee.cpp
  keepaway_referee.cpp
  episode_log.cpp
  state_hash.cpp
  show_state.cpp
)
target_link_libraries(minisim_core PUBLIC rcss_protocol spdlog::spdlog)
