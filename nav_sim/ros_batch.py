"""Scenarios x planners x seeds through ROS, each run recorded to a bag and measured from it.

``python -m nav_sim.ros_batch --scenario C1 ... --planner dwa --planner hybrid --seeds 3 --out DIR``
runs every combination with ``launch/run_scenario.launch`` (the simulator bridge, the controller,
the planner plugin, the SAC service and a bag recorder, on simulated time; lock-step by default),
one after the other, each with its own ROS master on a free port. It then reads every bag with
:mod:`nav_sim.bag_metrics` and writes the same summary files as ``python -m nav_sim evaluate``
(``summary.md`` / ``.csv`` / ``.json``, ``runs.csv``, the figures), the bags in ``DIR/bags/`` and
each run's logs in ``DIR/logs/``. A run that does not end within its wall-clock limit, or whose bag
cannot be read, is recorded as failed with the reason and the batch goes on.

With ``--in-process`` every run is also made in-process in the same configuration (the same
episode, planner parameters and time limit, with the controller's loop: ``executive`` controller
for the harness, move_base's for move_base) and ``comparison.md`` / ``.csv`` list both sides'
outcome, time, distance, speed and minimum clearance and their differences.

``--planner-param key=value`` sets hybrid-core parameters of the sac and hybrid runs (both sides);
:func:`hybrid_params_of` refuses what the plugin would not read.

Needs a sourced ROS environment in which the package is found (``source tools/env.sh``).
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import hashlib
import json
import math
import os
import subprocess
import sys
import threading
import time
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from nav_sim.bag_metrics import DEFAULT_TOPICS, BagError, BagOptions, BagRun, analyse_bag
from nav_sim.metrics import aggregate, run_metrics
from nav_sim.ros_runs import free_port, master_up, stop_process_group
from nav_sim.simulation import RunResult

#: Planners a ROS run can drive, as in-process planner names.
ROS_PLANNERS = ("dwa", "sac", "hybrid")

#: Controllers of a ROS run.
CONTROLLERS = ("harness", "move_base")


@dataclass(frozen=True)
class RosScenarioRun:
    """One run of run_scenario.launch.

    Attributes:
        scenario: C1..C4, a scenario file, or barn:<i>.
        planner: dwa, sac or hybrid.
        seed: the run's seed.
        controller: harness or move_base.
        lock_step: the bridge's lock-step mode.
        time_limit: simulated seconds (0: the scenario's own).
        hybrid_params: hybrid-core parameters over config/hybrid.yaml (sac and hybrid only), as
            (name, value) pairs; :func:`hybrid_params_of` checks them. The in-process side gets the same.
    """

    scenario: str
    planner: str
    seed: int
    controller: str = "harness"
    lock_step: bool = True
    time_limit: float = 0.0
    hybrid_params: tuple[tuple[str, Any], ...] = field(default=())

    def __post_init__(self) -> None:
        """Check the fields; raise ValueError naming a bad one."""
        if self.planner not in ROS_PLANNERS:
            raise ValueError(f"planner must be one of {ROS_PLANNERS}, got {self.planner!r}")
        if self.controller not in CONTROLLERS:
            raise ValueError(f"controller must be one of {CONTROLLERS}, got {self.controller!r}")
        if not (math.isfinite(self.time_limit) and self.time_limit >= 0):
            raise ValueError(f"time_limit must be >= 0, got {self.time_limit!r}")
        if self.hybrid_params and self.planner == "dwa":
            raise ValueError("planner 'dwa' takes no hybrid parameters (its plugin reads config/dwa_jackal.yaml only)")

    @property
    def name(self) -> str:
        """File name stem of the run's bag and logs (with a digest of the hybrid parameters when given,
        so runs with other parameters never share a bag)."""
        stem = f"{Path(self.scenario).stem.replace(':', '_')}_{self.planner}_s{self.seed}"
        if not self.hybrid_params:
            return stem
        digest = hashlib.sha1(json.dumps(sorted(self.hybrid_params)).encode()).hexdigest()[:8]
        return f"{stem}_p{digest}"


def hybrid_params_of(planner: str, params: dict[str, Any]) -> tuple[tuple[str, Any], ...]:
    """Check parameters given for a ROS run and return them as :attr:`RosScenarioRun.hybrid_params`.

    Only the hybrid core's parameters (``hlp_core.hybrid.default_parameters()``) are taken, for sac and
    hybrid, with the types and values the in-process planner accepts (its core checks them); ``mode``
    is the planner's name.

    Raises:
        ValueError: parameters for dwa, ``mode``, a name the hybrid core does not know, or a bad value.
        nav_sim.planners.dwa_adapter.PlannerUnavailable: the module ``hlp_core`` is missing.
    """
    if not params:
        return ()
    if planner not in ("sac", "hybrid"):
        raise ValueError(f"planner '{planner}' takes no parameters in a ROS run (its plugin reads "
                         f"config/dwa_jackal.yaml only); hybrid-core parameters are for sac and hybrid")
    from nav_sim.planners.hybrid_adapter import load_hybrid_core

    core = load_hybrid_core()
    known = set(core.default_parameters())
    unknown = sorted(k for k in params if k not in known)
    if unknown:
        raise ValueError(f"not hybrid-core parameters: {', '.join(unknown)} (a ROS run takes only these: "
                         f"{', '.join(sorted(known - {'mode'}))})")
    if "mode" in params:
        raise ValueError(f"the mode is given by the planner name ('{planner}'), not by a parameter")
    try:  # the core's own checks of names, types and choices (in mode dwa: no SAC needed)
        core.HybridPlanner({**params, "mode": "dwa"}, {}, sim_period=0.2)
    except (ValueError, TypeError) as exc:
        raise ValueError(f"hybrid parameters: {exc}") from None
    return tuple(sorted(params.items()))


def hybrid_params_yaml(params: Sequence[tuple[str, Any]]) -> str:
    """The parameters as a YAML mapping for ``rosparam load`` (JSON values are YAML)."""
    return "".join(f"{name}: {json.dumps(value)}\n" for name, value in params)


BAG_CLOSE_WAIT = 20.0
"""Seconds a launch gets after SIGINT to close its bag before SIGTERM."""


def bag_options(run: RosScenarioRun) -> BagOptions:
    """How bag_metrics reads a bag of run_scenario.launch (its plan, costmap and mode topics)."""
    topics = dict(DEFAULT_TOPICS)
    plugin = "DWAPlannerROS" if run.planner == "dwa" else "HybridPlannerROS"
    topics["mode"] = f"/move_base/{plugin}/mode"
    if run.controller == "harness":
        topics["plan"] = "/nav_sim_bridge/plan"
        topics["costmap"] = "/nav_sim_bridge/local_costmap"
    return BagOptions(topics=topics)


def launch_command(run: RosScenarioRun, bag: Path, log_dir: Path) -> list[str]:
    """The roslaunch command of one run; its hybrid parameters go to ``log_dir/hybrid_params.yaml``,
    which the launch loads over config/hybrid.yaml (``hybrid_params:=``)."""
    cmd = [
        "roslaunch", "--skip-log-check", "hybrid_local_planner", "run_scenario.launch",
        f"scenario:={run.scenario}", f"seed:={run.seed}", f"planner:={run.planner}",
        f"controller:={run.controller}", f"lock_step:={'true' if run.lock_step else 'false'}",
        f"time_limit:={run.time_limit}", f"bag:={bag.resolve()}",
    ]
    if run.hybrid_params:
        params_file = log_dir / "hybrid_params.yaml"
        params_file.write_text(hybrid_params_yaml(run.hybrid_params))
        cmd.append(f"hybrid_params:={params_file.resolve()}")
    return cmd


def launch_run(run: RosScenarioRun, bag: Path, log_dir: Path, wall_limit: float) -> tuple[bool, str]:
    """Run run_scenario.launch once (its own master on a free port); returns (ended, detail).

    ``ended`` is true when the launch ended by itself (the bridge reported the outcome) within
    ``wall_limit`` seconds and the bag exists.
    """
    log_dir.mkdir(parents=True, exist_ok=True)
    bag.parent.mkdir(parents=True, exist_ok=True)
    bag.unlink(missing_ok=True)
    port = _own_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_IP="127.0.0.1", ROS_HOME=str(log_dir))
    cmd = launch_command(run, bag, log_dir)
    deadline = time.monotonic() + wall_limit
    with open(log_dir / "rosmaster.log", "w") as core_log, open(log_dir / "roslaunch.log", "w") as log:
        # Our own master first: roslaunch (and roscore, itself a roslaunch) gives up on a master
        # it starts after a few seconds, which a loaded machine can need.
        core = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], stdout=core_log, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, env=env, start_new_session=True)
        proc = None
        try:
            while not master_up(env["ROS_MASTER_URI"]):
                if time.monotonic() > deadline or core.poll() is not None:
                    return False, f"rosmaster did not come up (see {log_dir / 'rosmaster.log'})"
                time.sleep(0.5)
            proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env,
                                    start_new_session=True)
            try:
                proc.wait(max(1.0, deadline - time.monotonic()))
                ended = True
            except subprocess.TimeoutExpired:
                ended = False
        finally:
            if proc is not None:
                stop_process_group(proc, interrupt_wait=BAG_CLOSE_WAIT)
            stop_process_group(core, interrupt_wait=BAG_CLOSE_WAIT)
    if not ended:
        return False, f"the ROS run did not end within {wall_limit:.0f} s of wall time (logs in {log_dir})"
    if not bag.is_file():
        return False, f"roslaunch exited with {proc.returncode} and wrote no bag (logs in {log_dir})"
    return True, ""


def in_process_result(run: RosScenarioRun) -> RunResult:
    """The same run in-process: same episode and time limit, the ROS side's executive, and for a lock-step
    run the lockstep loop's timing (``LoopTiming.ideal()``: the bridge then waits for each cycle's command),
    and the run's hybrid parameters over the scenario's."""
    from nav_sim.batch import BatchRunner, Job
    from nav_sim.loop_timing import LoopTiming
    from nav_sim.planners.registry import make_planner
    from nav_sim.simulation import Simulation

    runner = BatchRunner()
    job = Job(run.scenario, run.planner, run.seed, planner_params=dict(run.hybrid_params))
    episode = runner.episode(job)
    executive = "controller" if run.controller == "harness" else "move_base"
    episode.move_base = dataclasses.replace(episode.move_base, executive=executive)
    if run.time_limit > 0:
        episode.config = dataclasses.replace(episode.config, time_limit=run.time_limit)
    if run.lock_step:
        episode.timing = LoopTiming.ideal()
    return Simulation(episode).run(make_planner(run.planner, runner.planner_params(job)), run.planner)


def _failed(run: RosScenarioRun, message: str) -> RunResult:
    return RunResult(scenario=Path(run.scenario).stem, planner=run.planner, seed=run.seed, outcome="failure",
                     time=math.nan, message=message)


#: Columns of comparison.csv: per run, both sides and the differences.
COMPARISON_KEYS = ("time", "distance", "speed", "min_clearance")


def comparison_row(run: RosScenarioRun, bag_m: dict[str, Any], sim_m: dict[str, Any]) -> dict[str, Any]:
    """Both sides' outcome and metrics, the absolute and relative differences (bag - in-process)."""
    row: dict[str, Any] = {"scenario": run.scenario, "planner": run.planner, "seed": run.seed,
                           "outcome_bag": bag_m.get("outcome"), "outcome_in_process": sim_m.get("outcome")}
    for key in COMPARISON_KEYS:
        a, b = float(sim_m.get(key, math.nan)), float(bag_m.get(key, math.nan))
        row[f"{key}_in_process"], row[f"{key}_bag"] = a, b
        row[f"{key}_diff"] = b - a
        row[f"{key}_rel"] = (b - a) / a if a else (0.0 if b == a else math.nan)
    return row


