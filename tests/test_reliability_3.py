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


# -- 2. time limits are data: a finite positive number, or inf/none --------------------

FOUR_BAR = ROOT / "mechanisms" / "four-bar-equal-links.yaml"


@pytest.mark.parametrize("option", ["--timeout", "--max-time"])
@pytest.mark.parametrize("value, message", [
    ("nan", "'nan' is not a finite number of seconds >= 0.1 (nor inf or none)."),
    ("-1", "'-1' is not a finite number of seconds >= 0.1 (nor inf or none)."),
    ("0", "'0' is not a finite number of seconds >= 0.1 (nor inf or none)."),
    ("1e400", "'1e400' is not a finite number of seconds >= 0.1 (nor inf or none)."),
    ("ten", "'ten' is not a number of seconds (nor inf or none)."),
])
def test_a_time_limit_that_is_no_number_of_seconds_is_bad_input(option, value, message):
    done = mmode("analyze", FOUR_BAR, option, value)
    assert done.returncode == 2
    assert done.stderr.splitlines()[-1] == f"Error: Invalid value for '{option}': {message}"


def test_the_help_says_inf_or_none_means_no_limit():
    text = " ".join(mmode("analyze", "--help").stdout.split())
    assert "Time limit in seconds for each Singular run; inf or none: no limit." in text
    assert "of a spec, or inf or none: no limit" in text


@pytest.mark.singular
@pytest.mark.parametrize("value", ["inf", "Infinity", "none", "1e308"])
def test_no_time_limit_or_a_huge_one_analyses(value):
    done = mmode("analyze", FOUR_BAR, "--format", "json", "--timeout", value,
                 "--max-time", value)
    assert done.returncode == 0, done.stderr
    assert len(json.loads(done.stdout)["modes"]) == 3  # the paper's 4-bar: three modes


# -- 3. children get their paths after '--' --------------------------------------------

@pytest.mark.singular
def test_specs_named_like_options_or_stdin_are_analysed_as_files(tmp_path):
    names = ["--help.yaml", "--wide", "-"]
    for name in names:
        (tmp_path / name).write_text(FOUR_BAR.read_text())
    done = mmode("batch", "--no-cache", "--format", "json", "-q", "--", *names, cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    rows = {r["spec"]: (r["status"], r["summary"]["modes"]) for r in json.loads(done.stdout)["results"]}
    assert rows == {name: ("ok", 3) for name in names}
