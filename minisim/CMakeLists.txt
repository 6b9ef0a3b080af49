# minisim_core (parameters, physics, sensors, referee; no sockets, no clocks), minisim_server and the executable.
add_library(minisim_core
  core/core_placeholder.cpp
)
target_link_libraries(minisim_core PUBLIC rcss_protocol spdlog::spdlog)