def comparison_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """The comparison as a Markdown table."""
    lines = ["| run | outcome in-process / bag | time (s) | distance (m) | speed (m/s) | min clearance (m) |",
             "|---|---|---:|---:|---:|---:|"]
    for r in rows:
        cells = []
        for key in COMPARISON_KEYS:
            a, b, rel = r[f"{key}_in_process"], r[f"{key}_bag"], r[f"{key}_rel"]
            cells.append(f"{a:.4f} / {b:.4f} ({100 * rel:+.3f} %)")
        lines.append(f"| {r['scenario']} {r['planner']} seed {r['seed']} | {r['outcome_in_process']} / {r['outcome_bag']} | "
                     + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


@dataclass
class _Done:
    """What one run of the batch gave: its result, metrics row, the bag's warnings and the comparison row."""

    result: RunResult
    row: dict[str, Any]
    warnings: list[str]
    comparison: dict[str, Any] | None


_PORT_LOCK = threading.Lock()
_PORTS_TAKEN: set[int] = set()


def _own_port() -> int:
    """A free port no other run of this batch has been given (parallel runs each need their own master)."""
    with _PORT_LOCK:
        while True:
            port = free_port()
            if port not in _PORTS_TAKEN:
                _PORTS_TAKEN.add(port)
                return port


def _finished_bag(run: RosScenarioRun, bag: Path) -> BagRun | None:
    """The analysed bag of an earlier batch when it holds a whole run (the bridge's outcome), else None."""
    if not bag.is_file():
        return None
    try:
        analysed = analyse_bag(bag, bag_options(run), name=Path(run.scenario).stem, planner=run.planner)
    except BagError:
        return None
    outcome_topic = bag_options(run).topics["outcome"]
    if any(w.startswith(f"{outcome_topic}: no outcome message") for w in analysed.warnings):
        return None
    return analysed


def _one_run(run: RosScenarioRun, out: Path, wall_limit: float, in_process: bool, resume: bool = False) -> _Done:
    """Launch one run (``resume``: unless its bag from an earlier batch holds the whole run), analyse
    its bag and (``in_process``) make the same run in-process."""
    bag = out / "bags" / f"{run.name}.bag"
    t0 = time.monotonic()
    earlier = _finished_bag(run, bag) if resume else None
    if earlier is not None:
        ended, detail = True, ""
    else:
        ended, detail = launch_run(run, bag, out / "logs" / run.name, wall_limit)
    result = _failed(run, detail)
    warnings: list[str] = []
    if earlier is not None:
        result, warnings = earlier.result, earlier.warnings
        result.seed = run.seed
    elif ended:
        try:
            analysed = analyse_bag(bag, bag_options(run), name=Path(run.scenario).stem, planner=run.planner)
            result, warnings = analysed.result, analysed.warnings
            result.seed = run.seed
        except BagError as exc:
            result = _failed(run, f"bag {bag}: {exc}")
    m = run_metrics(result)
    m["bag"] = str(bag)
    m["wall_s"] = time.monotonic() - t0
    comparison = None
    if in_process and result.outcome != "failure":
        comparison = comparison_row(run, m, run_metrics(in_process_result(run)))
    return _Done(result, m, warnings, comparison)


def ros_run_metrics(run: RosScenarioRun, out: Path, wall_limit: float, resume: bool = False) -> dict[str, Any]:
    """One run through ROS (bag in ``out/bags``, logs in ``out/logs``; ``resume``: an earlier bag there
    that holds the whole run is read instead) measured from its bag: :func:`nav_sim.metrics.run_metrics`'s
    row with ``bag`` and ``wall_s``; outcome ``failure`` with the reason in ``message`` when the run
    did not end or its bag cannot be read."""
    done = _one_run(run, out, wall_limit, in_process=False, resume=resume)
    return {**done.row, "message": done.result.message, "warnings": list(done.warnings)}


def _write_tables(done: Sequence[_Done], out: Path, in_process: bool,
                  extra: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Path]]:
    """The summary files (and comparison.md / .csv) of the runs done so far, in the batch's order."""
    from nav_sim.report import write_summary

    rows = [d.row for d in done]
    aggregates = aggregate(rows)
    paths = write_summary(aggregates, rows, out, {**extra, "bags": [r["bag"] for r in rows]})
    if in_process:
        comparisons = [d.comparison for d in done if d.comparison is not None]
        (out / "comparison.md").write_text(comparison_markdown(comparisons))
        with (out / "comparison.csv").open("w", newline="") as fh:
            if comparisons:
                writer = csv.DictWriter(fh, fieldnames=list(comparisons[0]))
                writer.writeheader()
                writer.writerows(comparisons)
    return aggregates, paths


