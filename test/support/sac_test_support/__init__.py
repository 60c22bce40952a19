"""Test support of the SACPlanner service (not shipped): a fixed reference request and a loopback ROS setup.

Tests, rostest checkers and benchmarks put ``test/support`` on sys.path to import this package.
"""
