"""Scenario data files (C1-C4 and their worlds)."""