def run_batch(runs: Sequence[RosScenarioRun], out: Path, wall_limit: float, in_process: bool = False,
              plots: bool = True, progress: bool = True, jobs: int = 1, resume: bool = False) -> dict[str, Any]:
    """Launch every run (``jobs`` at a time, each with its own master), analyse its bag, write the
    summary (and the comparison); returns what was written. The runs start seed by seed (every
    scenario and planner of the first seed, then the next), so an interrupted batch has covered
    every combination evenly; the tables keep the order of ``runs`` and are rewritten after every
    run, so a long batch can be read as it goes. ``resume`` reuses the bags of an earlier batch in
    ``out`` that hold a whole run."""
    from nav_sim.plots import plot_scenario_figures
    from nav_sim.report import markdown_table
    from nav_sim.scenario import load_scenario

    if jobs < 1:
        raise ValueError(f"jobs must be >= 1, got {jobs!r}")
    start = time.monotonic()
    done: list[_Done | None] = [None] * len(runs)
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        order = sorted(range(len(runs)), key=lambda k: (runs[k].seed, k))
        futures = {pool.submit(_one_run, runs[k], out, wall_limit, in_process, resume): k for k in order}
        for finished, future in enumerate(as_completed(futures), start=1):
            k = futures[future]
            run = runs[k]
            try:
                done[k] = future.result()
            except Exception as exc:  # noqa: BLE001 - a run that cannot be made is a failed run, the batch goes on
                m = run_metrics(_failed(run, f"{type(exc).__name__}: {exc}"))
                m["bag"] = str(out / "bags" / f"{run.name}.bag")
                m["wall_s"] = math.nan
                done[k] = _Done(_failed(run, f"{type(exc).__name__}: {exc}"), m, [], None)
            d = done[k]
            _write_tables([x for x in done if x is not None], out, in_process,
                          {"wall_time_s": time.monotonic() - start, "jobs": jobs, "runs_done": finished,
                           "runs_planned": len(runs)})
            if progress:
                print(f"[{finished}/{len(runs)}] {run.name}: {d.result.outcome} t={d.row.get('time', math.nan):.2f} s "
                      f"({d.row['wall_s']:.0f} s wall){'; ' + d.result.message if d.result.message else ''}", flush=True)
                for w in d.warnings:
                    print(f"    warning: {w}", flush=True)
    finished_runs = [d for d in done if d is not None]
    results = [d.result for d in finished_runs]
    rows = [d.row for d in finished_runs]
    comparisons = [d.comparison for d in finished_runs if d.comparison is not None]
    aggregates, paths = _write_tables(finished_runs, out, in_process,
                                      {"wall_time_s": time.monotonic() - start, "jobs": jobs,
                                       "runs_done": len(finished_runs), "runs_planned": len(runs)})
    if plots:
        for scenario in sorted({Path(r.scenario).stem for r in runs}):
            ran = [r for r in results if r.scenario == scenario and r.trace is not None]
            if ran:
                source = next(r.scenario for r in runs if Path(r.scenario).stem == scenario)
                plot_scenario_figures(load_scenario(source).world, ran, out, scenario)
    written: dict[str, Any] = {"summary": paths["markdown"], "aggregates": aggregates, "rows": rows}
    print(markdown_table(aggregates))
    if in_process:
        print(comparison_markdown(comparisons))
        written["comparisons"] = comparisons
    print(f"results written to {out}")
    return written


