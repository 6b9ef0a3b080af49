# Tests of trainer_core.
