#!/usr/bin/env python3
"""One nav_sim episode through the sanitized hlp_core: the DWA planner (dwa_core) or the hybrid (hlp_core.hybrid).

Run by tools/run_sanitized.sh with the sanitizer runtime preloaded. Exits 1 when hlp_core was
imported from elsewhere or the AddressSanitizer runtime is not loaded (the run would prove
nothing), when the episode ended in "failure" (an error inside the simulator or the planner), or,
with ``--planner hybrid``, when fewer than ``--min-sac-cycles`` cycles were SAC's (the core's SAC
path would not have run); a sanitizer report aborts the process itself.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--expect-module-under", type=Path, required=True, help="folder the sanitized hlp_core lies in")
    parser.add_argument("--scenario", default="C2", help="scenario name or barn:<world>")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--planner", choices=("dwa", "hybrid"), default="dwa")
    parser.add_argument("--time-limit", type=float, default=None, help="simulated seconds (default: the scenario's)")
    parser.add_argument("--min-sac-cycles", type=int, default=1, help="hybrid: SAC cycles the episode must have")
    args = parser.parse_args(argv)

    import dwa_core
    import hlp_core
    import hlp_core.hybrid

    from nav_sim.batch import BatchRunner, Job

    module_file = Path(hlp_core.__file__).resolve()
    modules = (("hlp_core", module_file), ("dwa_core", Path(dwa_core.__file__).resolve()),
               ("hlp_core.hybrid", Path(getattr(hlp_core.hybrid, "__file__", None) or module_file).resolve()))
    for name, imported in modules:
        if args.expect_module_under.resolve() not in imported.parents:
            print(f"{name} was imported from {imported}, not from the sanitized build under {args.expect_module_under}")
            return 1
    if "libasan" not in Path("/proc/self/maps").read_text():
        print("the AddressSanitizer runtime is not loaded in this process (LD_PRELOAD it)")
        return 1
    started = time.monotonic()
    overrides = {"time_limit": args.time_limit} if args.time_limit else {}
    result = BatchRunner().run(Job(args.scenario, args.planner, args.seed, overrides=overrides))
    modes = Counter(result.trace.modes) if result.trace is not None else Counter()
    print(f"{args.planner} on {args.scenario} seed {args.seed}: {result.outcome} after {result.time:.1f} s simulated, "
          f"{time.monotonic() - started:.1f} s wall ({result.message or 'no message'}); cycles by mode "
          f"{dict(sorted(modes.items()))}; hlp_core from {module_file}")
    if result.outcome == "failure":
        return 1
    if args.planner == "hybrid" and modes["sac"] < args.min_sac_cycles:
        print(f"only {modes['sac']} SAC cycles (wanted at least {args.min_sac_cycles}): the core's SAC path did not run")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
