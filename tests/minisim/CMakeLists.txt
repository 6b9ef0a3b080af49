# Tests of minisim_core (core/) and minisim_server (server/).
add_subdirectory(core)
add_subdirectory(server)
