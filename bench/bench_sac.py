"""Benchmark of SACPlanner on this CPU: prints figures, passes or fails nothing.

Measures
  * actor inference latency at batch 1 (TorchScript, p50/p99; goal <= 1 ms),
  * observation + inference latency of the service handler (p50/p99),
  * service round trip over ROS on loopback (p50/p99; goal <= 5 ms), when rosmaster is installed,
  * SAC + RAD training updates per second (batch 128) with the training options' network, for the
    model's observation version (a polar-v2 model: 4 image channels).

Usage: python bench/bench_sac.py [--model PATH] [--calls 1000] [--updates 100] [--skip-ros] [--skip-training]
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import time
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))
# The fixed reference request and the loopback service setup are test support, not shipped code.
sys.path.insert(0, str(REPO_ROOT / "test" / "support"))

import numpy as np
import torch
from sac_test_support.reference_request import reference_costmap, reference_request

from hlp_common.costmap import Costmap
from sac_inference.observation import build_observation
from sac_inference.policy import default_model_path, load_policy
from sac_inference.service_handler import SacCommandHandler


def percentiles_ms(samples_s: list[float]) -> str:
    """'p50 X ms, p99 Y ms' for a list of durations in seconds."""
    values = np.asarray(samples_s) * 1e3
    return f"p50 {np.percentile(values, 50):.3f} ms, p99 {np.percentile(values, 99):.3f} ms (n={len(values)})"


def bench_actor(model: Path, calls: int) -> None:
    """Batch-1 latency of the TorchScript actor and of the full handler."""
    policy = load_policy(model)
    request = reference_request()
    costmap = Costmap(reference_costmap(), request.costmap_resolution, request.costmap_origin_x, request.costmap_origin_y)
    past = (costmap,) * (policy.spec.history_frames - 1)
    obs = build_observation(costmap, (request.robot_x, request.robot_y, request.robot_yaw), (request.goal_x, request.goal_y), (0.3, 0.0), policy.spec, past)
    image = torch.from_numpy(obs.image[None])
    vector = torch.from_numpy(obs.vector[None])
    times = []
    with torch.no_grad():
        for _ in range(50):
            policy.module(image, vector)
        for _ in range(calls):
            t0 = time.perf_counter()
            policy.module(image, vector)
            times.append(time.perf_counter() - t0)
    print(f"actor inference, batch 1, {torch.get_num_threads()} thread(s): {percentiles_ms(times)}")
    handler = SacCommandHandler(policy)
    times = []
    for _ in range(calls):
        t0 = time.perf_counter()
        handler.compute(request)
        times.append(time.perf_counter() - t0)
    print(f"handler (validate + polar observation ({policy.observation_version}) + inference): {percentiles_ms(times)}")


def bench_round_trip(model: Path, calls: int) -> None:
    """Service round trip through rosmaster and the node process on loopback."""
    from sac_test_support.ros_loopback import ServiceLoopback

    from sac_inference.generated_service import service_types

    _, request_type, _ = service_types()
    ros_request = request_type(**vars(reference_request()))
    with ServiceLoopback(model) as loopback:
        call = loopback.proxy(persistent=True)
        for _ in range(20):
            call(ros_request)
        times = []
        for _ in range(calls):
            t0 = time.perf_counter()
            call(ros_request)
            times.append(time.perf_counter() - t0)
    print(f"service round trip on loopback (persistent connection): {percentiles_ms(times)}")


def bench_training(updates: int, threads: int, image_shape: tuple[int, int, int] = (2, 48, 30)) -> None:
    """SAC + RAD updates per second on random batches of the training shapes."""
    from sac_inference.train import SacAgent, TrainOptions

    torch.set_num_threads(threads)
    options = TrainOptions()
    agent = SacAgent(options, image_shape)
    generator = torch.Generator().manual_seed(0)
    b = options.batch_size
    batch = {
        "image": torch.rand(b, *image_shape),
        "next_image": torch.rand(b, *image_shape),
        "vector": torch.rand(b, 5),
        "next_vector": torch.rand(b, 5),
        "action": torch.rand(b, 2) * 2 - 1,
        "reward": torch.rand(b, 1),
        "terminal": torch.zeros(b, 1),
        "discount": torch.full((b, 1), options.gamma**options.n_step),
    }
    for _ in range(5):
        agent.update(batch, generator)
    t0 = time.perf_counter()
    for _ in range(updates):
        agent.update(batch, generator)
    elapsed = time.perf_counter() - t0
    print(f"training updates/s (batch {b}, image {image_shape}, {threads} threads, drq_k={options.drq_k}, drq_m={options.drq_m}): {updates / elapsed:.1f}")


def main() -> None:
    """Run the selected benchmarks."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", type=Path, default=default_model_path(), help="TorchScript model (card beside it)")
    parser.add_argument("--calls", type=int, default=1000, help="calls per latency measurement")
    parser.add_argument("--updates", type=int, default=100, help="training updates to time")
    parser.add_argument("--training-threads", type=int, default=2, help="torch threads for the training measurement")
    parser.add_argument("--skip-ros", action="store_true", help="skip the ROS round trip")
    parser.add_argument("--skip-training", action="store_true", help="skip the training measurement")
    args = parser.parse_args()
    torch.set_num_threads(1)
    print(f"torch {torch.__version__}, {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}")
    bench_actor(args.model, args.calls)
    if not args.skip_ros:
        if shutil.which("rosmaster") is None:
            print("service round trip: skipped (rosmaster not installed)")
        else:
            bench_round_trip(args.model, args.calls)
    if not args.skip_training:
        bench_training(args.updates, args.training_threads, load_policy(args.model).spec.image_shape)


if __name__ == "__main__":
    main()
