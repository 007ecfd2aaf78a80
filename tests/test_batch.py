"""mmode batch and mmode check: many specs, expectations compared, JUnit, the cache."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from conftest import FIXTURES, ROOT
from mmode.batch.run import BatchOptions, SpecResult, cache_key, exit_status, find_specs
from mmode.cli import run_batch_command

SLIDER_CRANK = ROOT / "mechanisms" / "slider-crank-two-circles.yaml"
FOUR_BAR = ROOT / "mechanisms" / "four-bar-equal-links.yaml"


def mmode(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "mmode", *map(str, args)],
                          capture_output=True, text=True, timeout=600, **kwargs)


@pytest.fixture
def paper(tmp_path):
    """The paper's two mechanisms in a folder of their own."""
    folder = tmp_path / "specs"
    folder.mkdir()
    for spec in (SLIDER_CRANK, FOUR_BAR):
        shutil.copy(spec, folder / spec.name)
    return folder


@pytest.mark.singular
def test_check_passes_on_the_paper_and_fails_with_a_diff_when_an_expectation_changes(
        paper, tmp_path):
    junit = tmp_path / "out.xml"
    r = mmode("check", paper, "--junit", junit, "--no-cache", "--quiet")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "2 of 2 ok" in r.stdout and r.stderr == ""
    suite = ET.parse(junit).getroot().find("testsuite")
    assert suite.get("tests") == "2" and suite.get("failures") == "0"

    spec = paper / SLIDER_CRANK.name
    spec.write_text(spec.read_text().replace("  modes: 2\n", "  modes: 3\n", 1))
    r = mmode("check", paper, "--junit", junit, "--no-cache", "--quiet")
    assert r.returncode == 5
    assert f"{spec}: modes: expected 3, got 2\n" in r.stdout
    assert "1 of 2 ok" in r.stdout
    suite = ET.parse(junit).getroot().find("testsuite")
    assert suite.get("failures") == "1"
    (failure,) = suite.iter("failure")
    assert failure.get("message") == "1 expectations differ"
    assert failure.text == "modes: expected 3, got 2"


@pytest.mark.singular
def test_a_bad_spec_is_reported_while_the_others_go_on(paper, tmp_path, capsys):
    shutil.copy(FIXTURES / "undefined-symbol.yaml", paper / "undefined-symbol.yaml")
    out_dir = tmp_path / "results"
    status = run_batch_command([paper], no_cache=True, quiet=True, out_dir=out_dir,
                               output_format="json")
    assert status == 2
    results = {r["spec"].rsplit("/", 1)[1]: r
               for r in json.loads(capsys.readouterr().out)["results"]}
    assert results["undefined-symbol.yaml"]["status"] == "bad-input"
    assert "undefined symbol 'z'" in results["undefined-symbol.yaml"]["message"]
    assert results["slider-crank-two-circles.yaml"]["status"] == "ok"
    assert results["slider-crank-two-circles.yaml"]["summary"] == {
        "modes": 2, "dof": [1, 1], "singular_points": 2, "tangential_meetings": 2}  # paper
    assert sorted(p.name for p in out_dir.iterdir()) == [
        "four-bar-equal-links.json", "slider-crank-two-circles.json"]  # nothing half-written
    report = json.loads((out_dir / "four-bar-equal-links.json").read_text())
    assert len(report["modes"]) == 3 and report["schema_version"] == 1  # the paper's 3 modes


def _environments() -> dict[int, dict[bytes, bytes]]:
    """The environment of every live process (a zombie's reads empty)."""
    found = {}
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/environ", "rb") as f:
                found[int(pid)] = dict(e.split(b"=", 1) for e in f.read().split(b"\0") if b"=" in e)
        except OSError:
            continue
    return found


def _analyses_of(batch: int) -> set[int]:
    """The live analyses of the batch process ``batch`` (they carry MMODE_BATCH)."""
    return {pid for pid, env in _environments().items()
            if env.get(b"MMODE_BATCH") == str(batch).encode()}


def _left_behind(batch: int, analyses: set[int]) -> set[int]:
    """Once the batch is gone: its analyses still alive, and the Singular processes of
    ``analyses`` (MMODE_PARENT). Only this batch's: another pytest-xdist worker may be
    killing an mmode of its own meanwhile."""
    parents = {str(a).encode() for a in analyses}
    return {pid for pid, env in _environments().items()
            if env.get(b"MMODE_BATCH") == str(batch).encode()
            or env.get(b"MMODE_PARENT") in parents}


