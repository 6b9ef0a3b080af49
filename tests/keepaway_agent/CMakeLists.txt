# Tests of the keepaway library.
