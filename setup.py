"""Python packages of hybrid_local_planner, installed through catkin_python_setup()."""

from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=["nav_sim", "sac_inference"], package_dir={"": "."}))
