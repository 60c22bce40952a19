"""Building blocks shared by the simulator (nav_sim) and the on-robot code (sac_inference).

costmap_2d cost values (costs), the costmap grid (costmap), inflation of lethal cells
(inflation) and unicycle motion under velocity and acceleration limits (unicycle). This package
imports neither nav_sim nor sac_inference.
"""
