# trainer_mpi: the MPI evaluator (rank 0 hands out batches of matches; every rank plays them on its threads).
add_library(trainer_mpi
  batch_pool.cpp
  mpi_evaluator.cpp
  mpi_session.cpp
  mpi_wire.cpp
  mpi_worker.cpp
)
target_link_libraries(trainer_mpi PUBLIC ka_options trainer_core MPI::MPI_CXX spdlog::spdlog
                      nlohmann_json::nlohmann_json Threads::Threads)
