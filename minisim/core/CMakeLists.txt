# minisim_core: parameters, world state, physics, command effects, sensors as records, keepaway referee, episode log.
add_library(minisim_core
  core_placeholder.cpp
)
target_link_libraries(minisim_core PUBLIC rcss_protocol spdlog::spdlog)
