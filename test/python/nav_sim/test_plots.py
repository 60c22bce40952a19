"""What the trajectory figure draws for a run: agents to scale, the footprint at a collision."""

import numpy as np
import pytest
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Polygon

from nav_sim.collision import polygon_disc_distances
from nav_sim.plots import draw_run_obstacles
from nav_sim.robot import JACKAL_FOOTPRINT, transform_footprint
from nav_sim.scenario import load_scenario
from nav_sim.simulation import RunResult, RunTrace, Simulation

DISC = (10.95, 2.057)
POSE = (11.470, 2.298, -1.8705)  # the origin 0.57 m from the disc's centre, a corner touching it


def grazing_collision() -> RunResult:
    """A robot whose front corner touches a 0.25 m disc while its origin is 0.32 m from the disc's edge."""
    states = np.array([[0.0, 11.5, 3.5, -1.57, 0.0, 0.0], [2.82, *POSE, 0.4, 0.0]])
    agents = np.array([[1.0, 0.0, *DISC], [2.8, 0.0, *DISC]])
    trace = RunTrace(
        states, np.zeros((0, 8)), [], np.zeros(0), [], np.zeros((0, 2)), agents, np.zeros((2, 3)),
        agent_radii=np.array([0.25]), footprint=JACKAL_FOOTPRINT.copy(),
    )
    collision = {"t": 2.82, "x": POSE[0], "y": POSE[1], "yaw": POSE[2], "contact_x": DISC[0], "contact_y": DISC[1],
                 "kind": "agent", "agent": "cutout"}
    return RunResult("C2", "sac", 1, "collision", 2.82, collision=collision, trace=trace)


def test_agents_are_drawn_to_scale_and_the_footprint_where_it_touched():
    ax = Figure().add_subplot()
    patches = draw_run_obstacles(ax, grazing_collision(), track_alpha=0.1)
    discs = [p for p in patches if isinstance(p, Circle)]
    outlines = [p for p in patches if isinstance(p, Polygon)]
    assert len(discs) == 1 and len(outlines) == 1
    assert discs[0].center == pytest.approx(DISC) and discs[0].radius == pytest.approx(0.25)
    drawn = outlines[0].get_xy()[:4]
    assert drawn == pytest.approx(transform_footprint(JACKAL_FOOTPRINT, *POSE))
    # What the figure shows touches: the drawn footprint overlaps the drawn disc.
    assert polygon_disc_distances(drawn, np.array([DISC]), np.array([0.25]))[0] == 0.0


def test_a_trace_without_radii_draws_tracks_only():
    result = grazing_collision()
    result.trace.agent_radii = np.zeros(0)
    result.trace.footprint = np.zeros((0, 2))
    ax = Figure().add_subplot()
    assert draw_run_obstacles(ax, result, track_alpha=0.1) == []
    assert len(ax.lines) == 2  # the track and the cross


def test_a_simulated_trace_carries_the_agents_radii_and_the_footprint():
    ep = load_scenario("C3").episode(0)
    trace = Simulation(ep).trace()
    assert trace.agent_radii == pytest.approx([a.radius for a in ep.agents])
    assert trace.footprint == pytest.approx(ep.robot.footprint)
