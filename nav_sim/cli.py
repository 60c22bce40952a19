"""Command line: run scenarios or BARN with a planner, write tables and plots.

Examples::

    python -m nav_sim run --scenario C3 --planner pure_pursuit --seeds 10 --out results/
    python -m nav_sim baseline --out results/baseline
    python -m nav_sim barn --planner pure_pursuit --worlds 0-299 --out results/barn
    python -m nav_sim export-map --scenario C1 --out maps/
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from nav_sim.barn import NUM_WORLDS, barn_world
from nav_sim.batch import BatchRunner, Job
from nav_sim.map_io import save_map_yaml
from nav_sim.metrics import aggregate, run_metrics
from nav_sim.planners.dwa_adapter import PlannerUnavailable
from nav_sim.planners.registry import available_planners, make_planner
from nav_sim.plots import plot_timeseries, plot_trajectories
from nav_sim.report import markdown_table, write_summary
from nav_sim.scenario import BUILT_IN, load_scenario
from nav_sim.simulation import RunResult

#: Runs per scenario in the paper: 10 for C1-C3, 3 for C4.
PAPER_SEEDS = {"C1": 10, "C2": 10, "C3": 10, "C4": 3}


def _parse_params(items: Sequence[str]) -> dict[str, Any]:
    params: dict[str, Any] = {}
    for item in items:
        if "=" not in item:
            raise SystemExit(f"error: --planner-param needs key=value, got '{item}'")
        key, value = item.split("=", 1)
        try:
            params[key] = json.loads(value)
        except json.JSONDecodeError:
            params[key] = value
    return params


def _positive_int(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {value}")
    return value


def _parse_worlds(text: str) -> list[int]:
    worlds: list[int] = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-", 1)
            worlds.extend(range(int(a), int(b) + 1))
        elif part:
            worlds.append(int(part))
    bad = [w for w in worlds if not 0 <= w < NUM_WORLDS]
    if bad:
        raise SystemExit(f"error: BARN worlds must lie in 0..{NUM_WORLDS - 1}, got {bad[:5]}")
    return worlds


def _check_planners(planners: Sequence[str], params: dict[str, Any]) -> None:
    for spec in planners:
        try:
            make_planner(spec, params)
        except (PlannerUnavailable, ValueError, TypeError) as exc:
            raise SystemExit(f"error: {exc}") from None


def _finish(results: list[RunResult], out: Path, plots: bool, worlds: dict[str, Any]) -> int:
    rows = [run_metrics(r) for r in results]
    aggregates = aggregate(rows)
    paths = write_summary(aggregates, rows, out)
    if plots:
        for scenario in sorted({r.scenario for r in results}):
            runs = [r for r in results if r.scenario == scenario and r.trace is not None]
            if not runs or scenario not in worlds:
                continue
            plot_trajectories(worlds[scenario], runs, out / f"{scenario}_trajectories.png", title=scenario)
            by_planner = {}
            for r in runs:
                by_planner.setdefault(r.planner, r)
            plot_timeseries(list(by_planner.values()), out / f"{scenario}_timeseries.png", title=f"{scenario}, first run per planner")
    print(markdown_table(aggregates))
    failures = [r for r in results if r.outcome == "failure"]
    if failures:
        print(f"{len(failures)} of {len(results)} runs failed:")
        for r in failures:
            print(f"  {r.scenario} {r.planner} seed {r.seed}: {r.message}")
    print(f"results written to {paths['markdown'].parent}")
    return 0


def cmd_run(args: argparse.Namespace) -> int:
    """Run scenarios x planners x seeds."""
    params = _parse_params(args.planner_param)
    _check_planners(args.planner, params)
    overrides: dict[str, Any] = {"replan_period": args.replan_period} if args.replan_period else {}
    if args.planner_rate:
        overrides["planner_rate"] = args.planner_rate
    if args.physics_rate:
        overrides["physics_rate"] = args.physics_rate
    worlds = {}
    for name in args.scenario:
        try:
            worlds[load_scenario(name).name] = load_scenario(name).world
        except ValueError as exc:
            raise SystemExit(f"error: {exc}") from None
    jobs = [
        Job(s, p, args.seed_offset + k, params, overrides)
        for s in args.scenario
        for p in args.planner
        for k in range(args.seeds)
    ]
    results = BatchRunner(args.workers).run_all(jobs, progress=not args.quiet)
    return _finish(results, Path(args.out), not args.no_plots, worlds)


def cmd_baseline(args: argparse.Namespace) -> int:
    """The paper's C1-C4 with the built-in pure-pursuit baseline (10, 10, 10, 3 runs)."""
    jobs = []
    worlds = {}
    for name in BUILT_IN:
        scenario = load_scenario(name)
        worlds[scenario.name] = scenario.world
        count = args.seeds if args.seeds else PAPER_SEEDS[name]
        jobs += [Job(name, args.planner, k) for k in range(count)]
    _check_planners([args.planner], {})
    results = BatchRunner().run_all(jobs, progress=not args.quiet, description="C1-C4")
    return _finish(results, Path(args.out), True, worlds)


