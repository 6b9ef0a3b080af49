# Tests of minisim_core: physics, vision, hearing, referee, episode log, parameters, determinism.
ka_add_test(minisim_core_tests
  SOURCES
    physics_test.cpp
    vision_test.cpp
    simulation_test.cpp
    referee_test.cpp
    params_test.cpp
    determinism_test.cpp
    snapshot_test.cpp
    ground_truth_test.cpp
  LIBS minisim_core)

# minisim's step, noise off, against a per-step replay of rcssserver 15.0.1 (tests/data/rcssserver15/physics_replay);
# links minisim_server for the command parser.
ka_add_test(minisim_physics_replay_test
  SOURCES physics_replay_test.cpp
  LIBS minisim_server)
