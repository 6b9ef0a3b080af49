# keepaway_inprocess: in-process matches (minisim's server + keepaway agents in one thread), the in-process
# evaluator, policy evaluations (evaluate_policy), online Sarsa learning (learn_sarsa) and the Gymnasium-shaped
# KeepawayEnv.
add_library(keepaway_inprocess
  match_setup.cpp
  in_process_match.cpp
  player_channel.cpp
  in_process_evaluator.cpp
  keepaway_env.cpp
  policy_evaluation.cpp
  sarsa_learning.cpp
)
target_link_libraries(keepaway_inprocess PUBLIC ka_options trainer_core minisim_server keepaway spdlog::spdlog
                      Threads::Threads)


add_executable(evaluate_policy evaluate_policy_main.cpp)
target_link_libraries(evaluate_policy PRIVATE keepaway_inprocess CLI11::CLI11)

add_executable(learn_sarsa learn_sarsa_main.cpp)
target_link_libraries(learn_sarsa PRIVATE keepaway_inprocess CLI11::CLI11)
