"""The golden cases replayed from their recordings (tests/recordings.py), without
Singular: the readers of Singular's output, the Python stages between the runs and
the report formatters must give the recorded JSON and terminal report exactly.  The
mathematics itself is checked against hand-derived facts by tests/test_golden.py,
with the real Singular."""

import json

import pytest

from recordings import GOLDEN, normalised, normalised_text, terminal_text

from mmode.report.document import to_json, from_json
from mmode.pipeline import analysis
from mmode.errors import SingularFailed
from mmode.model.report import Report
from mmode.singular import Replay, Runner, Singular
from mmode.spec.reader import load_spec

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
    assert normalised(to_json(report)) == recorded
    assert normalised_text(terminal_text(report)) == \
        (case / "recorded" / "report.txt").read_text()


@pytest.mark.parametrize("case", RECORDED, ids=lambda c: c.name)
def test_a_recorded_report_reads_back_into_the_same_report(case):
    """mmode report's reader: the JSON a run wrote gives the same terminal report."""
    recorded = json.loads((case / "recorded" / "report.json").read_text())
    assert normalised_text(terminal_text(from_json(recorded))) == \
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


def _with_the_points_step_garbled(case):
    """The case's analysis replayed, its points step failing (garbage in its output)."""
    replay = Replay.of_recording(case / "recorded")

    def garbled(singular, script, *, step, **kw):
        if step.endswith("-points"):
            raise SingularFailed(step, "garbage in its output")
        return replay.run(singular, script, step=step, **kw)

    options = analysis.Options(Singular("replay"), runner=Runner(garbled, replay.first))
    return analysis.analyze(load_spec(case / "spec.yaml"), options)


def test_a_step_failing_midway_keeps_what_the_steps_before_it_found():
    """A run that fails after the decomposition (here: the points step's recording is
    garbage) keeps the modes and says which step failed."""
    case = next(c for c in RECORDED if any(c.glob("recorded/*-points.out")))
    report = _with_the_points_step_garbled(case)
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


def test_the_points_step_failing_says_none_found_before_the_step_that_failed():
    """The terminal report's line where the points step failed (not a limit): no point
    is shown, and the line says why there is none."""
    case = GOLDEN / "cusp-and-tangent-circle"
    report = _with_the_points_step_garbled(case)
    assert report.status == "failed" and report.singular_points == []
    assert report.not_computed  # what the line points to
    lines = terminal_text(report).splitlines()
    at = lines.index("Singular points")
    # (no ": every mode is smooth and no two modes meet": that is said only of a
    # finished analysis)
    assert lines[at + 1] == "none found before the step that failed (see Not computed)"


# The dyad in a slot (4 formulations: it substitutes c2 = -c1 + x, s2 = -s1 + y): its
# recording's local steps were won by the first formulation; here the first three fail
# at once and Lazard's method answers with the recorded output (the formulations print
# the same keys: only their standard-basis algorithm differs).
DYAD = GOLDEN / "contact-order-3-dyad-in-a-slot"


def test_the_report_is_the_same_when_lazards_method_wins_the_race(monkeypatch):
    import re
    import threading

    from mmode.stages import local
    from mmode.stages import point_runs
    from mmode.singular.dialect import parse_output

    folder = DYAD / "recorded"
    replay = Replay.of_recording(folder)
    local_step = re.compile(r"^\d+-point[\d+]+")
    # The two batches race at once, as when the case was recorded on two cores: the
    # first batch's winner waits until the second has started its race, so neither
    # race's order is led by the other's winner (that would be "tried first").
    second_started = threading.Event()
    batches = sorted({local_step.match(p.stem).group() for p in folder.glob("*.out")
                      if local_step.match(p.stem)})
    assert len(batches) == 2  # the recording this test is written for

    def lazard_wins(singular, script, *, step, **kw):
        head = local_step.match(step)
        if not head:
            return replay.run(singular, script, step=step, **kw)
        if head.group() == batches[1]:
            second_started.set()
        if not step.endswith("-lazard"):
            raise SingularFailed(step, "stand-in: this formulation fails")
        if head.group() == batches[0]:
            second_started.wait(10)
        recorded = folder / f"{head.group()}.out"
        return parse_output(step, ["replay", str(recorded)], 0, recorded.read_text(), "",
                            0.0, script, "replay")

    options = analysis.Options(Singular("replay"), timeout=300,
                               runner=Runner(lazard_wins, replay.first), cores=2)
    report = analysis.analyze(load_spec(DYAD / "spec.yaml"), options)
    assert report.status == "ok" and not report.not_computed
    # Lazard's runs answered at every point (their names say so) ...
    points = [step for step in to_json(report)["timings"]["runs"]
              if local_step.match(step)]
    assert points and all(step.endswith("-lazard") for step in points)
    # ... and the report is the recorded one: which equivalent formulation finished
    # first is scheduling, not mathematics, and the report does not depend on it
    recorded = json.loads((folder / "report.json").read_text())
    got = normalised(to_json(report))
    got["timings"] = recorded["timings"] = None
    assert got == recorded




def _replayed_with(case, change):
    """case's analysis replayed, each step's outcome passed through change(step, answer)
    where answer() gives the recorded result (its script digest checked)."""
    replay = Replay.of_recording(case / "recorded")

    def run(singular, script, *, step, **kw):
        return change(step, lambda: replay.run(singular, script, step=step, **kw))

    options = analysis.Options(Singular("replay"), timeout=300,
                               runner=Runner(run, replay.first))
    return analysis.analyze(load_spec(case / "spec.yaml"), options)


def test_a_limit_at_one_point_lists_the_pairs_left_to_the_modular_route():
    """The cone and the tangent curve: at q2 (over Q(sqrt 2)) the pair is left to the
    modular route of the next stage; when q1's run hits the time limit the stage stops
    there, that stage does not run, and both are listed as not computed."""
    from mmode.errors import SingularTimeout

    def q1_times_out(step, answer):
        if step.startswith("05-point1"):
            raise SingularTimeout(step, 300.0)
        return answer()

    report = _replayed_with(GOLDEN / "cone-surface-and-tangent-curve-at-sqrt2", q1_times_out)
    assert report.status == "timeout"
    assert "the local analysis (modes, tangent cone, multiplicities) at q1" in \
        report.not_computed
    assert "the intersection multiplicities left to the modular route at q2.1, q2.2" in \
        report.not_computed


def test_an_unreadable_point_output_lists_the_points_not_read():
    """A point's run that finished but printed no tangent cone (a missing key): the step
    failed, and the points not read before it are said to be not computed."""
    from mmode.singular.dialect import parse_output

    case = GOLDEN / "cusp-and-tangent-circle"

    def cone_missing(step, answer):
        result = answer()
        if step != "06-point2":
            return result
        text = (case / "recorded" / f"{step}.out").read_text()
        text = "\n".join(line for line in text.splitlines()
                         if not line.startswith("@@R p1.cone.gens "))
        return parse_output(step, ["replay"], 0, text, "", 0.0, "", "replay")

    report = _replayed_with(case, cone_missing)
    assert report.status == "failed"
    assert [line for line in report.not_computed if "not read" in line] == [
        "the local analysis at the points not read before step 06-point2, point 1 failed"]
