# trainer_core (genome, GA, schedule, evaluators) and the trainer executable.
add_library(trainer_core
  best_list.cpp
  classic_setup.cpp
  coach_start.cpp
  evaluator_factory.cpp
  fake_evaluator.cpp
  duration_stats.cpp
  final_benchmark.cpp
  ga_config.cpp
  ga_state.cpp
  genome.cpp
  kwy_log.cpp
  match_seeds.cpp
  operators.cpp
  cross_entropy.cpp
  parallel_requests.cpp
  policy_export.cpp
  population.cpp
  process_evaluator.cpp
  random_streams.cpp
  run_files.cpp
  subprocess.cpp
  three_phase.cpp
  training_run.cpp
)
target_link_libraries(trainer_core PUBLIC ka_options keepaway spdlog::spdlog nlohmann_json::nlohmann_json
                      Threads::Threads)

add_subdirectory(inprocess)
add_subdirectory(mpi)
add_subdirectory(registry)

add_executable(trainer main.cpp)
target_link_libraries(trainer PRIVATE trainer_registry CLI11::CLI11)
target_compile_definitions(trainer PRIVATE
  TRAINER_DEFAULT_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_learning_curve")
