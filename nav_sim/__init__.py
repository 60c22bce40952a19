"""nav_sim: a fast 2-D navigation simulator for local-planner evaluation."""
