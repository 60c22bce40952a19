"""Sweeps: many batch jobs on local worker processes or on a Ray cluster.

Every backend runs each :class:`~nav_sim.batch.Job` in a fresh :class:`~nav_sim.batch.BatchRunner`
call, so a run depends only on its job (scenario, planner, seed, parameters): results are the
same per seed whichever backend or worker ran them (apart from the wall-clock compute times).

A run that raises is a ``failure`` result already (see :meth:`BatchRunner.run`). The backends add
two more ways to fail that must not stop a sweep: a run that takes longer than ``timeout``
seconds of wall time (its worker is killed and replaced) and a worker that dies (a crash in
native code, ``os._exit``, the out-of-memory killer). Both become ``failure`` results whose
message says what happened, and the sweep goes on.

Backends:

* ``local``: worker processes on this machine (default: one per core), started with
  ``spawn`` so no worker inherits the parent's threads (torch, BLAS).
* ``serial``: in this process, one run after the other (no timeout enforcement; for debugging).
* ``ray``: tasks on a Ray cluster (``address``: ``auto``, ``ray://host:10001`` or
  ``host:6379``; ``None`` starts a local Ray instance). Needs the ``ray`` package.
"""

from __future__ import annotations

import multiprocessing
import os
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from typing import Any

from tqdm import tqdm

from nav_sim.batch import BatchRunner, Job, job_label
from nav_sim.simulation import RunResult

#: Names of the backends :func:`make_backend` knows.
BACKENDS = ("local", "serial", "ray")

#: Default wall-clock limit (s) of one run: a healthy 90-100 s simulated run takes a few tens of
#: seconds even on a loaded two-core machine, so only a hung run reaches it.
DEFAULT_RUN_TIMEOUT = 300.0


def failed_result(job: Job, message: str) -> RunResult:
    """A ``failure`` result for a job that did not produce one itself."""
    return RunResult(job.scenario, job_label(job), job.seed, "failure", 0.0, message=message)


def run_job(job: Job) -> RunResult:
    """Run one job in this process (what every worker does)."""
    return BatchRunner().run(job)


class _RunTimeout(BaseException):  # not an Exception: the simulator turns those into planner errors
    pass


def run_job_with_alarm(job: Job, timeout: float | None) -> RunResult:
    """Run one job; with ``timeout``, a SIGALRM after that many seconds ends a run stuck in Python
    as a failure (where signals are available in this thread; a run stuck in native code is
    left to the caller's hard limit)."""
    import signal
    import threading

    one_compute_thread()
    if timeout is None or threading.current_thread() is not threading.main_thread() or not hasattr(signal, "SIGALRM"):
        return run_job(job)

    def expire(signum: int, frame: Any) -> None:
        raise _RunTimeout

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, timeout)
    try:
        return run_job(job)
    except _RunTimeout:
        return failed_result(job, f"run timed out after {timeout:g} s of wall time")
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


@dataclass
class SweepProgress:
    """Progress reporting of a sweep.

    Attributes:
        enabled: show a tqdm progress bar.
        description: the bar's label.
        on_result: called with every result as it arrives (in completion order).
    """

    enabled: bool = True
    description: str = "runs"
    on_result: Callable[[RunResult], None] | None = None


class _Reporter:
    def __init__(self, total: int, progress: SweepProgress) -> None:
        self.bar = tqdm(total=total, desc=progress.description, unit="run", disable=not progress.enabled, dynamic_ncols=True)
        self.on_result = progress.on_result

    def done(self, job: Job, result: RunResult) -> None:
        self.bar.update(1)
        self.bar.set_postfix_str(f"{job.scenario} {job.planner} seed {job.seed}: {result.outcome}")
        if self.on_result:
            self.on_result(result)

    def close(self) -> None:
        self.bar.close()


class SerialBackend:
    """Runs the jobs one after the other in this process (``timeout`` is not enforced)."""

    name = "serial"

    def run(self, jobs: Sequence[Job], progress: SweepProgress | None = None) -> list[RunResult]:
        """Results in job order."""
        progress = progress or SweepProgress()
        reporter = _Reporter(len(jobs), progress)
        runner = BatchRunner()
        results = []
        for job in jobs:
            result = runner.run(job)
            results.append(result)
            reporter.done(job, result)
        reporter.close()
        return results


def one_compute_thread() -> None:
    """One compute thread in this process (OpenMP, torch): the workers share the cores, and
    threads of several workers on the same cores only stall each other."""
    os.environ["OMP_NUM_THREADS"] = "1"
    torch = sys.modules.get("torch")
    if torch is not None:
        torch.set_num_threads(1)


def _worker_main(conn: Connection) -> None:
    """Worker loop: say it is ready, then receive (index, job), send (index, result); ``None`` ends it."""
    one_compute_thread()
    runner = BatchRunner()
    conn.send(_READY)
    while True:
        try:
            item = conn.recv()
        except EOFError:
            return
        if item is None:
            return
        index, job = item
        conn.send((index, runner.run(job)))


