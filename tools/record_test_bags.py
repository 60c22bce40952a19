#!/usr/bin/env python3
"""Re-record the playback bags of the bag rostests (test/bags/) from the simulator.

Each bag is a short window of one in-process simulator run (deterministic per seed) driven by
the hybrid planner: the sensor and costmap streams the planner is fed with, under the ROS
bridge's topic names (nav_sim.playback_bag), from a few seconds before an obstacle first lies
on the plan ahead of the robot until a few seconds after the simulated hybrid handed back to
DWA. Beside each bag, ``<name>.json`` holds what the rostests compare the playback with: the
window, when the obstacle came to lie on the plan ahead for three cycles in a row (an oracle on
the plan and the costmap, independent of the planner's clearance detector), and every cycle of the simulated hybrid in
the window (who drove and why). Times in it are ROS times of the bag.

    source tools/env.sh
    python tools/record_test_bags.py                 # all bags into test/bags/
    python tools/record_test_bags.py --only c2 --out /tmp/bags

A bag larger than ``--max-bytes`` (default 2 MB) is an error: shorten its window or raise
``odom_every`` in BAGS.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from hlp_common.costs import INSCRIBED_INFLATED_OBSTACLE, NO_INFORMATION
from nav_sim.batch import BatchRunner, Job
from nav_sim.planners.registry import make_planner
from nav_sim.playback_bag import replay, run_for_playback, write_playback_bag

TIME_OFFSET = 1000.0
"""ROS time (s) of simulated time 0 in every bag."""

FILTER_WINDOW = 3
"""The hybrid's default filter_window: the obstacle counts as on the plan from the first cycle of
as many obstructed cycles in a row (in BARN a replan clears a plan blocked for a cycle or two)."""

LOOKAHEAD = 3.0
"""Arc length of plan (m) ahead of the robot the oracle checks: the hybrid's default waypoints
(8, spaced a 6 x 6 m window's radius / 8) reach as far."""


@dataclass
class BagSpec:
    """One playback bag: the run it is cut from and how.

    Attributes:
        name: file stem under the output folder.
        scenario: nav_sim scenario (C1..C4, barn:<i>).
        seed: run seed.
        what: the obstacle the bag is about, in words (for the JSON and the tests' messages).
        driver: the nav_sim planner that drives the recorded run (the bag is played open loop,
            so any driver whose run passes the obstacle will do).
        lead: seconds kept before an obstacle first lies on the plan ahead (for a cycle or longer).
        tail: seconds kept after the simulated hybrid's return to DWA.
        odom_every: odometry and tf at every so many physics steps.
        time_limit: the recorded run is cut at this simulated time (s); it must pass the obstacle before.
        planner_params: parameters of the nav_sim hybrid planner.
    """

    name: str
    scenario: str
    seed: int
    what: str
    driver: str = "hybrid"
    lead: float = 3.0
    tail: float = 2.0
    odom_every: int = 1
    time_limit: float = 30.0
    planner_params: dict[str, Any] = field(default_factory=dict)


BAGS = [
    BagSpec("c2_obstacle", "C2", 0, "the cut-out placed on the path", driver="dwa"),
    BagSpec("c3_pedestrian", "C3", 0, "the pedestrian walking at the robot"),
    BagSpec("barn_world", "barn:0", 0, "an obstacle of the BARN world first seen on the path"),
    # The real move_base builds its costmaps once the bag's tf arrives and takes the goal after: a long lead-in.
    BagSpec("c3_move_base", "C3", 0, "the pedestrian walking at the robot", lead=8.0),
]


def plan_obstructed(costs: np.ndarray, resolution: float, origin: tuple[float, float], plan: np.ndarray,
                    pose: tuple[float, float]) -> bool:
    """True when a cell of cost >= inscribed (unknown excluded) lies on the plan within LOOKAHEAD
    of arc length ahead of its point nearest the robot (the plan sampled every half cell)."""
    xy = np.asarray(plan, dtype=np.float64)[:, :2]
    k = int(np.argmin(np.hypot(xy[:, 0] - pose[0], xy[:, 1] - pose[1])))
    ahead = xy[k:]
    if len(ahead) < 2:
        return False
    seg = np.hypot(*np.diff(ahead, axis=0).T)
    arc = np.concatenate([[0.0], np.cumsum(seg)])
    s = np.arange(0.0, min(arc[-1], LOOKAHEAD), resolution / 2)
    px, py = np.interp(s, arc, ahead[:, 0]), np.interp(s, arc, ahead[:, 1])
    mx = np.floor((px - origin[0]) / resolution).astype(int)
    my = np.floor((py - origin[1]) / resolution).astype(int)
    h, w = costs.shape
    on = (mx >= 0) & (my >= 0) & (mx < w) & (my < h)
    c = costs[my[on], mx[on]]
    return bool(np.any((c >= INSCRIBED_INFLATED_OBSTACLE) & (c != NO_INFORMATION)))


def first_lasting(obstructed: list[bool], cycles: int) -> int | None:
    """Index of the first cycle (after the first) that starts ``cycles`` obstructed cycles in a row."""
    return next((i for i in range(1, len(obstructed) - cycles + 1) if all(obstructed[i : i + cycles])), None)


def record(spec: BagSpec, out: Path, max_bytes: int, compression: str) -> dict[str, Any]:
    """Run the spec's episode, cut its window, write the bag and its JSON.

    The reference is the nav_sim hybrid planner (the bound core) replayed open loop on the
    window's recorded cycles from a fresh start, as the playback feeds the plugin.
    """
    runner = BatchRunner()
    result, sim = run_for_playback(Job(spec.scenario, spec.driver, spec.seed, dict(spec.planner_params),
                                                {"time_limit": spec.time_limit}))
    inputs = sim.inputs
    times = np.array([inp.time for inp in inputs])
    obstructed = [plan_obstructed(inp.costmap.costs, inp.costmap.resolution, (inp.costmap.origin_x, inp.costmap.origin_y),
                                  inp.plan, inp.pose[:2]) for inp in inputs]
    first_seen = next((i for i, o in enumerate(obstructed) if o and i > 0), None)
    first_obs = first_lasting(obstructed, FILTER_WINDOW)
    if first_seen is None or first_obs is None:
        raise SystemExit(f"{spec.name}: no obstacle lay on the plan ahead for {FILTER_WINDOW} cycles in "
                         f"{spec.scenario} seed {spec.seed}")
    start = max(0.0, float(times[first_seen]) - spec.lead)
    k0 = int(np.searchsorted(times, start - 1e-9))
    hybrid = make_planner("hybrid", runner.planner_params(Job(spec.scenario, "hybrid", spec.seed, dict(spec.planner_params))))
    outputs = replay(hybrid, inputs[k0:])
    modes = [str(o.info.get("mode", "")) for o in outputs]
    reasons = [str(o.info.get("reason", "")) for o in outputs]
    first_sac = next((i for i, r in enumerate(reasons) if r in ("path_blocked", "sac_fallback")), None)
    if first_sac is None:
        raise SystemExit(f"{spec.name}: the replayed hybrid never let SAC drive after t={start:.2f} s")
    if k0 + first_sac < first_obs:
        raise SystemExit(f"{spec.name}: the replayed hybrid let SAC drive at {times[k0 + first_sac]:.2f} s, "
                         f"before the obstacle lay on the plan ({times[first_obs]:.2f} s)")
    back = next((i for i in range(first_sac, len(reasons)) if reasons[i] == "path_clear"), None)
    if back is None:
        raise SystemExit(f"{spec.name}: the replayed hybrid never handed back to DWA after t={times[k0 + first_sac]:.2f} s")
    end = min(float(result.time), float(times[k0 + back]) + spec.tail)
    path = out / f"{spec.name}.bag"
    counts = write_playback_bag(result, sim, path, start, end, odom_every=spec.odom_every,
                                compression=compression, time_offset=TIME_OFFSET)
    size = path.stat().st_size
    if size > max_bytes:
        raise SystemExit(f"{spec.name}: {path} has {size} bytes, more than {max_bytes}; shorten its window")
    ros = lambda t: round(TIME_OFFSET + float(t), 6)
    window = [i for i in range(len(outputs)) if times[k0 + i] <= end + 1e-9]
    meta = {
        "name": spec.name,
        "scenario": spec.scenario,
        "seed": spec.seed,
        "obstacle": spec.what,
        "driver": spec.driver,
        "planner_params": spec.planner_params,
        "outcome": result.outcome,
        "outcome_time": ros(result.time),
        "window": [ros(start), ros(end)],
        "time_offset": TIME_OFFSET,
        "controller_period": float(np.median(np.diff(times))),
        "goal": [float(v) for v in sim.episode.goal],
        "obstacle_on_plan": ros(times[first_obs]),
        "reference_first_sac": ros(times[k0 + first_sac]),
        "reference_back_to_dwa": ros(times[k0 + back]),
        "plans_in_window": sum(1 for since, _ in sim.plans if start < since <= end) + 1,
        "bytes": size,
        "compression": compression,
        "messages": counts,
        "reference_cycles": [
            {"t": ros(times[k0 + i]), "mode": modes[i], "reason": reasons[i], "obstructed": obstructed[k0 + i],
             "blocked": bool(outputs[i].info.get("blocked", False)),
             "command": [round(outputs[i].v, 4), round(outputs[i].w, 4)]}
            for i in window
        ],
    }
    (out / f"{spec.name}.json").write_text(json.dumps(meta, indent=1) + "\n")
    return meta


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=REPO / "test" / "bags", help="output folder (default test/bags)")
    parser.add_argument("--only", action="append", default=[], help="record only bags whose name starts with this")
    parser.add_argument("--max-bytes", type=int, default=2_000_000, help="largest bag allowed (bytes)")
    parser.add_argument("--compression", default="bz2", choices=("none", "bz2", "lz4"))
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    specs = [s for s in BAGS if not args.only or any(s.name.startswith(p) for p in args.only)]
    if not specs:
        parser.error(f"no bag matches {args.only}; bags: {[s.name for s in BAGS]}")
    for spec in specs:
        meta = record(spec, args.out, args.max_bytes, args.compression)
        w0, w1 = meta["window"]
        print(f"{spec.name}: {spec.scenario} seed {spec.seed}, window {w0 - TIME_OFFSET:.1f}-{w1 - TIME_OFFSET:.1f} s, "
              f"{meta['bytes'] / 1e3:.0f} kB; obstacle on the plan at {meta['obstacle_on_plan'] - TIME_OFFSET:.1f} s, "
              f"SAC at {meta['reference_first_sac'] - TIME_OFFSET:.1f} s, DWA again at "
              f"{meta['reference_back_to_dwa'] - TIME_OFFSET:.1f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
