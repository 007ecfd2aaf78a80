"""Fuzzing: hostile and random specs get exit 0, 2, 3 or 4 only, one `mmode: ` line
per problem with its position, no traceback, within a time bound, and leave no
Singular running.

The generators and checks are tests/fuzzgen.py's, shared with the long campaign
through the real CLI (`python bench/fuzz.py --count 10000 --timeout 3`); here
hypothesis drives them with a small, derandomized budget: the spec reader alone (no Singular, 1,000
specs), then `run_analyze` in-process, end to end, on the known-hostile specs of
issue 12 (each with the exit status it must give) and on 40 fuzzed ones (set
MMODE_FUZZ_EXAMPLES for more).  Hypothesis stops at the first failing example.
"""

import contextlib
import inspect
import io
import os
import signal
import tempfile

import pytest
from hypothesis import HealthCheck, Phase, given, settings, strategies as st

import fuzzgen
from mmode.cli import run_analyze
from mmode.errors import SpecError
from mmode.spec.reader import load_spec

TIMEOUT = 2.0  # --timeout: each Singular run
READ_BOUND = 5.0  # reading and parsing one spec
# The whole call; with the whole-analysis bound, that bound plus the 5 s grace.
MAX_TIME = 20.0
HAS_MAX_TIME = "max_time" in inspect.signature(run_analyze).parameters
CALL_BOUND = MAX_TIME + 5 if HAS_MAX_TIME else 30.0
# The known-hostile specs are small: each is refused or analysed within a few
# Singular runs of TIMEOUT (the far-ground 4-bar and the bomb must not take minutes).
HOSTILE_BOUND = 10.0
E2E_EXAMPLES = int(os.environ.get("MMODE_FUZZ_EXAMPLES", "40"))
# No shrinking: the failure message shows the whole spec, and shrinking through
# st.randoms() spends minutes on re-runs that each take up to a time bound.
FUZZ = dict(deadline=None, derandomize=True, database=None,
            phases=[Phase.explicit, Phase.generate],
            suppress_health_check=[HealthCheck.too_slow])


class OverTime(BaseException):
    """Raised by the alarm: not an Exception, so mmode's own handlers let it through."""


# The bounds are CPU seconds (this process and the Singulars it reaped): a loaded
# machine stretches the wall clock, not the work. The wall-clock alarm only catches a
# call that waits for ever, at WALL_FACTOR times its bound.
WALL_FACTOR = 4


def cpu_seconds() -> float:
    """CPU time of this process and of its children waited for, user and system."""
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


@contextlib.contextmanager
def time_bound(seconds):
    wall = seconds * WALL_FACTOR

    def alarm(signum, frame):
        raise OverTime(f"still running after {wall:g} s of wall clock")

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, wall)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def shown(data: bytes) -> str:
    text = repr(data)
    return text if len(text) < 1500 else text[:1500] + "..."


def check_read(path, data):
    """load_spec either returns, on a spec with no YAML tag, or raises SpecError whose
    every problem is one line with the file's name and a position (or is about the
    whole file); the exit status it stands for."""
    start, stderr = cpu_seconds(), None
    try:
        with time_bound(READ_BOUND):
            load_spec(path)
    except SpecError as e:
        stderr = "".join(f"mmode: {p}\n" for p in e.problems)
    except OverTime as e:
        pytest.fail(f"reading the spec: {e}\nspec: {shown(data)}")
    spent = cpu_seconds() - start
    assert spent < READ_BOUND, f"reading took {spent:.1f} CPU seconds\nspec: {shown(data)}"
    if stderr is None:  # read without a problem
        assert not fuzzgen.has_yaml_tag(data), f"a YAML tag was accepted\nspec: {shown(data)}"
        return 0
    problems = fuzzgen.check(2, "", stderr, 0.0, timeout=TIMEOUT, spec_name=str(path))
    assert problems == [], f"{problems}\nstderr: {stderr[:2000]}\nspec: {shown(data)}"
    return 2


