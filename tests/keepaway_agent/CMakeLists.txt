# Tests of the keepaway library.
ka_add_test(keepaway_test
  SOURCES agent_test.cpp policy_file_test.cpp policy_test.cpp say_codec_test.cpp state_features_test.cpp taker_test.cpp
          team_view_test.cpp belief_errors_test.cpp belief_replay_test.cpp join_gaps_test.cpp sarsa_test.cpp
          runner_test.cpp
  LIBS keepaway ka_transcript_replay)
