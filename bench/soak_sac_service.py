"""Soak of the SACPlanner service node: many requests over ROS on loopback, memory and latency over time.

Starts a private rosmaster and scripts/sac_service_node (test/support/sac_test_support/ros_loopback.py),
sends ``--requests`` requests (a rotating pool of varied, valid requests, and every ``--bad-every``-th
a malformed one that must be refused), and reports

  * the node's resident memory after the warm-up and at the end (growth limit ``--max-growth``, 5 %),
  * round-trip latency p50/p99 per window of consecutive calls, and the drift of the windows' p99
    (last third against the first third; limit ``--max-drift``, 50 %),
  * failed calls (a valid request refused, a malformed one accepted, or a transport error).

Exits 1 when a limit is exceeded or a call failed. A benchmark, not a CI test: run it by hand, e.g.

    nice -n 10 python bench/soak_sac_service.py --requests 100000
"""

from __future__ import annotations

import argparse
import copy
import json
import math
import shutil
import sys
import time
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
for folder in (REPO_ROOT, REPO_ROOT / "test" / "support", REPO_ROOT / "bench"):
    sys.path.insert(0, str(folder))

import numpy as np
from sac_test_support.reference_request import reference_request
from sac_test_support.ros_loopback import ServiceLoopback
from soak_common import drift, latency_windows, resident_kib

from sac_inference.generated_service import service_types
from sac_inference.policy import default_model_path


def request_pool(size: int, seed: int) -> list:
    """Valid requests on the reference costmap with varied robot heading, goal and velocity."""
    rng = np.random.default_rng(seed)
    base = reference_request()
    pool = []
    for _ in range(size):
        request = copy.copy(base)
        request.robot_yaw = float(rng.uniform(-math.pi, math.pi))
        request.goal_x, request.goal_y = (float(v) for v in rng.uniform(-2.5, 2.5, size=2))
        request.current_linear_velocity = float(rng.uniform(0.0, 0.5))
        request.current_angular_velocity = float(rng.uniform(-1.0, 1.0))
        pool.append(request)
    return pool


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", type=Path, default=None, help="TorchScript model (default: the shipped one)")
    parser.add_argument("--requests", type=int, default=100_000)
    parser.add_argument("--warmup", type=int, default=5_000, help="calls before the memory baseline is taken")
    parser.add_argument("--windows", type=int, default=20, help="latency windows after the warm-up")
    parser.add_argument("--bad-every", type=int, default=100, help="every N-th request is malformed (0: never)")
    parser.add_argument("--max-growth", type=float, default=0.05, help="allowed resident memory growth after warm-up")
    parser.add_argument("--max-drift", type=float, default=0.5, help="allowed relative drift of the windows' p99")
    parser.add_argument("--json", type=Path, default=None, help="also write the figures to this file")
    args = parser.parse_args(argv)
    if shutil.which("rosmaster") is None:
        print("rosmaster is not installed: this soak needs ROS 1")
        return 1
    if args.requests <= args.warmup:
        parser.error("--requests must exceed --warmup")

    model = args.model or default_model_path()
    _, request_type, _ = service_types()
    pool = [request_type(**vars(r)) for r in request_pool(64, seed=0)]
    bad = copy.copy(reference_request())
    bad.robot_yaw = math.nan
    bad_request = request_type(**vars(bad))
    latencies = np.zeros(args.requests)
    memory: list[tuple[int, int]] = []
    failures: list[str] = []
    started = time.monotonic()
    with ServiceLoopback(model) as loopback:
        call = loopback.proxy(persistent=True)
        pid = loopback.node_pid()
        memory.append((0, resident_kib(pid)))
        sample_every = max(1, args.requests // 200)
        for i in range(args.requests):
            malformed = args.bad_every > 0 and i % args.bad_every == args.bad_every - 1
            request = bad_request if malformed else pool[i % len(pool)]
            t0 = time.perf_counter()
            try:
                reply = call(request)
            except Exception as error:  # noqa: BLE001 - a soak records every failure and goes on
                failures.append(f"call {i}: {type(error).__name__}: {error}")
                call = loopback.proxy(persistent=True)
                continue
            finally:
                latencies[i] = time.perf_counter() - t0
            if reply.success == malformed or not (math.isfinite(reply.linear_velocity) and math.isfinite(reply.angular_velocity)):
                failures.append(f"call {i}: success={reply.success} for a {'malformed' if malformed else 'valid'} request ({reply.error_message})")
            if i + 1 == args.warmup or (i + 1) % sample_every == 0:
                memory.append((i + 1, resident_kib(pid)))
            if (i + 1) % max(1, args.requests // 20) == 0:
                print(f"  {i + 1} calls, {time.monotonic() - started:.0f} s, node RSS {memory[-1][1] / 1024:.1f} MiB", flush=True)
        alive = loopback.node_alive()
    wall = time.monotonic() - started

    baseline = next(kib for n, kib in memory if n >= args.warmup)
    final = memory[-1][1]
    peak_after = max(kib for n, kib in memory if n >= args.warmup)
    growth = final / baseline - 1.0
    windows = latency_windows(latencies, args.windows, args.warmup)
    p99_drift = drift([w.p99_ms for w in windows])
    p50_drift = drift([w.p50_ms for w in windows])
    figures = {
        "requests": args.requests,
        "warmup": args.warmup,
        "wall_s": wall,
        "rate_per_s": args.requests / wall,
        "rss_start_kib": memory[0][1],
        "rss_after_warmup_kib": baseline,
        "rss_end_kib": final,
        "rss_peak_after_warmup_kib": peak_after,
        "rss_growth_after_warmup": growth,
        "p50_ms_overall": float(np.percentile(latencies[args.warmup:] * 1e3, 50)),
        "p99_ms_overall": float(np.percentile(latencies[args.warmup:] * 1e3, 99)),
        "p50_drift": p50_drift,
        "p99_drift": p99_drift,
        "windows": [vars(w) for w in windows],
        "failures": len(failures),
        "node_alive_at_end": alive,
    }
    print(f"{args.requests} requests in {wall:.0f} s ({figures['rate_per_s']:.0f}/s), every {args.bad_every}-th malformed")
    print(f"node RSS: start {memory[0][1] / 1024:.1f} MiB, after {args.warmup} warm-up calls {baseline / 1024:.1f} MiB, "
          f"end {final / 1024:.1f} MiB (growth {100 * growth:+.2f} %, peak {peak_after / 1024:.1f} MiB)")
    print(f"latency after warm-up: p50 {figures['p50_ms_overall']:.3f} ms, p99 {figures['p99_ms_overall']:.3f} ms; "
          f"drift of window p50 {100 * p50_drift:+.1f} %, p99 {100 * p99_drift:+.1f} %")
    for w in windows:
        print(f"  calls {w.first:>7}-{w.first + w.count - 1:<7} p50 {w.p50_ms:.3f} ms  p99 {w.p99_ms:.3f} ms")
    for failure in failures[:10]:
        print(f"FAILED: {failure}")
    if args.json:
        args.json.write_text(json.dumps(figures, indent=2))
    ok = not failures and alive and growth < args.max_growth and p99_drift < args.max_drift
    print("soak: " + ("ok" if ok else f"NOT ok (growth limit {100 * args.max_growth:.0f} %, drift limit {100 * args.max_drift:.0f} %)"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
