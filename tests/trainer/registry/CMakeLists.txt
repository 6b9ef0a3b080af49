# Tests of trainer_registry and trainer_mpi: every evaluator kind, the MPI messages and the batch pool.
ka_add_test(trainer_registry_test
  SOURCES
    evaluator_registry_test.cpp
    mpi_wire_test.cpp
    batch_pool_test.cpp
  LIBS trainer_registry)
