"""The golden cases replayed from their recordings (tests/recordings.py), without
Singular: the readers of Singular's output, the Python stages between the runs and
the report formatters must give the recorded JSON and terminal report exactly.  The
mathematics itself is checked against hand-derived facts by tests/test_golden.py,
with the real Singular."""

import json

import pytest

from recordings import GOLDEN, normalised, normalised_text, terminal_text

from mmode import analysis
from mmode.errors import SingularFailed
from mmode.report import Report
from mmode.singular import Replay, Runner, Singular
from mmode.spec import load_spec

RECORDED = sorted(p.parent.parent for p in GOLDEN.glob("*/recorded/report.json"))


def replayed(case):
    options = analysis.Options(Singular("replay"), timeout=300,
                               runner=Replay.of_recording(case / "recorded"))
    return analysis.analyze(load_spec(case / "spec.yaml"), options)


def test_every_golden_case_has_a_recording():
    assert [p.parent for p in GOLDEN.glob("*/spec.yaml")] and \
        sorted(p.parent for p in GOLDEN.glob("*/spec.yaml")) == RECORDED


@pytest.mark.parametrize("case", RECORDED, ids=lambda c: c.name)
def test_the_replayed_analysis_gives_the_recorded_reports(case):
    report = replayed(case)
    recorded = json.loads((case / "recorded" / "report.json").read_text())
    assert normalised(report.to_json()) == recorded
    assert normalised_text(terminal_text(report)) == \
        (case / "recorded" / "report.txt").read_text()


@pytest.mark.parametrize("case", RECORDED, ids=lambda c: c.name)
def test_a_recorded_report_reads_back_into_the_same_report(case):
    """mmode report's reader: the JSON a run wrote gives the same terminal report."""
    recorded = json.loads((case / "recorded" / "report.json").read_text())
    assert normalised_text(terminal_text(Report.from_json(recorded))) == \
        (case / "recorded" / "report.txt").read_text()


def test_a_step_without_a_recording_is_a_failed_step_not_a_crash(tmp_path):
    """The pipeline's one policy for a failed step: the report says which step failed
    and why (status failed; the CLI exits 3 with it), nothing is raised past it."""
    case = RECORDED[0]
    (tmp_path / "report.json").write_text((case / "recorded" / "report.json").read_text())
    options = analysis.Options(Singular("replay"), runner=Replay.of_recording(tmp_path))
    report = analysis.analyze(load_spec(case / "spec.yaml"), options)
    assert report.status == "failed"
    assert "01-decompose" in report.message and "no recorded output" in report.message
    assert report.modes == [] and report.singular_points == []


def test_a_step_failing_midway_keeps_what_the_steps_before_it_found():
    """A run that fails after the decomposition (here: the points step's recording is
    garbage) keeps the modes and says which step failed."""
    case = next(c for c in RECORDED if any(c.glob("recorded/*-points.out")))
    replay = Replay.of_recording(case / "recorded")

    def garbled(singular, script, *, step, **kw):
        if step.endswith("-points"):
            raise SingularFailed(step, "garbage in its output")
        return replay.run(singular, script, step=step, **kw)

    options = analysis.Options(Singular("replay"), runner=Runner(garbled, replay.first))
    report = analysis.analyze(load_spec(case / "spec.yaml"), options)
    expected = json.loads((case / "recorded" / "report.json").read_text())
    assert report.status == "failed" and "points" in report.message
    assert len(report.modes) == len(expected["modes"]) > 0
    assert report.singular_points == []


def test_a_recording_of_another_script_is_refused():
    """A template change leaves the recorded output stale: the replay says so (a failed
    step) instead of answering the new script with the old output."""
    from mmode.singular.runner import script_digest
    case = RECORDED[0]
    recorded = Replay.of_recording(case / "recorded")
    step = sorted(recorded.winners)[0]
    replay = Replay(recorded.folder, recorded.winners, {step: script_digest("quit;\n")})
    assert replay.run(Singular("replay"), "quit;\n", step=step, timeout=10).values
    with pytest.raises(SingularFailed, match="recorded output is of another script"):
        replay.run(Singular("replay"), "// another script\nquit;\n", step=step, timeout=10)


def test_every_recording_knows_its_scripts():
    """recordings.py writes each step's script digest, so no recording replays unchecked."""
    assert all((case / "recorded" / "scripts.json").is_file() for case in RECORDED)
