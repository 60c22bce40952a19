"""Training-only scenarios for SACPlanner: the situations in which the hybrid planner hands over.

This package builds worlds, people, appearing obstacles and the hybrid's waypoint hand-over,
and senses them with the simulator's LiDAR and local costmap (``nav_sim``). It is used by
training and evaluation only; the inference runtime in ``sac_inference`` never imports it.
"""
