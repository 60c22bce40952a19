#!/usr/bin/env python3
"""One nav_sim episode with the DWA planner, checking that hlp_core (behind dwa_core) is the sanitized build.

Run by tools/run_sanitized.sh with the sanitizer runtime preloaded. Exits 1 when hlp_core was
imported from elsewhere or the AddressSanitizer runtime is not loaded (the run would prove
nothing), or when the episode ended in "failure" (an error inside the simulator or the planner);
a sanitizer report aborts the process itself.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--expect-module-under", type=Path, required=True, help="folder the sanitized hlp_core lies in")
    parser.add_argument("--scenario", default="C2", help="scenario name or barn:<world>")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)

    import dwa_core
    import hlp_core

    from nav_sim.batch import BatchRunner, Job

    module_file = Path(hlp_core.__file__).resolve()
    for name, imported in (("hlp_core", module_file), ("dwa_core", Path(dwa_core.__file__).resolve())):
        if args.expect_module_under.resolve() not in imported.parents:
            print(f"{name} was imported from {imported}, not from the sanitized build under {args.expect_module_under}")
            return 1
    if "libasan" not in Path("/proc/self/maps").read_text():
        print("the AddressSanitizer runtime is not loaded in this process (LD_PRELOAD it)")
        return 1
    started = time.monotonic()
    result = BatchRunner().run(Job(args.scenario, "dwa", args.seed))
    print(f"{args.scenario} seed {args.seed}: {result.outcome} after {result.time:.1f} s simulated, "
          f"{time.monotonic() - started:.1f} s wall ({result.message or 'no message'}); hlp_core from {module_file}")
    return 1 if result.outcome == "failure" else 0


if __name__ == "__main__":
    sys.exit(main())
