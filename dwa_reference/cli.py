"""Check the DWA core against reference outputs of the ROS DWA planner.

Reads a JSON-lines file of planning states with the outputs the real planner gave (the format of
fixtures/dwa_reference/cases.jsonl), runs every state through the `dwa_core` module and prints one line per
mismatch and a last line `matched M of N`. Exit status 0 when every case matches, 1 otherwise, 2 when the
file or the module is missing.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from dwa_reference.cases import default_fixture_path, load_dwa_core, read_cases
from dwa_reference.compare import CaseCheck, check_case


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "cases",
        nargs="?",
        type=Path,
        default=None,
        help="JSON-lines reference file (default: $HLP_SHARED_DIR/fixtures/dwa_reference/cases.jsonl)",
    )
    parser.add_argument("--id", action="append", default=[], help="check only this case id (repeatable)")
    parser.add_argument("--quiet", action="store_true", help="print only the last line")
    args = parser.parse_args(argv)
    path = args.cases if args.cases is not None else default_fixture_path()
    if not path.is_file():
        print(f"error: reference file {path} does not exist", file=sys.stderr)
        return 2
    try:
        dwa_core = load_dwa_core()
    except ImportError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    matched = 0
    total = 0
    for case in read_cases(path):
        if args.id and case.get("id") not in args.id:
            continue
        total += 1
        try:
            check = check_case(dwa_core, case)
        except (KeyError, ValueError, TypeError) as error:
            check = CaseCheck(str(case.get("id", "?")), [f"cannot run the case: {error!r}"])
        if check.matched:
            matched += 1
        elif not args.quiet:
            for mismatch in check.mismatches:
                print(f"{check.case_id}: {mismatch}")
    print(f"matched {matched} of {total}")
    return 0 if matched == total else 1
