"""The race of formulations (formulations.race) on stand-in runs: no Singular, only the
scheduling: who starts when, who wins, what a time limit or a failure leaves."""

import threading
import time

import pytest

from mmode.stages import formulations
from mmode.stages import local
from mmode.stages import point_runs
from mmode.errors import SingularFailed, SingularOutOfMemory, SingularTimeout
from mmode.singular import Cancelled, RunResult


def _runner(behaviour, started):
    """A stand-in for run_singular: behaviour[step] = (seconds, outcome), outcome
    'ok', 'fail' or 'timeout'; records when each run started."""
    t0 = time.monotonic()

    def run(singular, script, *, step, timeout, keep_dir, cancel):
        started[step] = time.monotonic() - t0
        seconds, outcome = behaviour[step]
        if outcome == "timeout":
            seconds = timeout
        if cancel.wait(seconds):
            raise Cancelled(step)
        if outcome == "ok":
            return RunResult(step, {"by": step}, seconds)
        if outcome == "timeout":
            raise SingularTimeout(step, timeout, {"by": step, "n": "1"} if step == "b" else {})
        if outcome == "oom":
            raise SingularOutOfMemory(step, 64 << 20, {"by": step})
        raise SingularFailed(step, "stand-in failure")
    return run


def _race(behaviour, together=1, timeout=10.0):
    started = {}
    stop = threading.Event()
    try:
        result = formulations.race(_runner(behaviour, started), None,
                            [(step, lambda: "") for step in behaviour],
                            timeout=timeout, keep_dir=None, stop=stop, together=together)
    finally:
        stop.set()
    return result, started


@pytest.fixture(autouse=True)
def short_slices(monkeypatch):
    monkeypatch.setattr(formulations, "SLICE_SECONDS", 0.2)


def test_a_quick_first_run_races_alone():
    (k, result), started = _race({"a": (0.01, "ok"), "b": (0.01, "ok")})
    assert k == 0 and result.values == {"by": "a"} and list(started) == ["a"]


def test_the_next_joins_after_a_slice_and_the_first_to_finish_wins():
    (k, result), started = _race({"a": (5, "ok"), "b": (0.05, "ok"), "c": (0.05, "ok")})
    assert k == 1 and result.values == {"by": "b"}
    assert 0.15 < started["b"] < 0.5 and "c" not in started


def test_cores_to_spare_start_runs_together():
    (k, _), started = _race({"a": (5, "ok"), "b": (0.05, "ok")}, together=2)
    assert k == 1 and started["b"] < 0.1


def test_a_failure_lets_the_next_start_at_once():
    (k, result), started = _race({"a": (0.01, "fail"), "b": (0.01, "ok")})
    assert k == 1 and started["b"] < 0.15


def test_all_failing_gives_the_first_error():
    (k, error), _ = _race({"a": (0.01, "fail"), "b": (0.01, "fail")})
    assert k == 0 and isinstance(error, SingularFailed)


def test_a_time_limit_ends_the_race_with_what_printed_the_most():
    (k, error), started = _race({"a": (0, "timeout"), "b": (0, "timeout"),
                                 "c": (0, "timeout")}, timeout=1.5)
    assert isinstance(error, SingularTimeout) and error.values.get("n") == "1"
    assert set(started) == {"a", "b", "c"}


def test_a_first_run_that_hits_the_limit_at_once_starts_no_other():
    """(What the point-batch test of test_runner.py relies on.)"""
    def run(singular, script, *, step, timeout, keep_dir, cancel):
        started.append(step)
        raise SingularTimeout(step, timeout, {})
    started = []
    k, error = formulations.race(run, None, [("a", str), ("b", str)], timeout=10, keep_dir=None,
                          stop=threading.Event())
    assert k == 0 and isinstance(error, SingularTimeout) and started == ["a"]


def test_a_run_out_of_memory_lets_the_next_formulation_start():
    # the memory limit is each process's own, unlike the time limit they share
    (k, result), started = _race({"a": (0.05, "oom"), "b": (0.05, "ok")})
    assert k == 1 and result.values == {"by": "b"}
    assert started["b"] < 5  # at once, not after the time limit (generous: a hang guard)


def test_when_every_run_runs_out_of_memory_the_one_that_printed_most_is_kept():
    (k, result), _ = _race({"a": (0.01, "oom"), "b": (0.01, "oom")})
    assert isinstance(result, SingularOutOfMemory)


def test_the_formulation_that_won_most_leads_and_the_others_join_within_a_bound():
    from mmode.stages.formulations import LEAD_CAP, SLICE_SECONDS, race_order
    assert race_order(3, []) == ([0, 1, 2], None)  # nothing learnt: the listed order
    # formulation 2 won twice (1 s and 3 s), 0 once: 2 leads, the others after 2 x 3 s
    assert race_order(3, [(2, 1.0), (0, 0.1), (2, 3.0)]) == ([2, 0, 1], 6.0)
    assert race_order(2, [(1, 0.01)]) == ([1, 0], SLICE_SECONDS)  # at least a slice
    assert race_order(2, [(0, 600.0)]) == ([0, 1], LEAD_CAP)  # a stall is overtaken