def build_parser() -> argparse.ArgumentParser:
    """Argument parser of ``python -m nav_sim.ros_batch``."""
    p = argparse.ArgumentParser(prog="python -m nav_sim.ros_batch", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenario", action="append", help="C1..C4, a scenario file or barn:<i> (repeatable; default C1-C4)")
    p.add_argument("--planner", action="append", choices=ROS_PLANNERS, help="repeatable; default dwa sac hybrid")
    p.add_argument("--seeds", type=int, default=3, help="seeds 0..N-1 per scenario and planner (default 3)")
    p.add_argument("--seed-offset", type=int, default=0, help="first seed")
    p.add_argument("--controller", choices=CONTROLLERS, default="harness")
    p.add_argument("--free-running", action="store_true", help="no lock-step: the bridge runs in real time")
    p.add_argument("--time-limit", type=float, default=0.0, help="simulated seconds per run (0: the scenario's own)")
    p.add_argument("--planner-param", action="append", default=[],
                   help="key=value: a hybrid-core parameter over config/hybrid.yaml, for sac and hybrid (repeatable; "
                        "--in-process runs get it too)")
    p.add_argument("--run-timeout", type=float, default=900.0, help="wall seconds one run may take (default 900)")
    p.add_argument("--in-process", action="store_true", help="also run each in-process and write comparison.md/.csv")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--jobs", type=int, default=1,
                   help="runs at a time, each with its own master (default 1; lock-step runs do not depend on it)")
    p.add_argument("--resume", action="store_true",
                   help="reuse the bags in OUT/bags of an earlier batch that hold a whole run (the bridge's outcome)")
    p.add_argument("--no-plots", action="store_true")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point."""
    args = build_parser().parse_args(argv)
    if args.seeds < 1:
        raise SystemExit(f"error: --seeds must be >= 1, got {args.seeds}")
    if args.jobs < 1:
        raise SystemExit(f"error: --jobs must be >= 1, got {args.jobs}")
    scenarios = args.scenario or ["C1", "C2", "C3", "C4"]
    planners = args.planner or list(ROS_PLANNERS)
    from nav_sim.cli import _parse_params

    params = _parse_params(args.planner_param)
    try:
        checked = {p: hybrid_params_of(p, params) for p in planners}
        runs = [RosScenarioRun(s, p, args.seed_offset + k, args.controller, not args.free_running, args.time_limit,
                               checked[p])
                for s in scenarios for p in planners for k in range(args.seeds)]
    except ValueError as exc:
        raise SystemExit(f"error: {exc}") from None
    found = subprocess.run(["rospack", "find", "hybrid_local_planner"], capture_output=True, text=True, check=False)
    if found.returncode != 0:
        raise SystemExit("error: ROS cannot find the package hybrid_local_planner; source tools/env.sh first")
    run_batch(runs, Path(args.out), args.run_timeout, args.in_process, not args.no_plots, jobs=args.jobs,
              resume=args.resume)
    return 0


if __name__ == "__main__":
    sys.exit(main())
