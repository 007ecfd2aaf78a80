"""The core count is an input (Options.cores, from --cores or $MMODE_CORES at the
boundary): it may change how fast an analysis runs, never what it reports.  Each
golden case's recording was made on one machine; replayed with any core count it
must give the same report (the batches, the step names and the seeds of the random
choices do not depend on it)."""

import json
import re

import pytest

from recordings import GOLDEN, normalised

from mmode.pipeline import analysis
from mmode.singular import Replay, Runner, Singular
from mmode.singular.discovery import cpu_count
from mmode.spec.reader import load_spec

RECORDED = sorted(p.parent.parent for p in GOLDEN.glob("*/recorded/report.json"))


def _json(report) -> dict:
    """The report's JSON (the report layer's to_json, or the method where it was)."""
    try:
        from mmode.report.document import to_json
    except ImportError:
        return report.to_json()
    return to_json(report)


def _replayed(case, cores, runner=None):
    options = analysis.Options(Singular("replay"), timeout=300, cores=cores,
                               runner=runner or Replay.of_recording(case / "recorded"))
    return analysis.analyze(load_spec(case / "spec.yaml"), options)


@pytest.mark.parametrize("cores", [1, 2, 3, 4, 16])
def test_every_golden_replay_gives_its_recorded_report_whatever_the_core_count(cores):
    wrong = []
    for case in RECORDED:
        recorded = json.loads((case / "recorded" / "report.json").read_text())
        got = normalised(_json(_replayed(case, cores)))
        if got != recorded:
            wrong.append(case.name)
    assert wrong == []


def test_the_seed_of_a_point_is_its_orbits_number_not_its_place_in_a_batch():
    """The dyad's orbits 1 and 3 share a process (05-point1+3): orbit 3 is its second
    point, yet its random choices are seeded by its own number, as where it runs alone
    (the local and the confirm stage render the same seed for an orbit)."""
    from mmode.stages.context import Context, Options
    from mmode.stages.decompose import decompose
    from mmode.stages.local import point_context
    from mmode.stages.points import find_points
    from mmode.stages.group import find_symmetries
    case = GOLDEN / "contact-order-3-dyad-in-a-slot"
    ctx = Context(load_spec(case / "spec.yaml"),
                  Options(Singular("replay"), runner=Replay.of_recording(case / "recorded")))
    dec = decompose(ctx)
    find_symmetries(ctx)  # step 02, as in the analysis
    points = find_points(ctx, dec)
    assert len(points.orbits) == 3
    seeds = [point_context(ctx, o, number=k + 1)["seed"] for k, o in enumerate(points.orbits)]
    assert seeds == [1, 2, 3]
    script = (case / "recorded" / "scripts.json").read_text()
    assert "05-point1+3" in script  # the batch this test is about


def test_a_race_none_of_whose_steps_was_recorded_is_a_failed_step_not_a_traceback():
    """A replay whose recording has other step names for the points (every runner of
    the race Cancelled): the report says the step failed, nothing escapes analyze."""
    case = GOLDEN / "cusp-and-tangent-circle"
    replay = Replay.of_recording(case / "recorded")

    def renamed(singular, script, *, step, **kw):
        if re.search(r"-point\d", step):  # as if the recording had another step of that name
            return replay.run(singular, script, step=step + "-other", **kw)
        return replay.run(singular, script, step=step, **kw)

    report = _replayed(case, 4, Runner(renamed, replay.first))
    assert report.status == "failed"
    assert "cancelled" in report.message


@pytest.mark.parametrize("given, env, machine", [(3, "", None), (None, "2", None),
                                                  (None, "", "machine"), (5, "1", None)])
def test_the_core_count_is_resolved_from_the_option_then_the_environment(
        monkeypatch, given, env, machine):
    monkeypatch.setenv("MMODE_CORES", env)
    got = cpu_count(given)
    if machine:
        assert got >= 1 and got == cpu_count(None)
    else:
        assert got == (given or int(env))
