"""Reliability, round three (issue 23): every formatter bounded, options validated as
data, children given their paths after '--', a batch that loses nothing, a cache that
cannot decide a verdict, Singular's output and processes under control."""

import json
import subprocess
import sys

import pytest

from conftest import FIXTURES, ROOT
from mmode.report.terminal import _wrap_items

REPORTS = FIXTURES / "reports"
HUGE = "1" + "0" * 120  # 10^120: 121 digits, longer than any terminal line


def mmode(*args, timeout=60, **kwargs):
    """mmode in a process of its own, so that a hang is a failed test, not a stuck run."""
    return subprocess.run([sys.executable, "-m", "mmode", *map(str, args)], capture_output=True,
                          text=True, timeout=timeout, **kwargs)


def report_with_generators(tmp_path, generators):
    data = json.loads((REPORTS / "four-bar-equal-links.json").read_text())
    data["modes"][0]["generators"] = generators
    path = tmp_path / "report.json"
    path.write_text(json.dumps(data))
    return path


# -- 1. wrapping always makes progress -------------------------------------------------

@pytest.mark.parametrize("text, width, lines", [
    # the term after the sign is longer than the line: it stands alone, once
    (f"x - {HUGE}*y", 100, ["x", f"  - {HUGE}*y"]),
    # ... and what follows it goes on
    (f"x - {HUGE}*y + z", 100, ["x", f"  - {HUGE}*y", "  + z"]),
    (f"{HUGE}*y + x", 30, [f"{HUGE}*y", "  + x"]),
    # a generator without a sign is never cut
    (HUGE, 30, [HUGE]),
    # short items still share a line
    ("a + b, c - d, e", 10, ["a + b,", "c - d, e"]),
])
def test_a_term_longer_than_the_line_stands_alone(text, width, lines):
    assert _wrap_items(text, width) == lines


def test_the_terminal_report_of_a_121_digit_coefficient_ends(tmp_path):
    report = report_with_generators(tmp_path, [f"x - {HUGE}*y", "c2 - 1"])
    done = mmode("report", report, timeout=20)
    assert done.returncode == 0, done.stderr
    assert [line.strip() for line in done.stdout.splitlines()].count(f"- {HUGE}*y,") == 1
