# Tests of rcss_client (net, world, skills, player cycle); protocol/ holds the rcss_protocol tests.
add_subdirectory(protocol)
