# minisim: core/ (no sockets, no clocks), server/ (sessions, encoders, clocks, UDP) and the minisim executable.
add_subdirectory(core)
add_subdirectory(server)
