"""Tests of tools/test_summary.py: the one summary line CI reads."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[3]
spec = importlib.util.spec_from_file_location("test_summary", REPO / "tools" / "test_summary.py")
test_summary = importlib.util.module_from_spec(spec)
sys.modules["test_summary"] = test_summary
spec.loader.exec_module(test_summary)

GTEST = """<?xml version="1.0"?><testsuites><testsuite name="A">
<testcase name="ok1" classname="A" status="run" result="completed"/>
<testcase name="ok2" classname="A" status="run" result="completed"/>
<testcase name="bad" classname="A" status="run" result="completed"><failure message="x"/></testcase>
<testcase name="off" classname="A" status="notrun" result="suppressed"/>
</testsuite></testsuites>"""
PYTEST = """<?xml version="1.0"?><testsuites><testsuite name="pytest">
<testcase classname="t" name="a"/><testcase classname="t" name="b"><skipped message="no"/></testcase>
<testcase classname="t" name="c"><error message="boom"/></testcase></testsuite></testsuites>"""
ROSTEST_OK = """<?xml version="1.0"?><testsuite tests="1"><testcase classname="rostest.runner.RosTest" name="t"/></testsuite>"""
ROSTEST_BAD = """<?xml version="1.0"?><testsuite tests="1"><testcase classname="rostest.runner.RosTest" name="t"><failure message="node died"/></testcase></testsuite>"""


@pytest.fixture
def results(tmp_path: Path) -> Path:
    (tmp_path / "gtest-a.xml").write_text(GTEST)
    (tmp_path / "pytest.xml").write_text(PYTEST)
    (tmp_path / "rostest-ok.xml").write_text(ROSTEST_OK)
    return tmp_path


def test_counts_every_kind_and_treats_skips_as_failures(results: Path) -> None:
    s = test_summary.summarise([results])
    assert s.passed == 3  # ok1, ok2, a; the passing rostest wrapper is not counted again
    assert len(s.failed) == 4  # bad, off (not run), b (skipped), c (error)
    assert s.line() == "3 passed, 4 failed"
    assert not s.ok


def test_failing_rostest_wrapper_counts_as_a_failure(tmp_path: Path) -> None:
    (tmp_path / "rostest-bad.xml").write_text(ROSTEST_BAD)
    (tmp_path / "gtest-a.xml").write_text(GTEST.replace('<failure message="x"/>', "").replace('status="notrun" result="suppressed"', ""))
    s = test_summary.summarise([tmp_path])
    assert s.line() == "4 passed, 1 failed"


def test_unreadable_file_and_empty_run_fail(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert test_summary.main([str(tmp_path)]) == 1  # nothing ran
    assert capsys.readouterr().out.strip().splitlines()[-1] == "0 passed, 0 failed"
    (tmp_path / "broken.xml").write_text("<testsuite")
    assert test_summary.main([str(tmp_path), "--extra-failure", "runner crashed"]) == 1
    out = capsys.readouterr().out.strip().splitlines()
    assert out[-1] == "0 passed, 2 failed"
    assert any("runner crashed" in line for line in out)


def test_all_green_exits_zero(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "pytest.xml").write_text(PYTEST.replace('<skipped message="no"/>', "").replace('<error message="boom"/>', ""))
    assert test_summary.main([str(tmp_path)]) == 0
    assert capsys.readouterr().out.strip().splitlines()[-1] == "3 passed, 0 failed"


def test_tests_the_build_could_not_register_are_listed_as_not_run(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "pytest.xml").write_text(PYTEST.replace('<skipped message="no"/>', "").replace('<error message="boom"/>', ""))
    not_run = tmp_path / "not_run.txt"
    not_run.write_text("test/ros/x.test: needs the real move_base\n\n")
    assert test_summary.main([str(tmp_path), "--not-run", str(not_run)]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    # Never counted as passed, and the last line stays exactly "N passed, N failed" (CI reads it).
    assert out[-1] == "3 passed, 0 failed"
    assert out[-2] == "1 not run (neither passed nor failed)"
    assert "NOT RUN: test/ros/x.test: needs the real move_base" in out
    assert test_summary.main([str(tmp_path), "--not-run", str(tmp_path / "absent.txt")]) == 0
    assert capsys.readouterr().out.strip().splitlines()[-1] == "3 passed, 0 failed"
