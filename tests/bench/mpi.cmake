# bench_mpi: the MPI evaluator's episodes/s and rank 0's cost per handed-out batch (run it under mpirun).
add_executable(bench_mpi ${CMAKE_CURRENT_LIST_DIR}/mpi_bench.cpp)
target_link_libraries(bench_mpi PRIVATE trainer_registry CLI11::CLI11)
