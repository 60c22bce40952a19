#!/usr/bin/env python3
"""Write a JUnit XML file of named cases, each passed or failed with a message (for test_summary.py)."""

from __future__ import annotations

import argparse
import sys
import xml.etree.ElementTree as ET


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("path", help="XML file to write")
    parser.add_argument("--case", nargs=2, action="append", default=[], metavar=("NAME", "FAILURE"),
                        help="one case; FAILURE empty means it passed")
    parser.add_argument("--suite", default="sanitize")
    args = parser.parse_args(argv)
    failures = sum(1 for _, failure in args.case if failure)
    suite = ET.Element("testsuite", name=args.suite, tests=str(len(args.case)), failures=str(failures))
    for name, failure in args.case:
        case = ET.SubElement(suite, "testcase", classname=args.suite, name=name)
        if failure:
            ET.SubElement(case, "failure", message=failure)
    ET.ElementTree(suite).write(args.path, encoding="utf-8", xml_declaration=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
