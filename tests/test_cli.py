"""The command line end to end, on the real Singular."""

import json
import os
import re
import subprocess
import sys

import pytest

from conftest import FIXTURES, ROOT
from helpers import analyze_json, run_folder
from mmode.cli import run_analyze

FOUR_BAR = ROOT / "mechanisms" / "four-bar-equal-links.yaml"


def mmode(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "mmode", *map(str, args)], capture_output=True,
                          text=True, cwd=cwd)


def test_version_and_help():
    r = mmode("--version")
    assert r.returncode == 0 and r.stdout.startswith("mmode 0.")
    r = mmode("analyze", "--help")
    assert r.returncode == 0 and "--keep-scripts" in r.stdout and "Exit status" in r.stdout


def test_bad_option_is_a_usage_error():
    r = mmode("analyze", FOUR_BAR, "--format", "xml")
    assert r.returncode == 2 and "Traceback" not in r.stderr


@pytest.mark.singular
def test_terminal_report_from_another_folder(tmp_path):
    r = mmode("analyze", FOUR_BAR, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "Motion modes (3, irreducible over Q)" in r.stdout and "Singular points (3 isolated)" in r.stdout
    assert "transversal" in r.stdout
    assert r.stderr == ""


@pytest.mark.singular
def test_markdown_report():
    r = mmode("analyze", FOUR_BAR, "--format", "markdown")
    assert r.returncode == 0
    assert r.stdout.startswith("# mmode: 4-bar linkage with equal links")
    assert "| mode | DOF | smooth | real | generators |" in r.stdout


@pytest.mark.singular
def test_kept_scripts_rerun_by_hand_give_the_same_numbers(tmp_path):
    keep = tmp_path / "scripts"
    analyze_json(FOUR_BAR, keep_scripts=keep)
    keep = run_folder(keep)
    scripts = sorted(keep.glob("*.sing"))
    # minAssChar leads the race; minAssGTZ joins only if it has not finished within
    # decompose.HEAD_START (on the 4-bar it has, unless the machine is very busy)
    names = [s.name for s in scripts if s.name != "01-decompose-minAssGTZ.sing"]
    assert names[:3] == ["01-decompose-minAssChar.sing", "02-symmetries.sing", "03-points.sing"]
    # The 4-bar's three points: one process per core, not one per point.
    point_runs = [s.name for s in scripts if re.match(r"\d+-point\d", s.name)]
    assert len(point_runs) == min(3, len(os.sched_getaffinity(0)))
    finished = [s for s in scripts if "@@MMODE_OK@@" in (keep / (s.stem + ".out")).read_text()]
    assert len(finished) >= len(scripts) - 1  # the portfolio's loser was stopped
    for script in finished:
        again = subprocess.run(["Singular", "--no-shell", "--no-rc", script.name],
                               capture_output=True, text=True, cwd=keep, timeout=120)
        results = lambda text: [l for l in text.splitlines() if l.startswith("@@R ")
                                and not re.match(r"@@R (p\d+\.)?time\.", l)]
        assert results(again.stdout) == results((keep / (script.stem + ".out")).read_text())


@pytest.mark.singular
def test_reserved_singular_names_work():
    report = analyze_json(FIXTURES / "reserved-names.yaml")
    assert report["variables"] == ["ring", "dim", "std", "minpoly", "basering", "par"]
    assert [m["dimension"] for m in report["modes"]] == [1, 1, 1]
    assert len(report["singular_points"]) == 3
    assert "basering - 1" in " ".join(report["modes"][0]["generators"] +
                                      report["modes"][1]["generators"] +
                                      report["modes"][2]["generators"])


def test_injection_is_refused_before_singular(tmp_path, capsys):
    status = run_analyze(FIXTURES / "injection-attempt.yaml", keep_scripts=tmp_path)
    err = capsys.readouterr().err
    assert status == 2
    assert "character ';' is not allowed" in err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.singular
def test_free_text_never_enters_a_script(tmp_path):
    spec = tmp_path / "spec.yaml"
    spec.write_text('name: "x\\"); system(\\"sh\\", \\"touch pwned\\"); //"\n'
                    'description: "quit;"\nvariables: [x, y]\nequations: [x^2 + y^2 - 1]\n')
    keep = tmp_path / "scripts"
    analyze_json(spec, keep_scripts=keep)
    for script in run_folder(keep).glob("*.sing"):
        text = script.read_text()
        assert "system(" not in text.replace('system("version")', "") and "quit;\"" not in text


@pytest.mark.singular
def test_results_of_high_degree_are_read_back(tmp_path):
    spec = tmp_path / "spec.yaml"
    spec.write_text("name: t\nvariables: [x, y]\nequations: ['x^64*x - y']\n")
    report = analyze_json(spec)
    assert report["modes"][0]["generators"] == ["x^65 - y"]


@pytest.mark.singular
def test_progress_goes_to_stderr_and_leaves_the_report_alone():
    plain = mmode("analyze", FOUR_BAR, "--format", "json")
    r = mmode("analyze", FOUR_BAR, "--format", "json", "--progress")
    assert r.returncode == 0
    assert json.loads(r.stdout)["modes"] == json.loads(plain.stdout)["modes"]
    lines = r.stderr.splitlines()
    assert lines[0] == "mmode: motion modes, singular loci, where modes meet ..."
    assert any(re.fullmatch(r"mmode: singular points: \d+\.\d\d s", line) for line in lines)
    assert plain.stderr == ""  # not a terminal: no progress unless asked


def test_schema_command_prints_the_schema_file():
    r = mmode("schema")
    assert r.returncode == 0
    assert r.stdout == (ROOT / "mechanisms" / "spec.schema.json").read_text()