#: What a worker sends once it has started and imported everything (its start-up is not a run's time).
_READY = "ready"


class _Worker:
    def __init__(self, ctx: Any) -> None:
        self.conn, child = ctx.Pipe()
        self.process = ctx.Process(target=_worker_main, args=(child,), daemon=True)
        self.process.start()
        child.close()
        self.ready = False
        self.index: int | None = None
        self.queued: tuple[int, Job] | None = None
        self.started = 0.0

    def give(self, index: int, job: Job) -> None:
        """Hand a job over now, or as soon as the worker is ready; its clock starts then."""
        self.index = index
        if self.ready:
            self.started = time.monotonic()
            self.conn.send((index, job))
        else:
            self.queued = (index, job)

    def became_ready(self) -> None:
        self.ready = True
        if self.queued is not None:
            index, job = self.queued
            self.queued = None
            self.give(index, job)

    @property
    def running(self) -> bool:
        """A job is on its way and the worker has it (its timeout clock runs)."""
        return self.index is not None and self.ready

    def stop(self, kill: bool = False) -> None:
        if kill:
            self.process.kill()
        else:
            try:
                self.conn.send(None)
            except (BrokenPipeError, OSError):
                pass
        self.process.join(timeout=5.0)
        if self.process.is_alive():
            self.process.kill()
            self.process.join()
        self.conn.close()


def _death_reason(process: Any) -> str:
    code = process.exitcode
    if code is not None and code < 0:
        return f"worker process was killed by signal {-code}"
    return f"worker process died with exit code {code}"


class LocalBackend:
    """Worker processes on this machine.

    Args:
        workers: number of worker processes (default: the number of cores).
        timeout: wall-clock limit (s) of one run; a run past it is recorded as failed and its
            worker replaced. ``None``: no limit.
    """

    name = "local"

    def __init__(self, workers: int | None = None, timeout: float | None = None) -> None:
        self.workers = max(1, int(workers or os.cpu_count() or 1))
        if timeout is not None and not (timeout > 0):
            raise ValueError(f"timeout must be > 0 s or None, got {timeout!r}")
        self.timeout = timeout

    def run(self, jobs: Sequence[Job], progress: SweepProgress | None = None) -> list[RunResult]:
        """Results in job order."""
        jobs = list(jobs)
        progress = progress or SweepProgress()
        reporter = _Reporter(len(jobs), progress)
        results: list[RunResult | None] = [None] * len(jobs)
        ctx = multiprocessing.get_context("spawn")
        pending = list(range(len(jobs)))[::-1]
        pool = [_Worker(ctx) for _ in range(min(self.workers, len(jobs)))]
        try:
            for worker in pool:
                if pending:
                    i = pending.pop()
                    worker.give(i, jobs[i])
            while any(w.index is not None for w in pool):
                busy = [w for w in pool if w.index is not None]
                wait_for = None
                running = [w for w in busy if w.running]
                if self.timeout is not None and running:
                    now = time.monotonic()
                    wait_for = max(0.0, min(w.started + self.timeout - now for w in running))
                ready = wait([w.conn for w in busy] + [w.process.sentinel for w in busy], timeout=wait_for)
                now = time.monotonic()
                for k, worker in enumerate(pool):
                    if worker.index is None:
                        continue
                    index, finished = worker.index, None
                    if worker.conn in ready:
                        try:
                            message = worker.conn.recv()
                        except (EOFError, OSError):
                            message = None
                        if message == _READY:
                            worker.became_ready()
                            continue
                        finished = message[1] if message is not None else None
                    if finished is None and (worker.conn in ready or worker.process.sentinel in ready):
                        worker.process.join(timeout=1.0)
                        finished = failed_result(jobs[index], _death_reason(worker.process))
                        worker.stop(kill=True)
                        pool[k] = worker = _Worker(ctx)
                    elif finished is None and worker.running and self.timeout is not None and now - worker.started >= self.timeout:
                        finished = failed_result(
                            jobs[index], f"run timed out after {self.timeout:g} s of wall time; its worker was stopped"
                        )
                        worker.stop(kill=True)
                        pool[k] = worker = _Worker(ctx)
                    if finished is None:
                        continue
                    results[index] = finished
                    worker.index = None
                    reporter.done(jobs[index], finished)
                    if pending:
                        i = pending.pop()
                        worker.give(i, jobs[i])
        finally:
            for worker in pool:
                worker.stop(kill=worker.index is not None)
            reporter.close()
        return [r for r in results if r is not None]


class RayUnavailable(RuntimeError):
    """The ``ray`` package is not installed or the cluster cannot be reached."""


