"""Python packages of hybrid_local_planner, installed through catkin_python_setup()."""

from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(
    **generate_distutils_setup(
        packages=["dwa_reference", "hlp_common", "nav_sim", "nav_sim.planners", "nav_sim.scenarios", "sac_inference", "sac_training"],
        package_dir={"": "."},
        package_data={
            "nav_sim.scenarios": ["*.yaml"],
            "sac_inference": ["models/*.pt", "models/*.json", "models/*.md"],
        },
    )
)