def test_more_batches_than_cores_start_with_a_probe_then_the_costliest(monkeypatch):
    """Four single-orbit batches on two cores, two formulations: the first orbit of
    the least field degree races alone, both formulations at once (no other batch
    starts before it ends); then the orbits over Q(a) of degree 2 start before the
    rational one left; the results come back in the orbits' order."""
    from conftest import ROOT
    from mmode.stages.context import Context, Options
    from mmode.singular import Runner, Singular
    from mmode.spec.reader import load_spec
    t0 = time.monotonic()
    started, ended = {}, {}

    def run(singular, script, *, step, timeout, keep_dir=None, cancel=None):
        started[step] = time.monotonic() - t0
        if cancel.wait(0.05 if step.endswith("-f1") else 0.3):
            raise Cancelled(step)
        ended[step] = time.monotonic() - t0
        return RunResult(step, {"p1.point.done": "1"}, 0.05)

    spec = ROOT / "tests" / "golden" / "parabola-and-tangent-line" / "spec.yaml"
    ctx = Context(load_spec(spec), Options(Singular("stand-in"), runner=Runner(run=run), cores=2))
    forms = [{"label": "f0"}, {"label": "f1"}]
    got = [batch for batch, _, error, form in local.run_point_batches(
        ctx, lambda step, points: "", [{}] * 4, [[0], [1], [2], [3]], forms,
        degrees=[2, 1, 2, 1])]
    assert got == [[0], [1], [2], [3]]
    probe = "02-point2"  # the first orbit of degree 1
    assert started[probe] < 0.1 and started[probe + "-f1"] < 0.1  # at once: two cores
    assert min(t for step, t in started.items() if not step.startswith(probe)) >= \
        ended[probe + "-f1"]
    first = {k: min(t for step, t in started.items() if step.startswith(f"0{k}-"))
             for k in (1, 3, 4)}
    assert first[1] < first[4] and first[3] < first[4]


def test_the_leaders_cap_can_be_raised():
    # the local stage passes LEAD_CAP times the orbit's field degree
    from mmode.stages.formulations import LEAD_CAP, race_order
    assert race_order(2, [(0, 600.0)], cap=2 * LEAD_CAP) == ([0, 1], 2 * LEAD_CAP)
    assert race_order(2, [(1, 3.0)], cap=2 * LEAD_CAP) == ([1, 0], 6.0)


@pytest.mark.parametrize("failure", ["failed", "timeout"])
def test_a_probe_that_fails_or_times_out_lets_the_others_run(monkeypatch, failure):
    """The batches after the probe wait for it: where each of its formulations fails
    (or its race hits the time limit) they still run, and every batch is yielded, the
    probe's with its error."""
    from conftest import ROOT
    from mmode.stages.context import Context, Options
    from mmode.singular import Runner, Singular
    from mmode.spec.reader import load_spec

    def run(singular, script, *, step, timeout, keep_dir=None, cancel=None):
        if step.startswith("01-point1"):  # the probe (degree 1, first)
            if failure == "failed":
                raise SingularFailed(step, "garbage")
            raise SingularTimeout(step, timeout, {})
        return RunResult(step, {"p1.point.done": "1"}, 0.01)

    spec = ROOT / "tests" / "golden" / "parabola-and-tangent-line" / "spec.yaml"
    ctx = Context(load_spec(spec), Options(Singular("stand-in"), runner=Runner(run=run), cores=2))
    forms = [{"label": "f0"}, {"label": "f1"}]
    done = threading.Event()
    got = []

    def consume():
        got.extend((batch, type(error).__name__ if error else None) for batch, _, error, _
                   in local.run_point_batches(ctx, lambda step, points: "", [{}] * 3,
                                              [[0], [1], [2]], forms, degrees=[1, 2, 2]))
        done.set()

    threading.Thread(target=consume, daemon=True).start()
    assert done.wait(10), "the batches after a failed probe never ran"
    name = "SingularFailed" if failure == "failed" else "SingularTimeout"
    assert got == [([0], name), ([1], None), ([2], None)]


@pytest.mark.parametrize("spec, second", [
    ("four-bar-equal-links", "minAssGTZ"),
    ("slider-crank", "minAssSplit"),  # x enters linearly: the split replaces minAssGTZ
])
def test_minasschar_leads_the_decomposition_race_and_the_other_waits(spec, second):
    # minAssChar finishes most small mechanisms alone within the head start (31 of the
    # 34 golden cases' recorded races), also where the split applies, where it is 2-3x
    # faster than the split (the slider-crank, Kong's 3-RER).
    from pathlib import Path
    from mmode.pipeline import analysis
    from mmode.stages import decompose
    from mmode.singular import Runner, Singular
    from mmode.spec.reader import load_spec
    asked = []

    def first(singular, scripts, *, timeout, keep_dir=None, head_start=0.0):
        asked.append(([label.split("-", 2)[-1] for label in scripts], head_start))
        raise SingularFailed("01-decompose", "stopped by the test")

    mechanism = load_spec(Path(__file__).parent.parent / "mechanisms" / f"{spec}.yaml")
    report = analysis.analyze(mechanism, analysis.Options(Singular("no-singular"),
                                                          runner=Runner(first=first)))
    assert report.status == "failed"
    assert asked == [(["minAssChar", second], decompose.HEAD_START)]
    assert decompose.HEAD_START == 0.25  # as the README and --help say
