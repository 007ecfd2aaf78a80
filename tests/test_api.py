"""The Python API (mmode.analyze) as a notebook uses it; expected values from the
paper (Sec. 3.2: the 4-bar with equal links has three 1-dimensional modes meeting at
three singular points)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import mmode
from mmode.errors import BadOption, SpecError

ROOT = Path(__file__).resolve().parents[1]
FOUR_BAR = ROOT / "mechanisms" / "four-bar-equal-links.yaml"
CIRCLE_AND_LINE = {"name": "a circle and a line through its centre",
                   "variables": ["x", "y"],
                   "equations": ["x^2 + y^2 - 1", "x - y"]}


@pytest.mark.singular
def test_analyze_a_path_gives_the_papers_four_bar():
    result = mmode.analyze(FOUR_BAR)
    assert result.status == "ok" and result.complete and result.exit_status == 0
    assert [m.dimension for m in result.report.modes] == [1, 1, 1]
    assert len(result.report.singular_points) == 3
    data = result.to_json()
    assert data["schema_version"] == 1 and len(data["transition_graph"]["nodes"]) == 3
    html = result._repr_html_()
    assert "<h1>mmode: 4-bar linkage with equal links</h1>" in html
    assert "<html" not in html and "<style" in html  # a fragment with its styles
    assert repr(result) == ("<mmode.Analysis '4-bar linkage with equal links': ok, 3 modes, "
                            "3 singular points>")


@pytest.mark.singular
def test_analyze_a_mapping_and_yaml_text():
    # two points (±1/√2, ±1/√2): a 0-dimensional c-space of two real points, one prime
    from_mapping = mmode.analyze(CIRCLE_AND_LINE)
    assert [m.dimension for m in from_mapping.report.modes] == [0]
    text = "name: t\nvariables: [x, y]\nequations: ['x^2 + y^2 - 1', 'x - y']\n"
    assert [m.dimension for m in mmode.analyze(text).report.modes] == [0]
    # x = y on the circle: 2*y^2 - 1 (by hand)
    assert "x - y, 2*y^2 - 1" in from_mapping.text(width=80)


def test_a_bad_spec_raises_with_every_problem_named():
    with pytest.raises(SpecError) as e:
        mmode.analyze({"variables": ["x"], "equations": ["x +* 1"]})
    assert e.value.exit_code == 2
    assert "<mapping>" in str(e.value)


@pytest.mark.parametrize("value, why", [
    (float("nan"), "nan is not a finite number of seconds >= 0.1 (nor inf or none)"),
    (0, "0 is not a finite number of seconds >= 0.1 (nor inf or none)"),
    (-1, "-1 is not a finite number of seconds >= 0.1 (nor inf or none)"),
    (0.01, "0.01 is not a finite number of seconds >= 0.1 (nor inf or none)"),
    ("ten", "'ten' is not a number of seconds (nor inf or none)"),
    (True, "True is not a number of seconds (nor inf or none)")])
def test_a_bad_time_limit_is_bad_input_as_on_the_command_line(value, why):
    with pytest.raises(BadOption) as e:
        mmode.analyze(FOUR_BAR, timeout=value)
    assert str(e.value) == f"timeout: {why}"


def test_the_api_reads_limits_as_the_cli_does():
    from mmode.singular.limits import NO_LIMIT_SECONDS, time_limit
    # no limit, and limits past what the OS arithmetic takes (1e308 overflowed it)
    assert time_limit(float("inf"), NO_LIMIT_SECONDS) == NO_LIMIT_SECONDS
    assert time_limit(1e308, NO_LIMIT_SECONDS) == NO_LIMIT_SECONDS
    assert time_limit("none", None) is None and time_limit(None, None) is None
    assert time_limit("2.5", None) == 2.5


def test_import_mmode_is_cheap_and_the_api_is_lazy():
    code = "import sys, mmode; print('mmode.api' in sys.modules, mmode.__version__)"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       timeout=60)
    assert r.stdout.split() == ["False", mmode.__version__]
    assert mmode.analyze is mmode.api.analyze


def test_without_matplotlib_the_page_says_what_to_install():
    # an installation to complete, not a bug to report (matplotlib is a dependency,
    # but a user's environment may still lack it)
    report = ROOT / "tests" / "golden" / "planes-meeting-in-a-line" / "recorded" / "report.json"
    code = ("import sys; sys.modules['matplotlib'] = None; "
            f"sys.argv = ['mmode', 'report', {str(report)!r}, '--format', 'html']; "
            "from mmode.entry import main; main()")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    assert ("no figures: the pictures need matplotlib, which is not installed here: "
            "pip install matplotlib") in r.stdout
    assert "please report" not in r.stdout


def test_an_int_past_the_floats_or_python_digit_groups_are_no_time_limit():
    from mmode.singular.limits import time_limit
    for value in (10**400, "1_000"):
        with pytest.raises(ValueError):
            time_limit(value, None)
