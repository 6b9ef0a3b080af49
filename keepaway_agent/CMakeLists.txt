# keepaway library (features, SMDP loop, roles, policies, policy files, Sarsa learner, belief errors) and the keepaway_player and belief_errors executables.
add_library(keepaway
  agent.cpp
  belief_errors.cpp
  file_text.cpp
  join_gaps.cpp
  keeper.cpp
  policy.cpp
  policy_file.cpp
  sarsa_learner.cpp
  sarsa_policy.cpp
  sarsa_weights_file.cpp
  runner.cpp
  say_codec.cpp
  state_features.cpp
  taker.cpp
  team_view.cpp
  tile_coding.cpp
)
target_link_libraries(keepaway PUBLIC ka_options rcss_client rcss_protocol nlohmann_json::nlohmann_json Eigen3::Eigen spdlog::spdlog)

add_executable(keepaway_player main.cpp)
target_link_libraries(keepaway_player PRIVATE keepaway CLI11::CLI11)

add_executable(belief_errors belief_errors_main.cpp)
target_link_libraries(belief_errors PRIVATE keepaway CLI11::CLI11)
