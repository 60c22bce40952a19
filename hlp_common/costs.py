"""costmap_2d's cell cost values."""

FREE_SPACE = 0
"""A cell known to be free."""

INSCRIBED_INFLATED_OBSTACLE = 253
"""A cell within the inscribed radius of a lethal cell: the robot centre there means collision."""

LETHAL_OBSTACLE = 254
"""A cell holding an obstacle."""

NO_INFORMATION = 255
"""A cell of unknown state."""
