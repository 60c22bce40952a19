"""When, within the simulated loop, the costmaps are updated and the commands take effect.

Through ROS the control loop does not run in lockstep with the simulator: move_base's controller
timer starts with the goal, costmap_2d's update timer started with the node (so its phase against
the goal is arbitrary), a scan reaches the costmap only after the step it was taken in, and a
command acts from the step in which it arrives. :class:`LoopTiming` states these as times on the
physics-step grid; :func:`resolve` turns them into step counts for one run (a ``"random"`` phase is
drawn from the run's seed, so a seed still reproduces its run exactly). ``LoopTiming.ideal()`` is
the lockstep loop (costmap updated from the scan of the same step right before each cycle, the
command acting at once).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: The value of a phase that is drawn per run (uniformly over the physics steps of one period).
RANDOM = "random"

#: ROS paths with a measured timing (see docs/simulator.md, "Loop timing").
ROS_PATHS = ("move_base", "harness")

#: Start delay (s) of the harness by planner. With ``HybridPlannerROS`` (``sac``, ``hybrid``) the
#: robot moves 0.10-0.30 s after the start (40 runs), a cycle at an arbitrary phase; with
#: ``DWAPlannerROS`` 0.36-0.82 s (its first commands about 0.6 s late), the default.
HARNESS_START_DELAY = {"sac": 0.0, "hybrid": 0.0}


@dataclass(frozen=True)
class LoopTiming:
    """The ROS loop's timing in the simulated loop (all times in simulated seconds).

    Attributes:
        control_phase: control cycles run at ``control_phase + n / planner_rate`` (n >= 0) in
            [0, one control period), or ``"random"``; the move_base executive also runs a cycle
            at the goal (t = 0), as move_base's controller does when the goal arrives. 0.18 s:
            move_base takes the goal one physics step before the bridge starts the scenario
            clock, so its cycles fall one step before each 0.2 s mark.
        costmap_phase: the local and global costmaps are updated at ``costmap_phase + n /
            costmap_update_frequency`` (and once at t = 0: the costmap built while the robot
            waited for its goal), in [0, one update period), or ``"random"``. costmap_2d's
            update timer starts with the node, so against the goal its phase is arbitrary.
        costmap_update_frequency: costmap updates per second (costmap_2d's ``update_frequency``);
            must divide the physics rate.
        scan_delay: a costmap update uses the latest scan taken at least this long before it
            (0.02 s: one physics step; the scan of the update's own step is not in yet).
        command_delay: a command acts this long after the cycle that computed it (rounded to
            whole physics steps).
        start_delay: no control cycle runs before this time (s); the harness's first commands
            come this late (its costmap is current only once the bridge publishes one after the
            start, and it takes the plan at a cycle after that).
    """

    control_phase: float | str = 0.18
    costmap_phase: float | str = RANDOM
    costmap_update_frequency: float = 5.0
    scan_delay: float = 0.02
    command_delay: float = 0.0
    start_delay: float = 0.0

    def __post_init__(self) -> None:
        """Check the fields; raise ValueError naming a bad one."""
        for name in ("control_phase", "costmap_phase"):
            value = getattr(self, name)
            if isinstance(value, str):
                if value != RANDOM:
                    raise ValueError(f"LoopTiming.{name} must be a time (s) or '{RANDOM}', got {value!r}")
            elif isinstance(value, bool) or not isinstance(value, (int, float)) or not (math.isfinite(value) and value >= 0):
                raise ValueError(f"LoopTiming.{name} must be a time >= 0 (s) or '{RANDOM}', got {value!r}")
        f = self.costmap_update_frequency
        if isinstance(f, bool) or not isinstance(f, (int, float)) or not (math.isfinite(f) and f > 0):
            raise ValueError(f"LoopTiming.costmap_update_frequency must be > 0 Hz, got {f!r}")
        for name in ("scan_delay", "command_delay", "start_delay"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not (math.isfinite(value) and value >= 0):
                raise ValueError(f"LoopTiming.{name} must be a time >= 0 (s), got {value!r}")

    @classmethod
    def ideal(cls) -> LoopTiming:
        """The lockstep loop: costmap from the same step's scan right before each cycle, commands at once."""
        return cls(control_phase=0.0, costmap_phase=0.0, costmap_update_frequency=5.0, scan_delay=0.0, command_delay=0.0,
                   start_delay=0.0)

    @classmethod
    def of_ros_path(cls, path: str, planner_rate: float = 5.0, planner: str = "dwa") -> LoopTiming:
        """The measured timing of a ROS path: ``"move_base"`` (the defaults) or ``"harness"``.

        The harness's control timer starts with its node, so its phase against the scenario clock
        is arbitrary; the bridge publishes the costmap it computed from the scan of the same step
        at every 0.2 s mark (at the control rate). Its first commands come with the plugin's first
        cycle after the start, except with ``DWAPlannerROS`` (every planner but ``sac`` and
        ``hybrid``, which run as ``HybridPlannerROS``): 0.6 s after the start (see
        :data:`HARNESS_START_DELAY`).
        """
        if path == "move_base":
            return cls()
        if path == "harness":
            return cls(control_phase=RANDOM, costmap_phase=0.0, costmap_update_frequency=planner_rate,
                       scan_delay=0.0, command_delay=0.0, start_delay=HARNESS_START_DELAY.get(planner, 0.6))
        raise ValueError(f"no measured timing for ROS path {path!r}; known: {ROS_PATHS}")


@dataclass(frozen=True)
class ResolvedTiming:
    """A run's timing in physics steps.

    Attributes:
        control_every: steps between control cycles.
        control_phase: step of the first cycle after t = 0's (0 <= phase < control_every).
        costmap_every: steps between costmap updates.
        costmap_phase: step offset of the costmap updates (0 <= phase < costmap_every).
        scan_delay: steps a scan needs before a costmap update can use it.
        command_delay: steps from a cycle to the step its command acts in.
        start_delay: steps before the first control cycle may run (besides the goal's).
    """

    control_every: int
    control_phase: int
    costmap_every: int
    costmap_phase: int
    scan_delay: int
    command_delay: int
    start_delay: int = 0

    def control_due(self, step: int, cycle_at_goal: bool) -> bool:
        """A control cycle runs in this step."""
        if step == 0 and cycle_at_goal:
            return True
        return step >= self.start_delay and (step - self.control_phase) % self.control_every == 0

    def costmap_due(self, step: int) -> bool:
        """The costmaps are updated in this step (always at step 0)."""
        return step == 0 or (step - self.costmap_phase) % self.costmap_every == 0


def _steps(seconds: float, dt: float) -> int:
    return round(seconds / dt)


def resolve(timing: LoopTiming, physics_rate: float, planner_rate: float, seed: int) -> ResolvedTiming:
    """Step counts of ``timing`` for one run; a ``"random"`` phase is drawn from ``seed``.

    Raises:
        ValueError: the costmap update frequency does not divide the physics rate, or a phase is
            not less than its period.
    """
    from nav_sim.simulation import steps_per

    dt = 1.0 / physics_rate
    control_every = steps_per(physics_rate, planner_rate, "planner")
    costmap_every = steps_per(physics_rate, timing.costmap_update_frequency, "costmap update")
    rng = np.random.default_rng([int(seed), 0x71])  # its own stream: the run's other draws are untouched
    draws = rng.integers(0, 1 << 30, size=2)

    def phase(value: float | str, every: int, name: str, draw: int) -> int:
        if value == RANDOM:
            return int(draw % every)
        steps = _steps(float(value), dt)
        if steps >= every:
            raise ValueError(f"LoopTiming.{name} {value} s must be less than one period ({every * dt:.3f} s)")
        return steps

    return ResolvedTiming(
        control_every=control_every,
        control_phase=phase(timing.control_phase, control_every, "control_phase", int(draws[0])),
        costmap_every=costmap_every,
        costmap_phase=phase(timing.costmap_phase, costmap_every, "costmap_phase", int(draws[1])),
        scan_delay=_steps(timing.scan_delay, dt),
        command_delay=_steps(timing.command_delay, dt),
        start_delay=_steps(timing.start_delay, dt),
    )
