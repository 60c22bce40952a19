"""Command line: run scenarios or BARN with planners, write tables and figures.

Examples::

    python -m nav_sim evaluate --out results/evaluation       # the paper's table: C1-C4 x dwa, sac, hybrid
    python -m nav_sim run --scenario C3 --planner pure_pursuit --seeds 10 --out results/c3
    python -m nav_sim run --scenario C1 --planner dwa --grid sim_time=1.2,1.7 --ray auto --out results/grid
    python -m nav_sim baseline --out results/baseline
    python -m nav_sim barn --planner dwa --worlds 0-299 --people 2 --with-static --out results/barn
    python -m nav_sim export-map --scenario C1 --out maps/
    python -m nav_sim agree --ros harness --scenario C1 --planner dwa --seeds 10 --out results/agree
    python -m nav_sim agree --ros harness --lock-step --scenario C2 --planner hybrid --seeds 10 --out results/agree_ls
    python -m nav_sim export-bag --scenario C3 --planner dwa --seed 0 --out c3_dwa.bag

Batch commands run on local worker processes (``--workers``, default one per core), in this
process (``--backend serial``) or on a Ray cluster (``--ray ADDRESS``); a run that hangs past
``--run-timeout`` or whose worker dies is recorded as failed and the batch goes on.
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from nav_sim.barn import NUM_WORLDS, barn_scenario, barn_variant, barn_world, parse_barn_scenario
from nav_sim.barn_report import write_barn_report
from nav_sim.batch import Job
from nav_sim.map_io import save_map_yaml
from nav_sim.metrics import aggregate, run_metrics
from nav_sim.paper_table import PAPER_PLANNERS
from nav_sim.planners.dwa_adapter import PlannerUnavailable
from nav_sim.planners.registry import available_planners, make_planner
from nav_sim.plots import plot_scenario_figures
from nav_sim.report import markdown_table, write_summary
from nav_sim.scenario import BUILT_IN, load_scenario
from nav_sim.simulation import RunResult
from nav_sim.sweep import BACKENDS, DEFAULT_RUN_TIMEOUT, RayUnavailable, SweepProgress, make_backend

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


def _planner_problem(spec: str, params: dict[str, Any]) -> str | None:
    """Why ``spec`` cannot be created, or None when it can."""
    try:
        make_planner(spec, params)
    except (PlannerUnavailable, ValueError, TypeError) as exc:
        return str(exc)
    return None


def _check_planners(planners: Sequence[str], params: dict[str, Any], skip_unavailable: bool = False) -> list[str]:
    """The planners that can run. An unavailable one stops the command, or with
    ``skip_unavailable`` is reported on stderr and left out (none left stops it too)."""
    usable = []
    for spec in planners:
        problem = _planner_problem(spec, params)
        if problem is None:
            usable.append(spec)
        elif skip_unavailable:
            print(f"skipping planner '{spec}': {problem}", file=sys.stderr)
        else:
            raise SystemExit(f"error: {problem}")
    if not usable:
        raise SystemExit("error: none of the planners " + ", ".join(planners) + " is available")
    return usable


def _parse_grid(items: Sequence[str]) -> list[dict[str, Any]]:
    """``key=v1,v2`` items -> the cartesian product as parameter dicts ([{}] without items)."""
    axes = []
    for item in items:
        if "=" not in item:
            raise SystemExit(f"error: --grid needs key=v1,v2,..., got '{item}'")
        key, values = item.split("=", 1)
        parsed = []
        for text in values.split(","):
            try:
                parsed.append(json.loads(text))
            except json.JSONDecodeError:
                parsed.append(text)
        axes.append([(key, v) for v in parsed])
    return [dict(combo) for combo in itertools.product(*axes)] if axes else [{}]


def _run_jobs(args: argparse.Namespace, jobs: list[Job], description: str) -> tuple[list[RunResult], float]:
    """Run the jobs on the backend the arguments name; returns the results and the wall time."""
    try:
        backend = make_backend(args.backend, args.workers, args.run_timeout or None, args.ray)
    except ValueError as exc:
        raise SystemExit(f"error: {exc}") from None
    start = time.monotonic()
    try:
        results = backend.run(jobs, SweepProgress(enabled=not args.quiet, description=description))
    except RayUnavailable as exc:
        raise SystemExit(f"error: {exc}") from None
    return results, time.monotonic() - start


def _finish(
    results: list[RunResult], out: Path, plots: bool, worlds: dict[str, Any], extra: dict[str, Any] | None = None
) -> int:
    rows = [run_metrics(r) for r in results]
    aggregates = aggregate(rows)
    paths = write_summary(aggregates, rows, out, extra)
    if plots:
        for scenario in sorted({r.scenario for r in results}):
            runs = [r for r in results if r.scenario == scenario and r.trace is not None]
            if runs and scenario in worlds:
                plot_scenario_figures(worlds[scenario], runs, out, scenario)
    print(markdown_table(aggregates))
    failures = [r for r in results if r.outcome == "failure"]
    if failures:
        print(f"{len(failures)} of {len(results)} runs failed:")
        for r in failures:
            print(f"  {r.scenario} {r.planner} seed {r.seed}: {r.message}")
    print(f"results written to {paths['markdown'].parent}")
    return 0


def _scenario_worlds(names: Sequence[str]) -> dict[str, Any]:
    worlds = {}
    for name in names:
        try:
            scenario = load_scenario(name)
        except ValueError as exc:
            raise SystemExit(f"error: {exc}") from None
        worlds[scenario.name] = scenario.world
    return worlds


def _overrides(args: argparse.Namespace) -> dict[str, Any]:
    overrides: dict[str, Any] = {"replan_period": args.replan_period} if args.replan_period else {}
    if args.planner_rate:
        overrides["planner_rate"] = args.planner_rate
    if args.physics_rate:
        overrides["physics_rate"] = args.physics_rate
    return overrides


def _scenario_jobs(args: argparse.Namespace, scenarios: Sequence[str], planners: Sequence[str]) -> list[Job]:
    params = _parse_params(args.planner_param)
    overrides = _overrides(args)
    return [
        Job(s, p, args.seed_offset + k, {**params, **grid}, overrides)
        for s in scenarios
        for p in planners
        for grid in _parse_grid(args.grid)
        for k in range(args.seeds)
    ]


def cmd_run(args: argparse.Namespace) -> int:
    """Run scenarios x planners x seeds (x parameter grid)."""
    planners = _check_planners(args.planner, _parse_params(args.planner_param), args.skip_unavailable)
    worlds = _scenario_worlds(args.scenario)
    jobs = _scenario_jobs(args, args.scenario, planners)
    results, elapsed = _run_jobs(args, jobs, "runs")
    print(f"{len(jobs)} runs in {elapsed:.1f} s wall time")
    return _finish(results, Path(args.out), not args.no_plots, worlds, {"wall_time_s": elapsed})


def cmd_evaluate(args: argparse.Namespace) -> int:
    """The paper's experiment: C1-C4 x planners (default dwa, sac, hybrid) x seeds, its table with
    the paper's numbers beside ours, the hybrid relative to SAC and DWA, and the figures.
    Planners that are not available are reported and skipped."""
    requested = args.planner or list(PAPER_PLANNERS)
    planners = _check_planners(requested, _parse_params(args.planner_param), skip_unavailable=True)
    scenarios = args.scenario or list(BUILT_IN)
    worlds = _scenario_worlds(scenarios)
    jobs = _scenario_jobs(args, scenarios, planners)
    results, elapsed = _run_jobs(args, jobs, "C1-C4" if list(scenarios) == list(BUILT_IN) else "runs")
    print(
        f"{len(jobs)} runs ({len(scenarios)} scenarios x {len(planners)} planners x {args.seeds} seeds) "
        f"in {elapsed:.1f} s wall time"
    )
    skipped = [p for p in requested if p not in planners]
    extra = {"wall_time_s": elapsed, "planners_requested": requested, "planners_skipped": skipped}
    code = _finish(results, Path(args.out), not args.no_plots, worlds, extra)
    if skipped:
        print("skipped (not available): " + ", ".join(skipped), file=sys.stderr)
    return code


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
    results, _ = _run_jobs(args, jobs, "C1-C4")
    return _finish(results, Path(args.out), True, worlds)


def cmd_barn(args: argparse.Namespace) -> int:
    """BARN worlds x trials with one or more planners, optionally with people walking through."""
    params = _parse_params(args.planner_param)
    planners = _check_planners(args.planner, params, args.skip_unavailable)
    worlds = _parse_worlds(args.worlds)
    if args.people < 0:
        raise SystemExit(f"error: --people must be >= 0, got {args.people}")
    overrides = {"known_map": True, "replan_period": None} if args.known_map else {}
    variants = [args.people] if args.people == 0 or not args.with_static else [0, args.people]
    if args.report_every < 0:
        raise SystemExit(f"error: --report-every must be >= 0, got {args.report_every}")
    chunk = args.report_every or len(worlds)
    out = Path(args.out)
    jobs: list[Job] = []
    results: list[RunResult] = []
    elapsed = 0.0
    for first in range(0, len(worlds), chunk):
        part = worlds[first:first + chunk]
        chunk_jobs = [
            Job(barn_scenario(w, people), p, t, params, overrides)
            for people in variants
            for p in planners
            for w in part
            for t in range(args.trials)
        ]
        chunk_results, chunk_elapsed = _run_jobs(args, chunk_jobs, "BARN")
        for job, r in zip(chunk_jobs, chunk_results, strict=True):
            _, people = parse_barn_scenario(job.scenario)
            r.scenario = barn_variant(people)
        jobs += chunk_jobs
        results += chunk_results
        elapsed += chunk_elapsed
        paths = write_barn_report(results, out)
        if first + chunk < len(worlds):
            print(f"BARN: {first + len(part)} of {len(worlds)} worlds done ({elapsed:.0f} s); "
                  f"report so far in {paths['markdown']}", flush=True)
    print(paths["markdown"].read_text())
    print(f"{len(jobs)} runs in {elapsed:.1f} s wall time")
    plot_worlds = {}
    if len(worlds) == 1:
        plot_worlds = {name: barn_world(worlds[0]) for name in {r.scenario for r in results}}
    return _finish(results, out, not args.no_plots and bool(plot_worlds), plot_worlds, {"wall_time_s": elapsed})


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


def cmd_agree(args: argparse.Namespace) -> int:
    """In-process runs against the same runs through ROS; exit status 1 when a scenario disagrees."""
    from nav_sim.agreement import AgreementCriteria, agreement_markdown, check, recorded_ros_runs
    from nav_sim.loop_timing import LoopTiming
    from nav_sim.ros_runs import PLUGINS, RosRunConfig, run_ros

    if args.lock_step:
        return _agree_lock_step(args)
    params = _parse_params(args.planner_param)
    _check_planners([args.planner], params)
    plugin = args.plugin or PLUGINS.get(args.planner)
    if plugin is None:
        raise SystemExit(f"error: no move_base plugin known for planner '{args.planner}': give --plugin")
    config = RosRunConfig(path=args.ros, plugin=plugin, planner=args.planner, real_time_factor=args.rtf,
                          log_dir=Path(args.out) / "logs")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    executive = "move_base" if args.ros == "move_base" else "controller"
    seeds = list(range(args.seed_offset, args.seed_offset + args.seeds))

    def show(side: str, scenario: str, seed: int, row: dict[str, Any]) -> None:
        if not args.quiet:
            detail = row.get("detail", "")
            print(f"{scenario} seed {seed} {side}: {row.get('outcome')} t={row.get('time', float('nan')):.2f} "
                  f"d={row.get('distance', float('nan')):.2f} {detail}", flush=True)

    import signal

    def stop(signum: int, _frame: Any) -> None:
        raise SystemExit(f"stopped by signal {signum}")  # unwinds the runs, which stop their processes

    signal.signal(signal.SIGTERM, stop)
    criteria = AgreementCriteria(args.success_points, args.relative)
    timing = LoopTiming.ideal() if args.timing == "ideal" else None
    ros_run = lambda s, k: run_ros(s, k, config, params, args.time_limit)
    if args.ros_results:
        ros_run = recorded_ros_runs(Path(args.ros_results))
    results = check(args.scenario, seeds, args.planner, ros_run, executive, params, criteria, show,
                    args.time_limit, timing)
    table = agreement_markdown(results, args.ros, args.planner)
    (out / "agreement.md").write_text(table + "\n")
    (out / "agreement.json").write_text(json.dumps(results, indent=1, default=float))
    print(table)
    return 0 if all(r["agree"] for r in results.values()) else 1

def _agree_lock_step(args: argparse.Namespace) -> int:
    """``agree --lock-step``: the lock-step bridge + local_planner_harness against the in-process
    controller loop with the lockstep timing; the table also counts the identical runs."""
    import math
    import signal
    import subprocess

    from nav_sim.agreement import AgreementCriteria, agreement_markdown, check, identical, lock_step_sides
    from nav_sim.ros_batch import ROS_PLANNERS, hybrid_params_of

    refused = [name for name, given in (("--ros move_base", args.ros != "harness"), ("--plugin", args.plugin),
                                        ("--ros-results", args.ros_results),
                                        ("--timing", args.timing != "measured")) if given]
    if refused:
        raise SystemExit(f"error: --lock-step runs the harness with the scenario's planner setup and the lockstep "
                         f"timing; it takes no {', '.join(refused)}")
    if args.planner not in ROS_PLANNERS:
        raise SystemExit(f"error: --lock-step runs the planners {', '.join(ROS_PLANNERS)}, got '{args.planner}'")
    try:
        hybrid_params = hybrid_params_of(args.planner, _parse_params(args.planner_param))
    except (ValueError, PlannerUnavailable) as exc:
        raise SystemExit(f"error: --planner-param with --lock-step: {exc}") from None
    if args.time_limit is not None and not (math.isfinite(args.time_limit) and args.time_limit > 0):
        raise SystemExit(f"error: --time-limit must be > 0, got {args.time_limit}")
    found = subprocess.run(["rospack", "find", "hybrid_local_planner"], capture_output=True, text=True, check=False)
    if found.returncode != 0:
        raise SystemExit("error: ROS cannot find the package hybrid_local_planner; source tools/env.sh first")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    in_process, ros_run = lock_step_sides(args.planner, out, args.time_limit, args.run_timeout, args.resume,
                                          hybrid_params)

    def stop(signum: int, _frame: Any) -> None:
        raise SystemExit(f"stopped by signal {signum}")  # unwinds the run, which stops its processes

    signal.signal(signal.SIGTERM, stop)
    seeds = list(range(args.seed_offset, args.seed_offset + args.seeds))
    pending: dict[tuple[str, int], dict[str, Any]] = {}

    def show(side: str, scenario: str, seed: int, row: dict[str, Any]) -> None:
        if side == "in_process":
            pending[(scenario, seed)] = row
        elif not args.quiet:
            a = pending.pop((scenario, seed), {})
            same = "identical" if identical(a, row) else "DIFFERENT"
            print(f"{scenario} {args.planner} seed {seed}: in-process {a.get('outcome')} t={a.get('time', math.nan):.2f} "
                  f"d={a.get('distance', math.nan):.3f} / ROS {row.get('outcome')} t={row.get('time', math.nan):.2f} "
                  f"d={row.get('distance', math.nan):.3f}: {same} {row.get('detail', '')}", flush=True)

    criteria = AgreementCriteria(args.success_points, args.relative)
    results = check(args.scenario, seeds, args.planner, ros_run, "controller", None, criteria, show,
                    args.time_limit, None, in_process=in_process)
    table = agreement_markdown(results, "harness lock-step", args.planner, with_identical=True)
    (out / "agreement.md").write_text(table + "\n")
    (out / "agreement.json").write_text(json.dumps(results, indent=1, default=float))
    print(table)
    return 0 if all(r["agree"] for r in results.values()) else 1


def cmd_export_bag(args: argparse.Namespace) -> int:
    """Run one scenario, planner and seed and write it as a ROS 1 bag (nav_sim.bag_export)."""
    from nav_sim.bag_export import record_job_bag

    params = _parse_params(args.planner_param)
    _check_planners([args.planner], params)
    scenario = args.scenario if not args.people else barn_scenario(int(args.scenario.split(":", 1)[1]), args.people)
    result, path = record_job_bag(Job(scenario, args.planner, args.seed, params), args.out)
    print(f"{result.scenario} {result.planner} seed {result.seed}: {result.outcome} at {result.time:.2f} s -> {path}")
    return 0 if result.outcome != "failure" else 1


def cmd_list(args: argparse.Namespace) -> int:
    """List scenarios and planners."""
    for name in BUILT_IN:
        s = load_scenario(name)
        print(f"{s.name}: {s.description}")
    print(f"BARN: barn:<0..{NUM_WORLDS - 1}>")
    print("planners: " + ", ".join(available_planners()) + ", or module:attribute")
    return 0


def _add_backend_args(parser: argparse.ArgumentParser) -> None:
    group = parser.add_argument_group("where the runs go")
    group.add_argument("--backend", choices=BACKENDS, default="local", help="local worker processes (default), serial, or ray")
    group.add_argument("--workers", type=int, default=None, help="local worker processes (default: one per core); CPUs of a local Ray")
    group.add_argument(
        "--ray", "--address", dest="ray", default=None, metavar="ADDRESS",
        help="run on the Ray cluster at ADDRESS (auto, host:6379, ray://host:10001); implies --backend ray",
    )
    group.add_argument(
        "--run-timeout", type=float, default=DEFAULT_RUN_TIMEOUT,
        help=f"wall-clock limit of one run in s (default {DEFAULT_RUN_TIMEOUT:g}; 0: none); a run past it is recorded as failed",
    )


def _add_scenario_args(parser: argparse.ArgumentParser, scenario_required: bool) -> None:
    parser.add_argument(
        "--scenario", action="append", required=scenario_required, default=None,
        help="C1..C4 or a scenario file (repeatable)" + ("" if scenario_required else "; default C1-C4"),
    )
    parser.add_argument("--planner-param", action="append", default=[], help="key=value passed to the planner")
    parser.add_argument("--grid", action="append", default=[], help="key=v1,v2,...: run every combination (repeatable)")
    parser.add_argument("--seeds", type=int, default=10, help="runs per scenario and planner")
    parser.add_argument("--seed-offset", type=int, default=0, help="first seed")
    parser.add_argument("--replan-period", type=float, default=None, help="replan the global path every so many s")
    parser.add_argument("--planner-rate", type=float, default=None, help="planner cycles per second (default 5)")
    parser.add_argument("--physics-rate", type=float, default=None, help="physics steps per second (default 50)")
    parser.add_argument("--no-plots", action="store_true")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    _add_backend_args(parser)


def build_parser() -> argparse.ArgumentParser:
    """Argument parser of ``nav_sim``."""
    parser = argparse.ArgumentParser(prog="nav_sim", description="2-D navigation simulator for local planners")
    sub = parser.add_subparsers(dest="command", required=True)

    ev = sub.add_parser("evaluate", help="the paper's table: C1-C4 x dwa, sac, hybrid x 10 seeds, figures")
    ev.add_argument(
        "--planner", action="append", default=None,
        help="planner (repeatable; default: " + " ".join(PAPER_PLANNERS) + "); unavailable ones are reported and skipped",
    )
    ev.add_argument("--out", default="results/evaluation", help="output folder (default results/evaluation)")
    _add_scenario_args(ev, scenario_required=False)
    ev.set_defaults(func=cmd_evaluate)

    run = sub.add_parser("run", help="run scenarios with planners for N seeds")
    run.add_argument("--planner", action="append", required=True, help="planner name or module:attribute (repeatable)")
    run.add_argument("--out", required=True, help="output folder")
    run.add_argument("--skip-unavailable", action="store_true", help="report and skip planners that cannot be created")
    _add_scenario_args(run, scenario_required=True)
    run.set_defaults(func=cmd_run)

    base = sub.add_parser("baseline", help="C1-C4 table and plots for the pure-pursuit baseline")
    base.add_argument("--out", required=True)
    base.add_argument("--planner", default="pure_pursuit")
    base.add_argument("--seeds", type=int, default=0, help="runs per scenario (default: the paper's 10/10/10/3)")
    base.add_argument("--quiet", action="store_true")
    _add_backend_args(base)
    base.set_defaults(func=cmd_baseline)

    barn = sub.add_parser("barn", help="BARN worlds with the challenge's start, goal, time limit and score")
    barn.add_argument("--planner", action="append", required=True, help="planner (repeatable)")
    barn.add_argument("--planner-param", action="append", default=[], help="key=value passed to the planner")
    barn.add_argument("--worlds", default=f"0-{NUM_WORLDS - 1}", help="e.g. 0-299 or 3,7,10-20")
    barn.add_argument("--trials", type=int, default=1, help="trials (seeds 0..N-1) per world")
    barn.add_argument("--people", type=int, default=0, help="people walking across the route in each world (seeded per trial)")
    barn.add_argument("--with-static", action="store_true", help="with --people: also run every world without people")
    barn.add_argument(
        "--known-map", action="store_true",
        help="give the robot the world's map (the challenge does not: by default the costmaps learn from the laser)",
    )
    barn.add_argument("--out", required=True, help="output folder")
    barn.add_argument(
        "--report-every", type=int, default=0, metavar="N",
        help="run the worlds in blocks of N and rewrite the BARN tables after each block (0: one block)",
    )
    barn.add_argument("--no-plots", action="store_true")
    barn.add_argument("--quiet", action="store_true", help="no progress bar")
    barn.add_argument("--skip-unavailable", action="store_true", help="report and skip planners that cannot be created")
    _add_backend_args(barn)
    barn.set_defaults(func=cmd_barn)

    exp = sub.add_parser("export-map", help="write a world as map_server YAML + PGM")
    exp.add_argument("--scenario", required=True, help="C1..C4, a scenario file or barn:<i>")
    exp.add_argument("--out", required=True)
    exp.set_defaults(func=cmd_export_map)

    agree = sub.add_parser("agree", help="agreement of in-process runs with the same runs through ROS")
    agree.add_argument("--ros", choices=("harness", "move_base"), default="harness",
                       help="the ROS side: bridge + local_planner_harness, or bridge + move_base (installed)")
    agree.add_argument("--scenario", action="append", required=True, help="C1..C4 or a scenario file (repeatable)")
    agree.add_argument("--planner", default="dwa", help="nav_sim planner of the in-process side")
    agree.add_argument("--plugin", default="", help="its move_base plugin (default: known for dwa)")
    agree.add_argument("--planner-param", action="append", default=[],
                       help="key=value for both sides (--lock-step: hybrid-core parameters, planners sac and hybrid)")
    agree.add_argument("--seeds", type=int, default=10)
    agree.add_argument("--seed-offset", type=int, default=0)
    agree.add_argument("--rtf", type=float, default=2.0, help="the bridge's real_time_factor")
    agree.add_argument("--time-limit", type=float, default=None, help="seconds (default: the scenario's)")
    agree.add_argument("--timing", choices=("measured", "ideal"), default="measured",
                       help="in-process loop timing: the ROS path's measured one (default) or the lockstep loop")
    agree.add_argument("--ros-results", default="",
                       help="take the ROS side from an earlier agreement.json instead of running ROS")
    agree.add_argument("--lock-step", action="store_true",
                       help="the bridge in lock-step with the harness (run_scenario.launch; planners dwa, sac, hybrid) "
                            "against the in-process controller loop with the lockstep timing; also counts identical runs")
    agree.add_argument("--run-timeout", type=float, default=900.0,
                       help="--lock-step: wall seconds one ROS run may take (default 900)")
    agree.add_argument("--resume", action="store_true",
                       help="--lock-step: reuse the bags in OUT/bags of an earlier check that hold a whole run")
    agree.add_argument("--success-points", type=float, default=10.0, help="allowed success difference (points)")
    agree.add_argument("--relative", type=float, default=0.10, help="allowed mean time/distance difference")
    agree.add_argument("--out", required=True)
    agree.add_argument("--quiet", action="store_true")
    agree.set_defaults(func=cmd_agree)
    bag = sub.add_parser("export-bag", help="run one scenario / planner / seed and write it as a ROS 1 bag")
    bag.add_argument("--scenario", required=True, help="C1..C4, a scenario file or barn:<i>")
    bag.add_argument("--planner", required=True, help="planner name or module:attribute")
    bag.add_argument("--planner-param", action="append", default=[], help="key=value passed to the planner")
    bag.add_argument("--seed", type=int, default=0)
    bag.add_argument("--people", type=int, default=0, help="people walking through (BARN worlds only)")
    bag.add_argument("--out", required=True, help="bag file to write")
    bag.set_defaults(func=cmd_export_bag)

    lst = sub.add_parser("list", help="list scenarios and planners")
    lst.set_defaults(func=cmd_list)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point."""
    args = build_parser().parse_args(argv)
    return int(args.func(args))


if __name__ == "__main__":
    sys.exit(main())
