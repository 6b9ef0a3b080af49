# trainer_core (genome, GA, schedule, evaluators) and the trainer executable.
