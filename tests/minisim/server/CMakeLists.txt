# Tests of minisim_server.
