"""Signals at any moment, whatever dispositions the test runner inherited (issue 22).

mmode's documented answer to SIGINT, SIGTERM and SIGHUP (README, "Options and exit
status"): it kills every Singular it started and exits 128 + N (130, 143, 129) with one
line on stderr; a signal it inherited as ignored (nohup: SIGHUP) stays ignored.  These
tests give their children the dispositions they need (helpers.default_dispositions), so
they pass under `nohup` and `setsid` too; the last test checks exactly that."""

import collections
import json
import os
import random
import signal
import subprocess
import sys
import threading
import time
import xml.etree.ElementTree as ET
from concurrent.futures import ThreadPoolExecutor

import pytest

from conftest import ROOT
from helpers import default_dispositions, ignored_signals, start_mmode
from test_reliability import singulars_of

FOUR_BAR = ROOT / "mechanisms" / "four-bar-equal-links.yaml"
GOLDEN = ROOT / "tests" / "golden"
SMALL_SPECS = [GOLDEN / "cusp-and-two-lines" / "spec.yaml",
               GOLDEN / "parabola-and-tangent-line" / "spec.yaml",
               FOUR_BAR]
MESSAGES = {"SIGINT": "mmode: interrupted", "SIGTERM": "mmode: terminated by SIGTERM",
            "SIGHUP": "mmode: terminated by SIGHUP"}
ENDS_WITHIN = 5.0  # seconds from the signal to mmode's exit
# 90 runs in all here (about a minute and a half under CI); MMODE_SIGNAL_RUNS=70 gives
# the 210 of the campaign the notes report
RUNS_PER_SPEC = int(os.environ.get("MMODE_SIGNAL_RUNS", "30"))


def _children(pid) -> list[int]:
    """mmode's direct children (its Singulars, each exec'd by setpriv in place)."""
    found = []
    try:
        for task in os.listdir(f"/proc/{pid}/task"):
            with open(f"/proc/{pid}/task/{task}/children") as f:
                found += [int(c) for c in f.read().split()]
    except OSError:
        pass
    return found


def _first_singular(proc, seconds=30.0):
    """When mmode's first Singular was seen (None if mmode ended first)."""
    deadline = time.monotonic() + seconds
    while proc.poll() is None and time.monotonic() < deadline:
        if _children(proc.pid):
            return time.monotonic()
        time.sleep(0.001)
    return None


def _leftovers(pid, seconds=2.0) -> list[int]:
    """The processes mmode ``pid`` started that are still alive ``seconds`` after it
    ended (the kernel's parent-death signal is delivered asynchronously)."""
    deadline = time.monotonic() + seconds
    while True:
        left = singulars_of(pid)
        if not left or time.monotonic() > deadline:
            return left
        time.sleep(0.05)


def _complete_report(out: str) -> bool:
    try:
        return json.loads(out)["status"] == "ok"
    except (ValueError, KeyError, TypeError):
        return False


def _outcome(name, returncode, out, err):
    """How a run that was sent signal ``name`` ended, as a class; AssertionError if
    that is not a documented ending.  A report on stdout is always whole."""
    number = getattr(signal, name)
    assert "Traceback" not in err, err
    assert out == "" or _complete_report(out), f"a broken report: {out[-300:]!r}"
    if returncode == 0:  # the signal came after the analysis had ended
        assert _complete_report(out) and err == "", (out[-300:], err)
        return "0, finished first"
    if returncode == 128 + number:
        # a Ctrl-C landing in click's own code (before mmode's boundary or after it)
        # gets click's blank line first, which closes a terminal's ^C echo
        assert [line for line in err.splitlines() if line] == [MESSAGES[name]], err
        return f"{128 + number}, stopped" + (" after the report" if out else "")
    # Killed by the signal itself, which a shell reports as 128 + N too: before mmode
    # installs its handlers or after its exit status is decided (the report written).
    assert returncode == -number, (name, returncode, err)
    assert err in ("", MESSAGES[name] + "\n"), err
    return f"-{number}, default action" + (" after the report" if out else "")