@pytest.mark.singular
@pytest.mark.slow
def test_a_batch_killed_midway_recomputes_only_what_had_not_finished(paper, tmp_path):
    shutil.copy(FIXTURES / "slow-dense-system.yaml", paper / "z-slow-dense-system.yaml")
    cache = tmp_path / "cache"
    proc = subprocess.Popen([sys.executable, "-m", "mmode", "batch", str(paper), "--jobs", "1",
                             "--cache-dir", str(cache), "--timeout", "300"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while len(list(cache.glob("*/*.json"))) < 2 and time.monotonic() < deadline:
        time.sleep(0.1)
    assert len(list(cache.glob("*/*.json"))) == 2, "the two quick specs did not finish"
    time.sleep(1.0)  # the slow one is computing
    analyses = _analyses_of(proc.pid)
    assert analyses, "the slow spec's analysis is not running"
    proc.send_signal(signal.SIGTERM)
    proc.communicate(timeout=30)
    assert proc.returncode == 128 + signal.SIGTERM
    time.sleep(2.0)
    assert _left_behind(proc.pid, analyses) == set()

    r = mmode("batch", paper, "--jobs", "1", "--cache-dir", cache, "--timeout", "2",
              "--format", "json", "--quiet")
    results = {x["spec"].rsplit("/", 1)[1]: x for x in json.loads(r.stdout)["results"]}
    assert results["four-bar-equal-links.yaml"]["cached"] is True
    assert results["slider-crank-two-circles.yaml"]["cached"] is True
    assert results["z-slow-dense-system.yaml"]["cached"] is False
    assert results["z-slow-dense-system.yaml"]["status"] == "timeout"
    assert r.returncode == 4


def test_the_cache_key_ignores_layout_and_expectations_but_not_equations(tmp_path):
    a, b, c = tmp_path / "a.yaml", tmp_path / "b.yaml", tmp_path / "c.yaml"
    a.write_text("name: t\nvariables: [x, y]\nequations: [x^2 + y^2 - 1]\n")
    b.write_text("equations:\n  - 'y**2 + x*x - 1'\nvariables: [x, y]\nname: t\n"
                 "expected: {modes: 1}\n")
    c.write_text("name: t\nvariables: [x, y]\nequations: [x^2 + y^2 - 2]\n")
    options = BatchOptions()
    assert cache_key(a, options, "S") == cache_key(b, options, "S")
    assert cache_key(a, options, "S") != cache_key(c, options, "S")
    assert cache_key(a, options, "S") != cache_key(a, options, "another Singular")
    assert cache_key(a, BatchOptions(multiplicity="modular"), "S") != cache_key(a, options, "S")


def test_the_batch_exits_with_its_most_severe_status(tmp_path):
    def result(code):
        return SpecResult(tmp_path / "x.yaml", "?", code, 0.0)
    assert exit_status([]) == 0
    assert exit_status([result(0), result(4)]) == 4
    assert exit_status([result(4), result(5), result(0)]) == 5
    assert exit_status([result(5), result(2)]) == 2
    assert exit_status([result(2), result(3)]) == 3
    assert exit_status([result(3), result(1)]) == 1


def test_folders_give_their_yaml_files_once_each(tmp_path):
    (tmp_path / "sub").mkdir()
    for name in ("b.yaml", "a.yml", "sub/c.yaml", "notes.txt", "schema.json"):
        (tmp_path / name).write_text("")
    assert [p.relative_to(tmp_path).as_posix()
            for p in find_specs([tmp_path, tmp_path / "b.yaml", tmp_path / "sub"])] == [
        "a.yml", "b.yaml", "sub/c.yaml"]


def test_no_spec_in_the_folder_is_bad_input(tmp_path, capsys):
    assert run_batch_command([tmp_path]) == 2
    assert capsys.readouterr().err == f"mmode: no spec files (*.yaml, *.yml) in {tmp_path}\n"


def test_only_complete_reports_are_cached():
    from mmode.batch.run import complete
    ok = {"status": "ok", "message": None, "not_computed": [], "singular_points": [
        {"intersection_multiplicities": [{"modular_primes": [31991, 31873], "confirmed": True}]}]}
    assert complete(ok)
    assert not complete(dict(ok, status="timeout"))
    assert not complete(dict(ok, message="the real-points certificate failed: ..."))
    assert not complete(dict(ok, not_computed=["whether V1 has real points (...)"]))
    unconfirmed = {"intersection_multiplicities": [{"modular_primes": [31991, 31873],
                                                    "confirmed": None}]}
    assert not complete(dict(ok, singular_points=[unconfirmed]))


def test_two_specs_of_one_name_are_refused_with_out(tmp_path, capsys):
    for folder in ("a", "b"):
        (tmp_path / folder).mkdir()
        shutil.copy(FOUR_BAR, tmp_path / folder / "x.yaml")
    assert run_batch_command([tmp_path / "a", tmp_path / "b"], out_dir=tmp_path / "out") == 2
    assert capsys.readouterr().err == (
        f"mmode: --out: {tmp_path / 'a' / 'x.yaml'} and {tmp_path / 'b' / 'x.yaml'} would "
        "both be written to x.json: rename one, or run them apart\n")


@pytest.mark.singular
def test_names_are_escaped_the_junit_parses_and_reports_are_readable(tmp_path, capsys):
    folder = tmp_path / "specs"
    folder.mkdir()
    hostile = folder / "x\x1b]0;pwned\x07\x01.yaml"
    hostile.write_text("name: t\nvariables: [x]\nequations: [y]\n")  # undefined y
    shutil.copy(FOUR_BAR, folder / "four-bar.yaml")
    junit, out_dir = tmp_path / "j.xml", tmp_path / "out"
    old = os.umask(0o022)
    try:
        status = run_batch_command([folder], junit=junit, out_dir=out_dir, quiet=True,
                                   no_cache=True)
    finally:
        os.umask(old)
    assert status == 2
    text = capsys.readouterr().out
    assert "\x1b" not in text and "\x07" not in text and "\x01" not in text
    assert "x\\x1b]0;pwned\\x07\\x01.yaml" in text
    ET.parse(junit)  # well-formed XML
    assert (out_dir / "four-bar.json").stat().st_mode & 0o777 == 0o644


@pytest.mark.singular
def test_a_report_from_the_cache_names_its_own_spec(tmp_path, capsys):
    for name in ("one", "two"):
        (tmp_path / name).mkdir()
        shutil.copy(FOUR_BAR, tmp_path / name / f"{name}.yaml")
    cache = tmp_path / "cache"
    assert run_batch_command([tmp_path / "one"], cache_dir=cache, quiet=True) == 0
    capsys.readouterr()
    assert run_batch_command([tmp_path / "two"], cache_dir=cache, quiet=True,
                             out_dir=tmp_path / "out", output_format="json") == 0
    (result,) = json.loads(capsys.readouterr().out)["results"]
    assert result["cached"] is True
    report = json.loads((tmp_path / "out" / "two.json").read_text())
    assert report["mechanism"]["file"] == str(tmp_path / "two" / "two.yaml")


def test_an_incomplete_or_bad_input_child_keeps_its_report_and_its_status():
    from mmode.batch.run import child_result, exit_status
    report = json.dumps({"status": "incomplete", "modes": []})
    incomplete = child_result(Path("a.yaml"), 6, report, "mmode: 1 thing not computed\n", 1.0)
    assert (incomplete.status, incomplete.exit_code) == ("incomplete", 6)
    assert incomplete.report == {"status": "incomplete", "modes": []}
    partial = child_result(Path("b.yaml"), 2, json.dumps({"status": "bad-input"}),
                           "mmode: b.yaml:3:13: rotations[0]: ...\n", 1.0)
    assert (partial.status, partial.exit_code, partial.report) == \
        ("bad-input", 2, {"status": "bad-input"})
    # a bug outranks an incomplete analysis; an incomplete one outranks ok
    internal = child_result(Path("c.yaml"), 1, "", "mmode: internal error: X\n", 1.0)
    ok = child_result(Path("d.yaml"), 0, json.dumps({"status": "ok"}), "", 1.0)
    assert exit_status([incomplete, internal]) == 1
    assert exit_status([ok, incomplete]) == 6
    assert exit_status([incomplete, child_result(Path("e.yaml"), 4, "{}", "", 1.0)]) == 4
    assert child_result(Path("f.yaml"), 0, "[]", "", 1.0).status == "internal-error"


def test_the_cache_key_holds_the_declared_symmetries(tmp_path):
    from mmode.batch.run import BatchOptions, cache_key
    plain = tmp_path / "a.yaml"
    plain.write_text("name: t\nvariables: [x, y]\nequations: ['(x^2+y^2-1)*(x^2+2*y^2-1)']\n")
    declared = tmp_path / "b.yaml"
    declared.write_text(plain.read_text() + "symmetries: ['(x y)']\n")
    options = BatchOptions()
    assert cache_key(plain, options, "S") != cache_key(declared, options, "S")
