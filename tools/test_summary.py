#!/usr/bin/env python3
"""Sum JUnit-style XML results of every test kind into one line: ``N passed, N failed``.

Reads gtest, pytest and rosunit result files under the given folders. rostest writes a
wrapper file per launch (``rostest-*.xml``) that only says whether the test node ran; its
passing cases are not counted again (the node's own ``rosunit-*.xml`` holds the real cases),
but a failing or erroring wrapper (node crashed, timed out, never reported) counts as a failure.
A skipped test counts as failed: every test must run. Tests the build could not register (a
rostest that needs the real move_base in a build against the bundled nav stack subset) are named
in ``--not-run`` files, one ``test: reason`` per line; they are listed and counted as not run,
never as passed.

Exit status: 0 when something ran and nothing failed, 1 otherwise.
"""

from __future__ import annotations

import argparse
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Summary:
    """Counts and names of the cases read so far."""

    passed: int = 0
    failed: list[str] = field(default_factory=list)
    unreadable: list[str] = field(default_factory=list)
    not_run: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return self.passed > 0 and not self.failed and not self.unreadable

    def line(self) -> str:
        """The last line of a test run, exactly ``N passed, N failed`` (tests not run are listed above it)."""
        return f"{self.passed} passed, {len(self.failed) + len(self.unreadable)} failed"


def case_outcome(case: ET.Element) -> str:
    """'passed', 'failed' or 'skipped' for one <testcase> element (gtest, pytest or rosunit)."""
    if case.find("failure") is not None or case.find("error") is not None:
        return "failed"
    if case.find("skipped") is not None:
        return "skipped"
    if case.get("status") == "notrun" or case.get("result") in ("skipped", "suppressed"):
        return "skipped"
    return "passed"


def add_file(summary: Summary, path: Path) -> None:
    """Add the cases of one result file to the summary."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as exc:
        summary.unreadable.append(f"{path}: unreadable result file ({exc})")
        return
    is_rostest_wrapper = path.name.startswith("rostest-")
    cases = list(root.iter("testcase"))
    if not cases and not is_rostest_wrapper:
        summary.unreadable.append(f"{path}: no test cases in result file")
    for case in cases:
        name = f"{path.name}::{case.get('classname', '')}.{case.get('name', '')}"
        outcome = case_outcome(case)
        if outcome == "passed":
            if not is_rostest_wrapper:
                summary.passed += 1
        elif outcome == "skipped":
            summary.failed.append(f"{name} (skipped: every test must run)")
        else:
            summary.failed.append(name)


def summarise(folders: list[Path]) -> Summary:
    """Summary of every *.xml result file below the folders."""
    summary = Summary()
    for folder in folders:
        for path in sorted(folder.rglob("*.xml")):
            add_file(summary, path)
    return summary


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+", type=Path, help="folders holding JUnit XML result files")
    parser.add_argument(
        "--extra-failure",
        action="append",
        default=[],
        metavar="REASON",
        help="count one more failure that left no result file (e.g. a runner that crashed)",
    )
    parser.add_argument(
        "--not-run",
        action="append",
        default=[],
        type=Path,
        metavar="FILE",
        help="a file naming tests this build could not register, one 'test: reason' per line (absent: none)",
    )
    args = parser.parse_args(argv)
    summary = summarise(args.folders)
    summary.unreadable.extend(args.extra_failure)
    for path in args.not_run:
        if path.is_file():
            summary.not_run.extend(line.strip() for line in path.read_text().splitlines() if line.strip())
    for name in summary.not_run:
        print(f"NOT RUN: {name}")
    if summary.not_run:
        print(f"{len(summary.not_run)} not run (neither passed nor failed)")
    for name in summary.failed + summary.unreadable:
        print(f"FAILED: {name}")
    print(summary.line())
    return 0 if summary.ok else 1


if __name__ == "__main__":
    sys.exit(main())