def test_children_get_the_default_dispositions_whatever_the_runner_inherited():
    if threading.current_thread() is not threading.main_thread():
        pytest.skip("signal dispositions can only be set from the main thread")
    saved = {name: signal.getsignal(getattr(signal, name)) for name in ("SIGHUP", "SIGTERM")}
    try:  # the test process as nohup and a service manager might start it
        for name in saved:
            signal.signal(getattr(signal, name), signal.SIG_IGN)
        plain = subprocess.Popen(["sleep", "30"])
        given = subprocess.Popen(["sleep", "30"], preexec_fn=default_dispositions())
        as_nohup = subprocess.Popen(["sleep", "30"], preexec_fn=default_dispositions("SIGHUP"))
    finally:
        for name, handler in saved.items():
            signal.signal(getattr(signal, name), handler)
    try:
        time.sleep(0.2)
        assert ignored_signals(plain.pid) >= {"SIGHUP", "SIGTERM"}  # inherited
        assert ignored_signals(given.pid) == set()
        assert ignored_signals(as_nohup.pid) == {"SIGHUP"}
    finally:
        for p in (plain, given, as_nohup):
            p.kill()
            p.wait()


@pytest.mark.singular
def test_an_ignored_sighup_stays_ignored():
    """Started as nohup starts it, mmode keeps SIGHUP ignored: SIGHUPs during the run
    change nothing, it finishes with its report and exit 0 (README)."""
    proc = start_mmode("analyze", FOUR_BAR, "--format", "json", ignored=("SIGHUP",))
    try:
        assert _first_singular(proc) is not None, proc.communicate()
        sent = 0
        for _ in range(5):
            time.sleep(0.1)
            if proc.poll() is not None:
                break
            assert "SIGHUP" in ignored_signals(proc.pid)
            proc.send_signal(signal.SIGHUP)
            sent += 1
        out, err = proc.communicate(timeout=120)
        assert sent >= 1, "the analysis ended before any SIGHUP could be sent"
        assert proc.returncode == 0, err
        assert err == "" and _complete_report(out)
        assert _leftovers(proc.pid) == []
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()


class _Load:
    """``yes >/dev/null``, one per core: processes of the test's own, ended by pid."""

    def __init__(self, count=None):
        self.count = count or os.cpu_count() or 2

    def __enter__(self):
        self.hogs = [subprocess.Popen(["yes"], stdout=subprocess.DEVNULL,
                                      preexec_fn=default_dispositions())
                     for _ in range(self.count)]
        return self

    def __exit__(self, *exc):
        for hog in self.hogs:
            hog.kill()
        for hog in self.hogs:
            hog.wait()
        return False


def _signal_run(spec, name, delay):
    """One run of mmode on ``spec``, sent signal ``name`` ``delay`` s after its first
    Singular started: (outcome, seconds from the signal to the exit, leftovers)."""
    proc = start_mmode("analyze", spec, "--format", "json")
    try:
        started = _first_singular(proc)
        if started is not None:
            time.sleep(max(0.0, started + delay - time.monotonic()))
        sent = time.monotonic()
        if proc.poll() is None:
            proc.send_signal(getattr(signal, name))
        out, err = proc.communicate(timeout=ENDS_WITHIN + 60)
        took = time.monotonic() - sent
        return _outcome(name, proc.returncode, out, err), took, _leftovers(proc.pid)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()


def _unsignalled_seconds(spec, runs=3) -> float:
    """From the first Singular's start to the end of an unsignalled run (the longest of
    ``runs``, on the loaded machine)."""
    longest = 0.0
    for _ in range(runs):
        proc = start_mmode("analyze", spec, "--format", "json")
        started = _first_singular(proc)
        out, err = proc.communicate(timeout=120)
        assert proc.returncode == 0 and started is not None, err
        longest = max(longest, time.monotonic() - started)
    return longest


@pytest.mark.singular
@pytest.mark.slow  # about 30 s each beside the load (one per core); run in CI
@pytest.mark.parametrize("spec", SMALL_SPECS, ids=lambda p: p.parent.name if p.name == "spec.yaml"
                         else p.stem)