def cmd_barn(args: argparse.Namespace) -> int:
    """BARN worlds x trials with one or more planners."""
    params = _parse_params(args.planner_param)
    _check_planners(args.planner, params)
    worlds = _parse_worlds(args.worlds)
    overrides = {"known_map": True, "replan_period": None} if args.known_map else {}
    jobs = [Job(f"barn:{w}", p, t, params, overrides) for p in args.planner for w in worlds for t in range(args.trials)]
    results = BatchRunner(args.workers).run_all(jobs, progress=not args.quiet, description="BARN")
    for r in results:
        r.scenario = "BARN"
    plot_worlds = {"BARN": barn_world(worlds[0])} if len(worlds) == 1 else {}
    return _finish(results, Path(args.out), not args.no_plots and bool(plot_worlds), plot_worlds)


def cmd_export_map(args: argparse.Namespace) -> int:
    """Write a scenario's world (or a BARN world) as a map_server YAML + PGM."""
    if args.scenario.startswith("barn:"):
        grid, name = barn_world(int(args.scenario.split(":", 1)[1])), args.scenario.replace(":", "_")
    else:
        scenario = load_scenario(args.scenario)
        grid, name = scenario.world, scenario.name
    path = save_map_yaml(grid, Path(args.out) / f"{name}.yaml")
    print(path)
    return 0


def cmd_list(args: argparse.Namespace) -> int:
    """List scenarios and planners."""
    for name in BUILT_IN:
        s = load_scenario(name)
        print(f"{s.name}: {s.description}")
    print(f"BARN: barn:<0..{NUM_WORLDS - 1}>")
    print("planners: " + ", ".join(available_planners()) + ", or module:attribute")
    return 0


def build_parser() -> argparse.ArgumentParser:
    """Argument parser of ``nav_sim``."""
    parser = argparse.ArgumentParser(prog="nav_sim", description="2-D navigation simulator for local planners")
    sub = parser.add_subparsers(dest="command", required=True)

    run = sub.add_parser("run", help="run scenarios with planners for N seeds")
    run.add_argument("--scenario", action="append", required=True, help="C1..C4 or a scenario file (repeatable)")
    run.add_argument("--planner", action="append", required=True, help="planner name or module:attribute (repeatable)")
    run.add_argument("--planner-param", action="append", default=[], help="key=value passed to the planner")
    run.add_argument("--seeds", type=int, default=10, help="runs per scenario and planner")
    run.add_argument("--seed-offset", type=int, default=0, help="first seed")
    run.add_argument("--replan-period", type=float, default=None, help="replan the global path every so many s")
    run.add_argument("--planner-rate", type=float, default=None, help="planner cycles per second (default 5)")
    run.add_argument("--physics-rate", type=float, default=None, help="physics steps per second (default 50)")
    run.add_argument("--workers", type=_positive_int, default=1, help="worker processes (default 1)")
    run.add_argument("--out", required=True, help="output folder")
    run.add_argument("--no-plots", action="store_true")
    run.add_argument("--quiet", action="store_true", help="no progress bar")
    run.set_defaults(func=cmd_run)

    base = sub.add_parser("baseline", help="C1-C4 table and plots for the pure-pursuit baseline")
    base.add_argument("--out", required=True)
    base.add_argument("--planner", default="pure_pursuit")
    base.add_argument("--seeds", type=int, default=0, help="runs per scenario (default: the paper's 10/10/10/3)")
    base.add_argument("--quiet", action="store_true")
    base.set_defaults(func=cmd_baseline)

    barn = sub.add_parser("barn", help="BARN benchmark worlds")
    barn.add_argument("--planner", action="append", required=True)
    barn.add_argument("--planner-param", action="append", default=[])
    barn.add_argument("--worlds", default=f"0-{NUM_WORLDS - 1}", help="e.g. 0-299 or 3,7,10-20")
    barn.add_argument("--trials", type=int, default=1)
    barn.add_argument(
        "--known-map", action="store_true",
        help="give the robot the world's map (the challenge does not: by default the costmaps learn from the laser)",
    )
    barn.add_argument("--workers", type=_positive_int, default=1, help="worker processes (default 1)")
    barn.add_argument("--out", required=True)
    barn.add_argument("--no-plots", action="store_true")
    barn.add_argument("--quiet", action="store_true")
    barn.set_defaults(func=cmd_barn)

    exp = sub.add_parser("export-map", help="write a world as map_server YAML + PGM")
    exp.add_argument("--scenario", required=True, help="C1..C4, a scenario file or barn:<i>")
    exp.add_argument("--out", required=True)
    exp.set_defaults(func=cmd_export_map)

    lst = sub.add_parser("list", help="list scenarios and planners")
    lst.set_defaults(func=cmd_list)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point."""
    args = build_parser().parse_args(argv)
    return int(args.func(args))


if __name__ == "__main__":
    sys.exit(main())
