# minisim: core/ (no sockets, no clocks), server/ (sessions, encoders, clocks, UDP) and the minisim executable.
add_subdirectory(core)
add_subdirectory(server)

add_executable(minisim main.cpp)
target_link_libraries(minisim PRIVATE minisim_server)