class RayBackend:
    """Tasks on a Ray cluster, one CPU each, never retried.

    Args:
        address: cluster address (``auto``, ``host:6379``, ``ray://host:10001``); ``None``
            starts a local instance with ``num_cpus`` CPUs.
        timeout: wall-clock limit (s) of one run. The task itself ends a run past it (counted
            from the task's start, so a worker's start-up does not count); a task not back
            within ``timeout + grace`` of its submission (stuck in native code, a node lost) is
            cancelled, its worker killed. Either way the run is recorded as failed.
        grace: extra seconds of the hard limit (worker start-up, scheduling).
        num_cpus: CPUs of a local instance (``address`` None).
        runtime_env: Ray runtime environment (e.g. ``{"working_dir": "."}`` for a remote
            cluster whose nodes lack this package). By default the workers get this process's
            ``sys.path`` through ``PYTHONPATH``, which suits a local instance or nodes with the
            same checkout at the same path.
    """

    name = "ray"

    def __init__(
        self,
        address: str | None = None,
        timeout: float | None = None,
        num_cpus: int | None = None,
        runtime_env: dict[str, Any] | None = None,
        grace: float = 60.0,
    ) -> None:
        if timeout is not None and not (timeout > 0):
            raise ValueError(f"timeout must be > 0 s or None, got {timeout!r}")
        self.grace = grace
        self.address = address
        self.timeout = timeout
        self.num_cpus = num_cpus
        self.runtime_env = runtime_env

    def _connect(self) -> Any:
        try:
            import ray
        except ImportError as exc:
            raise RayUnavailable(f"the Ray backend needs the 'ray' package (pip install -r requirements.txt): {exc}") from exc
        if not ray.is_initialized():
            import sys

            env = self.runtime_env
            if env is None:
                env = {"env_vars": {"PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}}
                shared = os.environ.get("HLP_SHARED_DIR")
                if shared:
                    env["env_vars"]["HLP_SHARED_DIR"] = shared
            kwargs: dict[str, Any] = {"runtime_env": env, "log_to_driver": False, "include_dashboard": False}
            if self.address is None:
                kwargs["num_cpus"] = self.num_cpus or os.cpu_count() or 1
            else:
                kwargs = {"address": self.address, "runtime_env": env, "log_to_driver": False}
            try:
                ray.init(**kwargs)
            except Exception as exc:
                where = self.address or "a local instance"
                raise RayUnavailable(f"cannot start or reach the Ray cluster at {where}: {exc}") from exc
        return ray

    def run(self, jobs: Sequence[Job], progress: SweepProgress | None = None) -> list[RunResult]:
        """Results in job order."""
        ray = self._connect()
        jobs = list(jobs)
        progress = progress or SweepProgress()
        reporter = _Reporter(len(jobs), progress)
        remote = ray.remote(num_cpus=1, max_retries=0)(run_job_with_alarm)
        hard = None if self.timeout is None else self.timeout + self.grace
        capacity = max(1, int(ray.cluster_resources().get("CPU", 1)))
        results: list[RunResult | None] = [None] * len(jobs)
        pending = list(range(len(jobs)))[::-1]
        in_flight: dict[Any, tuple[int, float]] = {}
        try:
            while pending or in_flight:
                while pending and len(in_flight) < capacity:
                    i = pending.pop()
                    in_flight[remote.remote(jobs[i], self.timeout)] = (i, time.monotonic())
                wait_for = None
                if hard is not None:
                    now = time.monotonic()
                    wait_for = max(0.0, min(t0 + hard - now for _, t0 in in_flight.values()))
                ready, _ = ray.wait(list(in_flight), num_returns=1, timeout=wait_for)
                for ref in ready:
                    index, _ = in_flight.pop(ref)
                    try:
                        result = ray.get(ref)
                    except Exception as exc:  # noqa: BLE001 - a crashed task is one failed run
                        result = failed_result(jobs[index], f"Ray task failed: {_first_line(exc)}")
                    results[index] = result
                    reporter.done(jobs[index], result)
                if hard is not None:
                    now = time.monotonic()
                    for ref, (index, t0) in list(in_flight.items()):
                        if now - t0 >= hard:
                            ray.cancel(ref, force=True)
                            del in_flight[ref]
                            result = failed_result(
                                jobs[index],
                                f"run timed out: no answer {hard:g} s after submission (limit {self.timeout:g} s "
                                f"+ {self.grace:g} s grace); its Ray task was cancelled",
                            )
                            results[index] = result
                            reporter.done(jobs[index], result)
        finally:
            reporter.close()
        return [r for r in results if r is not None]


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    useful = [line for line in text if line.strip()]
    return f"{type(exc).__name__}: {useful[-1] if useful else ''}"


def make_backend(
    name: str = "local",
    workers: int | None = None,
    timeout: float | None = None,
    address: str | None = None,
) -> SerialBackend | LocalBackend | RayBackend:
    """A backend by name (see :data:`BACKENDS`); ``address`` implies ``ray``."""
    if address is not None:
        name = "ray"
    if name == "serial":
        return SerialBackend()
    if name == "local":
        return LocalBackend(workers, timeout)
    if name == "ray":
        return RayBackend(address, timeout, num_cpus=workers)
    raise ValueError(f"unknown backend '{name}'; use one of {', '.join(BACKENDS)}")
