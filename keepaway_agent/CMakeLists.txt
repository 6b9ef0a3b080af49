# keepaway library (features, SMDP loop, roles, policies, policy files) and the keepaway_player executable.
