# trainer_registry: builds every evaluator the trainer offers (in-process, MPI, processes, fake) in one place.
add_library(trainer_registry evaluator_registry.cpp)
target_link_libraries(trainer_registry PUBLIC ka_options keepaway_inprocess trainer_mpi trainer_core)
