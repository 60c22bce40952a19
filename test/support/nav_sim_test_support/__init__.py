"""Planners and helpers for the nav_sim tests (not shipped)."""
