# Integration tests of the trainer executable: flags, end-to-end runs (fake server; minisim when built), resume
# after a stop or a SIGKILL, crash-and-hang retry through the executable; the reproducible process evaluator.
ka_add_test(trainer_integration_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/trainer/trainer_cli_test.cpp
  LIBS trainer_core)
add_dependencies(trainer_integration_test trainer)
target_compile_definitions(trainer_integration_test PRIVATE
  KA_TRAINER_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/trainer"
  KA_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_learning_curve")
if(TARGET minisim AND TARGET keepaway_player)
  add_dependencies(trainer_integration_test minisim keepaway_player)
  target_compile_definitions(trainer_integration_test PRIVATE KA_HAVE_MINISIM=1)
  # The process evaluator on minisim reproduces the in-process evaluator's durations (needs the in-process match).
  if(TARGET keepaway_inprocess)
    target_sources(trainer_integration_test PRIVATE ${CMAKE_CURRENT_LIST_DIR}/trainer/process_repro_test.cpp)
    target_link_libraries(trainer_integration_test PRIVATE keepaway_inprocess)
    target_compile_definitions(trainer_integration_test PRIVATE KA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()
# The trainer under mpirun: results equal across ranks, a killed or hung rank, resume (needs Open MPI's mpiexec).
if(MPIEXEC_EXECUTABLE AND TARGET trainer)
  ka_add_test(mpi_training_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/trainer/mpi_training_test.cpp
    LIBS trainer_core)
  add_dependencies(mpi_training_test trainer)
  target_compile_definitions(mpi_training_test PRIVATE KA_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