def test_signals_at_random_moments_end_mmode_at_once_and_leave_nothing(spec):
    """SIGHUP, SIGTERM, SIGINT, each at a random moment between the first Singular's
    start and a little past the end of an unsignalled run (which the load slows), two
    runs at once beside one `yes` per core: every run ends within ENDS_WITHIN seconds
    of the signal, with a documented status and message, no broken report, and none of
    its processes alive."""
    # a fixed plan by default, so that a CI run can be replayed; MMODE_SIGNAL_SEED draws
    # another (the campaigns of the notes drew many)
    seed = int(os.environ.get("MMODE_SIGNAL_SEED", "20161"))
    rng = random.Random(seed)
    with _Load():
        window = 1.2 * _unsignalled_seconds(spec)
        plan = [(rng.choice(list(MESSAGES)), rng.uniform(0.0, window))
                for _ in range(RUNS_PER_SPEC)]
        with ThreadPoolExecutor(2) as pool:
            results = list(pool.map(lambda run: _signal_run(spec, *run), plan))
    counts = collections.Counter(outcome for outcome, _, _ in results)
    slowest = max(took for _, took, _ in results)
    case = spec.parent.name if spec.name == "spec.yaml" else spec.stem
    summary = (f"{case}: seed {seed}, {len(results)} runs, window {window:.2f} s, "
               f"slowest exit {slowest:.2f} s after the signal: {dict(sorted(counts.items()))}")
    print(summary)
    late = [(run, took) for run, (_, took, _) in zip(plan, results) if took > ENDS_WITHIN]
    assert not late, f"{summary}; ended late: {late}"
    left = [(run, pids) for run, (_, _, pids) in zip(plan, results) if pids]
    assert not left, f"{summary}; processes left behind: {left}"
    # the moments drawn reach both sides of the report (after it: exit 0, or the
    # signal's default action once the report was whole)
    assert any(o.startswith("0,") or "after the report" in o for o in counts), summary
    assert any(not o.startswith("0,") for o in counts), summary


# -- The suite under nohup and setsid ------------------------------------------------------

# The tests that send signals to mmode, run under each launcher as a user might start
# the whole suite (the whole suite takes minutes; these are the ones that depend on
# dispositions and sessions).
SIGNAL_TESTS = [
    "tests/test_reliability.py::test_a_stopped_mmode_leaves_no_singular",
    "tests/test_reliability.py::test_ctrl_c_at_any_moment_exits_130_with_one_line",
    "tests/test_signals.py::test_children_get_the_default_dispositions_whatever_the_runner_inherited",
    "tests/test_signals.py::test_an_ignored_sighup_stays_ignored",
]
# Known to fail, to be emptied when fixed (a fixed one fails this test, so that the list
# stays true): test_reliability._start_mmode gives its child SIGINT's default action
# only, so under nohup the SIGHUP case waits 30 s for an mmode that rightly ignores it
# (issue 22, point 5); the fix is helpers.start_mmode / helpers.default_dispositions.
KNOWN_FAILURES = {
    "nohup": set(),
    "setsid": set(),
}
LAUNCHERS = {"nohup": ["nohup"], "setsid": ["setsid", "--wait"]}


@pytest.mark.singular
@pytest.mark.slow  # about 30 s each (the signal tests of test_reliability); run in CI
@pytest.mark.parametrize("launcher", sorted(LAUNCHERS))
def test_the_signal_tests_pass_under_nohup_and_setsid(launcher, tmp_path):
    junit = tmp_path / "junit.xml"
    r = subprocess.run(
        [*LAUNCHERS[launcher], sys.executable, "-m", "pytest", "-n", "0", "-q",
         "-p", "no:cacheprovider", f"--junitxml={junit}", *SIGNAL_TESTS],
        cwd=ROOT, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=600,
        preexec_fn=default_dispositions())  # only the launcher decides the dispositions
    assert junit.exists(), r.stdout[-2000:] + r.stderr[-2000:]
    cases = ET.parse(junit).getroot().iter("testcase")
    outcomes = {c.get("name"): ("failed" if c.find("failure") is not None
                                or c.find("error") is not None
                                else "skipped" if c.find("skipped") is not None else "passed")
                for c in cases}
    assert len(outcomes) >= len(SIGNAL_TESTS), (outcomes, r.stdout[-2000:])
    failed = {name for name, outcome in outcomes.items() if outcome == "failed"}
    assert failed == KNOWN_FAILURES[launcher], r.stdout[-4000:]
    skipped = {name for name, outcome in outcomes.items() if outcome == "skipped"}
    assert not skipped, (skipped, r.stdout[-2000:])


def test_a_stop_signal_raised_where_python_cannot_unwind_still_stops_mmode():
    # A SIGTERM landing in a weakref callback or a __del__ is "Exception ignored" to
    # Python: the run went on, with a traceback on stderr (seen in CI under load).
    code = ("import signal, sys, time\n"
            "from mmode.singular import children\n"
            "class Dies:\n"
            "    def __del__(self):\n"
            "        raise children.Terminated(signal.SIGTERM)\n"
            "with children.termination_handlers():\n"
            "    d = Dies(); del d\n"
            "    time.sleep(5)\n"
            "    print('went on')\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       timeout=60)
    assert (r.returncode, r.stdout, r.stderr) == (143, "", "mmode: terminated by SIGTERM\n")
