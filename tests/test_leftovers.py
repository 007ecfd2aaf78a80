"""Nothing a Singular starts outlives its run, however the run ends (issue 23, item 8),
and output that is not UTF-8 is a failed run (item 10).  The stand-ins are wrapper
scripts that leave a ``sleep`` behind: one in Singular's process group, one in a
session of its own (``setsid``), both with their streams closed, as a daemon would."""

import os
import shutil
import stat
import threading
import time

import pytest

from mmode.cli import run_analyze
from mmode.errors import EXIT_SINGULAR, SingularFailed, SingularTimeout
from mmode.singular import LIVE, PRELUDE, Cancelled, Launch, Runner, Singular, WarmStarts
from conftest import ROOT

SPEC = ROOT / "tests" / "golden" / "parabola-and-tangent-line" / "spec.yaml"
QUICK = PRELUDE + ('print("@@MMODE_BEGIN@@");\nprint("@@R who quick");\n'
                   'print("@@MMODE_OK@@");\nquit;\n')


def _wrapper(tmp_path, tag: str, then: str) -> Singular:
    """A Singular that leaves ``sleep <tag>1`` in its group and ``sleep <tag>2`` in a
    session of its own, then runs ``then``."""
    path = tmp_path / "Singular"
    path.write_text("#!/bin/sh\n"
                    f"sleep {tag}1 </dev/null >/dev/null 2>&1 &\n"
                    f"setsid sleep {tag}2 </dev/null >/dev/null 2>&1 &\n"
                    f"{then}\n")
    path.chmod(path.stat().st_mode | stat.S_IEXEC)
    return Singular(str(path))


def _left(tag: str) -> list[int]:
    """Live processes running ``sleep <tag>...`` (zombies run nothing: not counted)."""
    time.sleep(0.1)
    left = []
    for name in os.listdir("/proc"):
        if not name.isdigit():
            continue
        try:
            with open(f"/proc/{name}/cmdline", "rb") as f:
                argv = f.read().split(b"\0")
            with open(f"/proc/{name}/stat", "rb") as f:
                state = f.read().rsplit(b")", 1)[1].split()[0]
        except OSError:
            continue
        if argv[:1] == [b"sleep"] and argv[1:2] and argv[1].startswith(tag.encode()) \
                and state != b"Z":
            left.append(int(name))
    return left


@pytest.fixture(autouse=True)
def _linux_with_setsid():
    if not os.path.isdir("/proc/self") or not shutil.which("setsid"):
        pytest.skip("needs Linux's /proc and util-linux's setsid")


@pytest.mark.singular
def test_a_run_that_ends_normally_leaves_nothing_behind(tmp_path):
    singular = _wrapper(tmp_path, "301.1", f'exec {shutil.which("Singular")} "$@"')
    assert LIVE.run(singular, QUICK, step="s", timeout=30).values == {"who": "quick"}
    assert _left("301.1") == []


@pytest.mark.singular
def test_a_warm_run_that_ends_normally_leaves_nothing_behind(tmp_path):
    singular = _wrapper(tmp_path, "301.2", f'exec {shutil.which("Singular")} "$@"')
    warm = WarmStarts(singular, 1)
    warm.fill()
    try:
        result = Runner.live(Launch(warm=warm)).run(singular, QUICK, step="s", timeout=30)
        assert result.values == {"who": "quick"}
    finally:
        warm.close()
    assert _left("301.2") == []


@pytest.mark.singular
def test_closing_the_warm_pool_leaves_nothing_of_its_idle_processes(tmp_path):
    # an idle warm process's setsid'd child is found by its mark when the pool closes
    # (the sweep was given the bare token, which no environment entry matches)
    singular = _wrapper(tmp_path, "301.6", f'exec {shutil.which("Singular")} "$@"')
    warm = WarmStarts(singular, 1)
    warm.fill()
    deadline = time.monotonic() + 20  # the wrapper has started both its sleeps
    while len(_left("301.6")) < 2 and time.monotonic() < deadline:
        time.sleep(0.05)
    assert len(_left("301.6")) == 2  # else the test would prove nothing
    warm.close()
    assert _left("301.6") == []


@pytest.mark.singular
def test_a_child_holding_singulars_output_does_not_make_a_finished_run_a_timeout(tmp_path):
    # a forking wrapper or library: its child keeps stdout open after Singular quits;
    # the run waited for the pipe to the time limit and read as a timeout (reviewer)
    path = tmp_path / "Singular"
    path.write_text(f"#!/bin/sh\nsleep 301.71 &\nexec {shutil.which('Singular')} \"$@\"\n")
    path.chmod(path.stat().st_mode | stat.S_IEXEC)
    start = time.monotonic()
    result = LIVE.run(Singular(str(path)), QUICK, step="s", timeout=30)
    assert result.values == {"who": "quick"}
    assert time.monotonic() - start < 15  # not the 30 s limit
    assert _left("301.7") == []


def test_a_run_stopped_by_its_time_limit_leaves_nothing_behind(tmp_path):
    singular = _wrapper(tmp_path, "301.3", "exec sleep 301.39")
    with pytest.raises(SingularTimeout):
        LIVE.run(singular, QUICK, step="s", timeout=0.5)
    assert _left("301.3") == []


def test_a_cancelled_run_leaves_nothing_behind(tmp_path):
    singular = _wrapper(tmp_path, "301.4", "exec sleep 301.49")
    cancel = threading.Event()
    threading.Timer(0.5, cancel.set).start()
    with pytest.raises(Cancelled):
        LIVE.run(singular, QUICK, step="s", timeout=30, cancel=cancel)
    assert _left("301.4") == []


def test_an_analysis_leaves_nothing_behind(tmp_path, capsys):
    """Through the command: a stand-in that fails at once, leaving its sleeps."""
    singular = _wrapper(tmp_path, "301.5", "echo nothing")
    assert run_analyze(SPEC, singular_path=singular.path, output_format="json") == EXIT_SINGULAR
    assert _left("301.5") == []


NOT_UTF8 = r"""printf '@@MMODE_BEGIN@@\n@@R who caf\351\n@@MMODE_OK@@\n'"""


def test_output_that_is_not_utf8_is_a_failed_run(tmp_path):
    path = tmp_path / "Singular"
    path.write_text("#!/bin/sh\n" + NOT_UTF8 + "\n")
    path.chmod(path.stat().st_mode | stat.S_IEXEC)
    with pytest.raises(SingularFailed) as e:
        LIVE.run(Singular(str(path)), QUICK, step="s", timeout=10)
    assert e.value.reason == "its output is not UTF-8 (shown with replacement characters)"
    assert "@@R who caf\ufffd\n" in e.value.stdout


def test_output_that_is_not_utf8_exits_3_with_the_message(tmp_path, capsys):
    path = tmp_path / "Singular"
    path.write_text("#!/bin/sh\n" + NOT_UTF8 + "\n")
    path.chmod(path.stat().st_mode | stat.S_IEXEC)
    assert run_analyze(SPEC, singular_path=str(path), output_format="json") == EXIT_SINGULAR
    err = capsys.readouterr().err
    assert "its output is not UTF-8 (shown with replacement characters)" in err
    assert "internal error" not in err
