"""The DWA bindings under their first name: the same objects as ``hlp_core.dwa``."""

from hlp_core.dwa import *
