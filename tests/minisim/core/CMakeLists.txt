# Tests of minisim_core.
