"""sac_inference: the learned half of hybrid_local_planner (SACPlanner)."""
