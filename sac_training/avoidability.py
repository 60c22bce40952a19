"""How often people hit a robot that could not have avoided them: a check of the training episodes' people.

Two scripted robots drive the episodes of a stream (no policy involved):

* ``still``: commands zero velocity throughout (a robot that starts moving brakes at its
  acceleration limit). Every person collision is then the person walking into the robot.
* ``careful``: follows the plan (a point ``lookahead`` m ahead on it; the synthetic episodes:
  the waypoint), turning towards it and driving at up to ``speed``, but stops while a person is within
  its stopping distance: the braking distance at its speed, plus one control period of travel,
  plus ``margin``, between its footprint (hand-over) or disc (synthetic) and the person. It also
  stops where one more control period would bring it within ``static_margin`` of a static or
  appeared obstacle, and then stands there. A person collision then means the person came at
  it faster than it could get out of the way.

The episodes' people should never hit the ``still`` robot and rarely the ``careful`` one; the
figures for the yielding people and the oblivious ones are in docs/sac.md. Run::

    python -m sac_training.avoidability --scenarios handover --robot still --episodes 60 --seed 11 \\
        --handover-oblivious-fraction 1

Prints one line of counts, last ``person_collisions: N``.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys
from dataclasses import dataclass

import numpy as np

from hlp_common.unicycle import advance_pose
from nav_sim.collision import polygon_disc_distances
from nav_sim.robot import transform_footprint
from sac_inference.env import EnvConfig, SacPlannerEnv
from sac_inference.evaluation import Purpose, reset_episode
from sac_inference.observation import goal_in_robot_frame
from sac_training.handover_env import HandoverEnv

ROBOTS = ("still", "careful")
"""The scripted robots."""


@dataclass(frozen=True)
class CarefulRobot:
    """The careful scripted robot.

    Attributes:
        speed: cruising speed (m/s), the speed the people's timing assumes.
        margin: distance (m) kept to people beyond the braking distance and one control period of travel.
        turn_gain: angular velocity (rad/s) per radian of goal bearing.
        drive_bearing: it drives only while the goal bearing is within this (rad); otherwise it turns on the spot.
        lookahead: hand-over episodes: it aims at the plan point this far (m of arc length) beyond its nearest one.
        static_margin: it stops where its footprint (disc) would come this close (m) to a static or appeared obstacle
            within one control period.
    """

    speed: float = 0.4
    margin: float = 0.3
    turn_gain: float = 1.5
    drive_bearing: float = 0.6
    lookahead: float = 0.6
    static_margin: float = 0.05


@dataclass
class AvoidabilityResult:
    """Outcome counts of a check.

    Attributes:
        episodes: episodes run.
        people: people (walkers or moving discs) drawn in them.
        oblivious: how many of those were oblivious.
        person_collisions: episodes ended by the robot touching a person.
        other_collisions: episodes ended by touching a static or appeared obstacle.
        successes: episodes that reached the goal.
    """

    episodes: int = 0
    people: int = 0
    oblivious: int = 0
    person_collisions: int = 0
    other_collisions: int = 0
    successes: int = 0


def _person_gaps(env: HandoverEnv | SacPlannerEnv) -> np.ndarray:
    """Distance (m) from the robot's footprint (hand-over) or disc (synthetic) to each person's disc."""
    if isinstance(env, HandoverEnv):
        centres, radii = env.discs()
        count = len(env.world.walkers)
        if count == 0:
            return np.zeros(0)
        s = env.state
        polygon = transform_footprint(env.robot.footprint, s.x, s.y, s.yaw)
        return polygon_disc_distances(polygon, centres[:count], radii[:count])
    movers = env.movers
    x, y = env.pose[0], env.pose[1]
    return np.hypot(movers[:, 0] - x, movers[:, 1] - y) - movers[:, 4] - env.config.scenario.robot_radius


def _pose_target_velocity(env: HandoverEnv | SacPlannerEnv, lookahead: float) -> tuple[tuple[float, float, float], tuple[float, float], float]:
    if isinstance(env, HandoverEnv):
        s = env.state
        follower = env.follower
        target = follower.point_at(min(follower.progress + lookahead, follower.length))
        return (s.x, s.y, s.yaw), (float(target[0]), float(target[1])), s.v
    return tuple(float(v) for v in env.pose), env.scenario.goal, float(env.velocity[0])


def careful_command(env: HandoverEnv | SacPlannerEnv, robot: CarefulRobot) -> tuple[float, float]:
    """(v, w) of the careful robot now."""
    config = env.config
    pose, goal, v = _pose_target_velocity(env, robot.lookahead)
    gaps = _person_gaps(env)
    stopping = v * v / (2.0 * config.limits.linear_acceleration) + abs(v) * config.control_period + robot.margin
    if len(gaps) and float(np.min(gaps)) < stopping:
        return 0.0, 0.0
    _, bearing = goal_in_robot_frame(*pose, *goal)
    w = max(-config.limits.max_angular, min(config.limits.max_angular, robot.turn_gain * bearing))
    command = (robot.speed if abs(bearing) < robot.drive_bearing else 0.0), w
    if _static_gap(env, advance_pose(*pose, *command, config.control_period)) < robot.static_margin:
        return 0.0, 0.0
    return command


def _static_gap(env: HandoverEnv | SacPlannerEnv, pose: tuple[float, float, float]) -> float:
    """Distance (m) from the robot at ``pose`` to the nearest static or appeared obstacle (inf beyond a short search)."""
    x, y, yaw = pose
    if isinstance(env, HandoverEnv):
        centres, radii = env.discs()
        count = len(env.world.walkers)
        polygon = transform_footprint(env.robot.footprint, x, y, yaw)
        contact = env.checker.nearest(polygon, x, y, centres[count:], radii[count:], 0.5)
        return math.inf if contact is None else contact.distance
    scenario = env.scenario
    res = scenario.resolution
    mx, my = math.floor(x / res), math.floor(y / res)
    height, width = scenario.clearance.shape
    if not (0 <= mx < width and 0 <= my < height):
        return math.inf
    return float(scenario.clearance[my, mx]) - env.config.scenario.robot_radius


def run(env: HandoverEnv | SacPlannerEnv, robot: str, episodes: int, seed: int, careful: CarefulRobot | None = None) -> AvoidabilityResult:
    """Drive ``episodes`` episodes of the evaluation stream ``seed`` with the scripted ``robot``."""
    if robot not in ROBOTS:
        raise ValueError(f"unknown robot {robot!r}; known: {', '.join(ROBOTS)}")
    careful = careful or CarefulRobot()
    result = AvoidabilityResult()
    limits = env.config.limits
    for index in range(episodes):
        reset_episode(env, Purpose.EVALUATION, seed, index)
        people = env.world.walkers if isinstance(env, HandoverEnv) else env.scenario.movers
        result.episodes += 1
        result.people += len(people)
        result.oblivious += sum(p.oblivious for p in people)
        while True:
            command = (0.0, 0.0) if robot == "still" else careful_command(env, careful)
            _, _, terminated, truncated, info = env.step(limits.action_from_command(np.array(command, dtype=np.float32)))
            if info["collision"]:
                gaps = _person_gaps(env)
                if len(gaps) and float(np.min(gaps)) <= 1e-9:
                    result.person_collisions += 1
                else:
                    result.other_collisions += 1
            result.successes += int(info["is_success"])
            if terminated or truncated:
                break
    return result


def build_env(args: argparse.Namespace) -> HandoverEnv | SacPlannerEnv:
    """The environment the command line asks for, at difficulty 1."""
    config = EnvConfig()
    if args.scenarios == "handover":
        config = dataclasses.replace(config, handover_oblivious_fraction=args.handover_oblivious_fraction)
        env = HandoverEnv(config)
        if args.no_yield:
            env.params = dataclasses.replace(env.params, yield_gap=-1.0)
        return env
    scenario = dataclasses.replace(
        config.scenario,
        moving_obstacles_max=args.moving_obstacles,
        moving_speed_min=args.moving_speed_min,
        moving_speed_max=args.moving_speed_max,
        moving_oblivious_fraction=args.moving_oblivious_fraction,
        moving_yield_gap=-1.0 if args.no_yield else config.scenario.moving_yield_gap,
    )
    return SacPlannerEnv(dataclasses.replace(config, scenario=scenario))


def main(argv: list[str] | None = None) -> int:
    """Parse the arguments, run the check, print the counts; returns the exit status."""
    parser = argparse.ArgumentParser(description="Count the people collisions of a scripted robot that stands still or stops for people.")
    parser.add_argument("--scenarios", choices=("handover", "synthetic"), default="handover", help="episode set (default handover)")
    parser.add_argument("--robot", choices=ROBOTS, default="still", help="scripted robot (default still)")
    parser.add_argument("--episodes", type=int, default=60, help="episodes of the evaluation stream (default 60)")
    parser.add_argument("--seed", type=int, default=11, help="evaluation stream seed (default 11)")
    parser.add_argument("--handover-oblivious-fraction", type=float, default=0.0, help="hand-over: share of oblivious walkers (default 0)")
    parser.add_argument("--moving-obstacles", type=int, default=3, help="synthetic: up to this many moving discs (default 3)")
    parser.add_argument("--moving-speed-min", type=float, default=0.5, help="synthetic: slowest disc, m/s (default 0.5)")
    parser.add_argument("--moving-speed-max", type=float, default=1.6, help="synthetic: fastest disc, m/s (default 1.6)")
    parser.add_argument("--moving-oblivious-fraction", type=float, default=0.0, help="synthetic: share of oblivious discs (default 0)")
    parser.add_argument("--no-yield", action="store_true", help="no person yields: every one walks its timetable (the old behaviour)")
    args = parser.parse_args(argv)
    if args.episodes < 1 or args.seed < 0:
        parser.error("--episodes must be >= 1 and --seed >= 0")
    for name in ("handover_oblivious_fraction", "moving_oblivious_fraction"):
        if not 0.0 <= getattr(args, name) <= 1.0:
            parser.error(f"--{name.replace('_', '-')} must be in [0, 1], got {getattr(args, name)}")
    result = run(build_env(args), args.robot, args.episodes, args.seed)
    print(
        f"scenarios: {args.scenarios} robot: {args.robot} episodes: {result.episodes} people: {result.people} "
        f"oblivious: {result.oblivious} other_collisions: {result.other_collisions} successes: {result.successes}"
    )
    print(f"person_collisions: {result.person_collisions}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
