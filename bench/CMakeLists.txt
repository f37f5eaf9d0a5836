# benchmark: added below
