"""Shared measurements of the soak scripts: resident memory of a process, latency windows."""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np


def resident_kib(pid: int | None = None) -> int:
    """Resident set size (KiB) of a process (this one by default), from /proc/<pid>/status."""
    path = f"/proc/{pid if pid is not None else os.getpid()}/status"
    with open(path) as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError(f"no VmRSS line in {path}")


@dataclass
class WindowStats:
    """Latency percentiles of one window of consecutive calls."""

    first: int
    count: int
    p50_ms: float
    p99_ms: float


def latency_windows(latencies_s: np.ndarray, windows: int, skip: int) -> list[WindowStats]:
    """Split the calls after the first ``skip`` into ``windows`` equal windows; p50/p99 of each."""
    rest = latencies_s[skip:]
    out = []
    for index, chunk in enumerate(np.array_split(rest, windows)):
        if chunk.size:
            ms = chunk * 1e3
            out.append(WindowStats(skip + index * (rest.size // windows), int(chunk.size), float(np.percentile(ms, 50)), float(np.percentile(ms, 99))))
    return out


def drift(values: list[float]) -> float:
    """Relative change of the last third's median over the first third's median (0.1 = 10 % slower)."""
    third = max(1, len(values) // 3)
    first, last = float(np.median(values[:third])), float(np.median(values[-third:]))
    return last / first - 1.0 if first > 0 else float("inf")