@pytest.mark.parametrize("label", sorted(fuzzgen.HOSTILE))
def test_reader_on_hostile_specs(label, tmp_path):
    expected, data = fuzzgen.hostile(label)
    path = tmp_path / "spec.yaml"
    path.write_bytes(data)
    assert check_read(path, data) == expected, f"spec: {shown(data)}"


@pytest.mark.slow
@settings(max_examples=1000, **FUZZ)
@given(rng=st.randoms(use_true_random=False))
def test_reader_on_fuzzed_specs(rng, tmp_path_factory):
    family, data = fuzzgen.generate(rng)
    path = tmp_path_factory.mktemp("reader") / "spec.yaml"
    path.write_bytes(data)
    check_read(path, data)


def analyze(path, data, tmp_path, output_format="json", bound=CALL_BOUND):
    """run_analyze in-process on the spec; fail on any problem of fuzzgen.check, on
    overrunning ``bound`` seconds, or on a Singular of this call alive 2 s after it."""
    # mmode's temporary folders, hence every Singular's working folder, go here:
    # its Singulars are told from other people's by their cwd, orphans too.
    folder = tempfile.mkdtemp(dir=tmp_path, prefix="singulars-")
    saved, tempfile.tempdir = tempfile.tempdir, folder
    err, out = io.StringIO(), io.StringIO()
    keywords = {"max_time": MAX_TIME} if HAS_MAX_TIME else {}
    start = cpu_seconds()
    try:
        with contextlib.redirect_stderr(err), time_bound(bound):
            status = run_analyze(path, output_format=output_format, out=out,
                                 timeout=TIMEOUT, **keywords)
    except OverTime as e:
        status = None
        overtime = str(e)
    finally:
        tempfile.tempdir = saved
        left = fuzzgen.reap_singulars(folder)
        seconds = cpu_seconds() - start
    stderr = err.getvalue()
    context = f"\nstderr: {stderr[:2000]}\nspec: {shown(data)}"
    assert status is not None, f"run_analyze {overtime}{context}"
    assert not left, f"Singular left running: {left}{context}"
    problems = fuzzgen.check(status, out.getvalue(), stderr, seconds, timeout=bound - 5,
                          spec_name=str(path), data=data, output_format=output_format)
    assert problems == [], f"exit {status}: {problems}{context}"
    return status


@pytest.mark.singular
@pytest.mark.parametrize("label", sorted(fuzzgen.HOSTILE))
def test_analyze_on_hostile_specs(label, tmp_path):
    expected, data = fuzzgen.hostile(label)
    path = tmp_path / "spec.yaml"
    path.write_bytes(data)
    assert analyze(path, data, tmp_path, bound=HOSTILE_BOUND) == expected


@pytest.mark.singular
@pytest.mark.parametrize("output_format", ["terminal", "markdown"])
def test_free_text_reaches_no_report_raw(output_format, tmp_path):
    # Escape sequences and bidi overrides in name, source and description.
    expected, data = fuzzgen.hostile("terminal-escapes-in-text")
    path = tmp_path / "spec.yaml"
    path.write_bytes(data)
    assert analyze(path, data, tmp_path, output_format, bound=HOSTILE_BOUND) == expected


@pytest.mark.singular
@pytest.mark.slow
@settings(max_examples=E2E_EXAMPLES, **FUZZ)
@given(rng=st.randoms(use_true_random=False))
def test_analyze_on_fuzzed_specs(rng, tmp_path_factory):
    # Mostly specs that parse, so that Singular runs; the reader test covers the rest.
    family, data = fuzzgen.generate(rng, families=("grammar", "linkage", "mutated"))
    tmp = tmp_path_factory.mktemp("analyze")
    path = tmp / "spec.yaml"
    path.write_bytes(data)
    analyze(path, data, tmp)
