# Tests of rcss_client (net, world, skills, player cycle); protocol/ holds the rcss_protocol tests.
add_subdirectory(protocol)

ka_add_test(rcss_client_test
  SOURCES net/channel_test.cpp world/localisation_test.cpp world/neck_test.cpp world/collision_test.cpp
          skills/skills_test.cpp
          client/player_client_test.cpp client/effector_test.cpp
  LIBS rcss_client)

# Replaying recorded datagrams through a world model: shared by the world-model and the keepaway agent tests.
add_library(ka_transcript_replay STATIC world/transcript_replay.cpp)
target_link_libraries(ka_transcript_replay PUBLIC rcss_client)

ka_add_test(rcss_client_world_test
  SOURCES world/world_accuracy_test.cpp
  LIBS ka_transcript_replay)
