"""``python -m nav_sim``: the command line."""

import sys

from nav_sim.cli import main

sys.exit(main())
