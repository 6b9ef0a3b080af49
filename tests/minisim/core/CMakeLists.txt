# Tests of minisim_core: physics, vision, hearing, referee, episode log, parameters, determinism.
ka_add_test(minisim_core_tests
  SOURCES
    physics_test.cpp
    vision_test.cpp
    simulation_test.cpp
    referee_test.cpp
    params_test.cpp
    determinism_test.cpp
    ground_truth_test.cpp
  LIBS minisim_core)
